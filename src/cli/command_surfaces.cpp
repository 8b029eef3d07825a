// `coif surfaces PROJECT --out FILE.ply [--ascii] [--thickness CM] [--save-template FILE.json
// [--surface I]]`: every guide surface of a project (sketched, then templates) with its flow as
// PLY vertex properties. All the work is surfaces::run_surfaces_command(); this file maps options.
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "coif/core/progress.h"
#include "coif/project/project_io.h"
#include "coif/surfaces/surfaces_command.h"
#include "command.h"

namespace coif::cli {
namespace {

struct SurfacesOptions {
  std::string project;
  std::string out;
  bool ascii = false;
  std::optional<double> thickness;  // default: the project's parameters.sketch.thickness
  std::string save_template;
  int surface = 0;
};

int run_surfaces(const SurfacesOptions& o) {
  surfaces::SurfacesCommandArgs args;
  args.project = o.project;
  args.out = o.out;
  args.encoding = o.ascii ? surfaces::PlyEncoding::Ascii : surfaces::PlyEncoding::BinaryLittleEndian;
  // One thickness for the build and the previews: the project's unless told otherwise.
  if (o.thickness) {
    args.build.sketch.lift.thickness = *o.thickness;
  } else {
    auto doc = project::load_project(o.project);
    if (!doc) return report(doc.error());
    args.build.sketch.lift.thickness = doc->parameters.sketch.thickness;
  }
  if (!o.save_template.empty()) args.save_template = o.save_template;
  args.template_surface = o.surface;
  TerminalProgress progress;
  auto summary = surfaces::run_surfaces_command(args, progress);
  if (!summary) return report(summary.error());
  fmt::print("{} guide surface(s), {} vertices, {} triangles -> {}\n", summary->surfaces,
             summary->vertices, summary->triangles, o.out);
  return kExitOk;
}

}  // namespace

void add_surfaces_command(CLI::App& app, Action& r_action) {
  auto options = std::make_shared<SurfacesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "surfaces",
      "Build a project's guide surfaces (strokes woven into meshes, then placed templates) and "
      "write them as PLY with the flow as vertex properties flow_x flow_y flow_z");
  cmd->add_option("PROJECT", options->project, "Project file (.coif)")->required();
  cmd->add_option("--out", options->out, "PLY file to write")->required();
  cmd->add_flag("--ascii", options->ascii, "Write ASCII PLY instead of binary little-endian");
  cmd->add_option("--thickness", options->thickness,
                  "Hair layer above the skin where strokes are lifted onto the head, cm "
                  "(default: the project's parameters.sketch.thickness, as the build uses)")
      ->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--save-template", options->save_template,
                  "Also save one surface as a reusable template (JSON, generator \"mesh\")");
  cmd->add_option("--surface", options->surface,
                  "Which surface --save-template saves (0 = the project's first)")
      ->capture_default_str();
  cmd->callback([options, &r_action] { r_action = [options] { return run_surfaces(*options); }; });
}

}  // namespace coif::cli
