// `coif check PROJECT`: validates a project file and prints every problem by its JSON path.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "coif/pipeline/pipeline.h"
#include "coif/project/project_io.h"
#include "command.h"

namespace coif::cli {
namespace {

int run_check(const std::filesystem::path& path) {
  std::vector<project::Problem> problems = project::check_project(path);
  // A document that reads also gets the checks only a stage can make (styling steps' tools and
  // parameters), so `check` passes exactly the projects `build` accepts.
  const bool reads = std::none_of(problems.begin(), problems.end(), [](const project::Problem& p) {
    return p.severity == project::Severity::Error;
  });
  if (reads) {
    project::LoadOptions lo;
    lo.check_files = false;
    if (auto doc = project::load_project(path, lo))
      for (project::Problem& p : pipeline::check_stage_inputs(*doc)) problems.push_back(std::move(p));
  }
  int errors = 0, warnings = 0;
  for (const auto& p : problems) {
    const bool is_error = p.severity == project::Severity::Error;
    (is_error ? errors : warnings) += 1;
    // Errors on stderr (where scripts look), warnings too: stdout carries only the verdict.
    fmt::print(stderr, "{}: {}: {}\n", path.string(), is_error ? "error" : "warning", p.text());
  }
  if (errors > 0) {
    fmt::print(stderr, "{}: {} error(s), {} warning(s)\n", path.string(), errors, warnings);
    return kExitBadInput;
  }
  fmt::print("{}: ok ({} warning(s))\n", path.string(), warnings);
  return kExitOk;
}

}  // namespace

void add_check_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a project file and print every problem by its JSON path");
  auto path = std::make_shared<std::string>();
  cmd->add_option("PROJECT", *path, "The .coif project file")->required();
  cmd->callback([&r_action, path] { r_action = [path] { return run_check(*path); }; });
}

}  // namespace coif::cli
