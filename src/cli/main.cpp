// The `coif` command: subcommands for batch work that drive the same stages as the app.
#include <cstdio>
#include <exception>
#include <string>

#include "coif/core/log.h"
#include "coif/core/parallel.h"
#include "coif/version.h"
#include "command.h"

namespace coif::cli {

int report(const Error& error) {
  log::error("{}", error.message);
  return error.kind == ErrorKind::Internal ? kExitInternal : kExitBadInput;
}

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Coif " COIF_VERSION_STRING
               ": model realistic 3D hairstyles from photos.\n"
               "Run `coif SUBCOMMAND --help` for the options of each subcommand; with no\n"
               "subcommand, the four-view app opens.",
               "coif"};
  app.set_version_flag("--version", std::string("coif ") + COIF_VERSION_STRING);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "debug, info, warning, error or off")
      ->capture_default_str();
  app.require_subcommand(0, 1);

  Action action;
  add_build_command(app, action);
  add_head_command(app, action);
  add_check_command(app, action);
  add_info_command(app, action);
  add_orient_command(app, action);
  add_render_command(app, action);
  add_surfaces_command(app, action);
  add_splines_command(app, action);
  add_score_command(app, action);
  add_fidelity_command(app, action);
  add_suggest_command(app, action);
  add_open_command(app, action);
  add_params_command(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0 in CLI11.
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  log::Level level;
  if (!log::parse_level(log_level, level)) {
    std::fprintf(stderr, "coif: --log-level %s: expected debug, info, warning, error or off\n",
                 log_level.c_str());
    return kExitBadInput;
  }
  log::set_level(level);
  return action ? action() : run_default_app();
}

}  // namespace
}  // namespace coif::cli

int main(int argc, char** argv) {
  coif::ensure_passive_omp_wait_policy(argv);
  try {
    return coif::cli::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coif: internal error: %s\n", e.what());
    return coif::cli::kExitInternal;
  }
}
