// `coif open [PROJECT]` (and `coif` with no subcommand): the four-view desktop app.
#include <memory>
#include <string>

#include "app.h"
#include "command.h"

namespace coif::cli {

namespace {

struct OpenOptions {
  std::string project;
  int width = 1600, height = 900;
  bool validation = false;
  bool exit_after_first_frame = false;
  int preview_strands = 0;
};

int run_open(const OpenOptions& o) {
  app::AppOptions a;
  if (!o.project.empty()) a.project = o.project;
  a.width = o.width;
  a.height = o.height;
  a.validation = o.validation;
  a.exit_after_first_frame = o.exit_after_first_frame;
  if (o.preview_strands > 0) a.preview_strands = o.preview_strands;
  return app::run_app(a);
}

}  // namespace

void add_open_command(CLI::App& app, Action& r_action) {
  auto o = std::make_shared<OpenOptions>();
  CLI::App* cmd = app.add_subcommand("open", "Open a project (or an empty one) in the four-view app");
  cmd->add_option("project", o->project, "The .coif project to open");
  cmd->add_option("--width", o->width, "Window width, screen coordinates")->check(CLI::Range(320, 16384));
  cmd->add_option("--height", o->height, "Window height, screen coordinates")->check(CLI::Range(240, 16384));
  cmd->add_flag("--validation", o->validation,
                "Enable the Khronos validation layer; any message makes the exit status 2");
  cmd->add_flag("--exit-after-first-frame", o->exit_after_first_frame,
                "Quit once the 3D view shows its first frame (start-up benchmark)");
  cmd->add_option("--preview-strands", o->preview_strands,
                  "Grow this many strands in the app instead of the project's count (faster previews)")
      ->check(CLI::Range(1, 2000000));
  cmd->callback([o, &r_action] { r_action = [o] { return run_open(*o); }; });
}

int run_default_app() { return run_open(OpenOptions{}); }

}  // namespace coif::cli
