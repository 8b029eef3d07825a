// `coif orient PHOTO --out FIELD.exr [--preview PREVIEW.png] [--window M N]`: the 2D orientation
// field of a reference photo. All the work is imaging::run_orient(); this file maps options.
#include <memory>
#include <string>
#include <vector>

#include "coif/core/progress.h"
#include "coif/imaging/orient_command.h"
#include "command.h"

namespace coif::cli {
namespace {

struct OrientOptions {
  std::string photo;
  std::string out;
  std::string preview;
  std::vector<int> window = {7, 7};
  std::vector<float> scales = {1.0f};
  float gradient_sigma = 1.0f;
};

int run_orient(const OrientOptions& o) {
  imaging::OrientCommandArgs args;
  args.photo = o.photo;
  args.out = o.out;
  if (!o.preview.empty()) args.preview = o.preview;
  args.params.window_x = o.window.at(0);
  args.params.window_y = o.window.at(1);
  args.params.scales = o.scales;
  args.params.gradient_sigma = o.gradient_sigma;
  TerminalProgress progress;
  auto summary = imaging::run_orient(args, progress);
  if (!summary) return report(summary.error());
  return kExitOk;
}

}  // namespace

void add_orient_command(CLI::App& app, Action& r_action) {
  auto options = std::make_shared<OrientOptions>();
  CLI::App* cmd = app.add_subcommand(
      "orient",
      "Compute the 2D orientation field of a photo (structure tensor): FIELD holds the angle "
      "along the strands (radians in [0, pi), from +x toward +y rows) and a confidence in [0, 1]");
  cmd->add_option("PHOTO", options->photo, "Reference photo: PNG, JPEG, TIFF or OpenEXR")
      ->required();
  cmd->add_option("--out", options->out, "Orientation field to write: .exr or .tif (2 channels)")
      ->required();
  cmd->add_option("--preview", options->preview,
                  "Also write a PNG: hue = angle, brightness = confidence");
  cmd->add_option("--window", options->window,
                  "Structure-tensor window M N in pixels (columns rows), odd")
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--scales", options->scales,
                  "Window multipliers; per pixel the most confident scale wins (e.g. 1 2 3)")
      ->expected(1, 16)
      ->capture_default_str();
  cmd->add_option("--gradient-sigma", options->gradient_sigma,
                  "Derivative-of-Gaussian scale in pixels")
      ->capture_default_str();
  cmd->callback([options, &r_action] { r_action = [options] { return run_orient(*options); }; });
}

}  // namespace coif::cli
