#pragma once
// Each `coif` subcommand lives in its own file and registers itself with CLI11 through one
// add_*_command function; the callback it installs returns the process exit status.
#include <functional>

#include <CLI/CLI.hpp>

#include "coif/core/result.h"

namespace coif::cli {

/// Exit statuses of the `coif` command.
enum ExitStatus : int { kExitOk = 0, kExitBadInput = 1, kExitInternal = 2 };

/// Maps an error to its exit status and prints it on stderr for the user.
int report(const Error& error);

/// What a subcommand does once its arguments parsed; returns an exit status.
using Action = std::function<int()>;

void add_head_command(CLI::App& app, Action& r_action);
void add_check_command(CLI::App& app, Action& r_action);
void add_info_command(CLI::App& app, Action& r_action);
void add_orient_command(CLI::App& app, Action& r_action);
void add_render_command(CLI::App& app, Action& r_action);
void add_surfaces_command(CLI::App& app, Action& r_action);
void add_splines_command(CLI::App& app, Action& r_action);
void add_build_command(CLI::App& app, Action& r_action);
void add_score_command(CLI::App& app, Action& r_action);
void add_fidelity_command(CLI::App& app, Action& r_action);
void add_suggest_command(CLI::App& app, Action& r_action);
void add_open_command(CLI::App& app, Action& r_action);
void add_params_command(CLI::App& app, Action& r_action);
/// `coif` with no subcommand: the app on an untitled document.
int run_default_app();

}  // namespace coif::cli
