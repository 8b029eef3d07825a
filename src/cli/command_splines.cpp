// `coif splines PROJECT --view front --out FILE.png [--thickness CM]`: one view's photo with its
// orientation field (a faint hue overlay) and its strokes' splines and control points, drawn so
// a person can check the snapping. All the work is sketch::run_splines_command().
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "coif/core/progress.h"
#include "coif/project/project_io.h"
#include "coif/sketch/splines_command.h"
#include "command.h"

namespace coif::cli {
namespace {

struct SplinesOptions {
  std::string project;
  std::string view = "front";
  std::string out;
  std::optional<double> thickness;  // default: the project's parameters.sketch.thickness
};

int run_splines(const SplinesOptions& o) {
  sketch::SplinesCommandArgs args;
  args.project = o.project;
  args.view = o.view;
  args.out = o.out;
  // One thickness for the build and the previews: the project's unless told otherwise.
  if (o.thickness) {
    args.sketch.lift.thickness = *o.thickness;
  } else {
    auto doc = project::load_project(o.project);
    if (!doc) return report(doc.error());
    args.sketch.lift.thickness = doc->parameters.sketch.thickness;
  }
  TerminalProgress progress;
  auto summary = sketch::run_splines_command(args, progress);
  if (!summary) return report(summary.error());
  fmt::print("view {}: {} stroke(s), control points snapped by up to {:.2f} px -> {}\n",
             summary->view, summary->strokes, summary->max_snap_px, o.out);
  return kExitOk;
}

}  // namespace

void add_splines_command(CLI::App& app, Action& r_action) {
  auto options = std::make_shared<SplinesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "splines",
      "Draw one view's photo, its orientation field and its strokes' splines (yellow), drawn "
      "(grey rings) and snapped (filled) control points and the lifted curve (cyan)");
  cmd->add_option("PROJECT", options->project, "Project file (.coif)")->required();
  cmd->add_option("--view", options->view,
                  "The view: a side (front, back, left, right, other) or a view index")
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Image to write (.png)")->required();
  cmd->add_option("--thickness", options->thickness,
                  "Hair layer above the skin where strokes are lifted onto the head, cm "
                  "(default: the project's parameters.sketch.thickness, as the build uses)")
      ->check(CLI::Range(0.0, 20.0));
  cmd->callback([options, &r_action] { r_action = [options] { return run_splines(*options); }; });
}

}  // namespace coif::cli
