// `coif build PROJECT --out HAIR.glb [--strands N] [--report REPORT.json]`: the whole pipeline
// (photos, orientation fields, splines, surfaces, volume, field, growth, styling) and the export.
// All the work is pipeline::run_build(); this file maps options and prints a summary.
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "coif/core/progress.h"
#include "coif/pipeline/build_command.h"
#include "command.h"

namespace coif::cli {
namespace {

struct BuildOptions {
  std::string project;
  std::string out;
  std::optional<int> strands;
  std::string report;
};

int run_build(const BuildOptions& o) {
  pipeline::BuildArgs args;
  args.project = o.project;
  args.out = o.out;
  args.strands = o.strands;
  if (!o.report.empty()) args.report = o.report;
  TerminalProgress progress;
  auto summary = pipeline::run_build(args, progress);
  if (!summary) return report(summary.error());
  // Every strand asked for is accounted for, lost ones by reason (issue #18: no silent drops).
  const auto strands = pipeline::account_strands(summary->stages, summary->asked);
  fmt::print("{}: {} strands, {} points in {:.2f} s\n  {}\n", o.out, summary->strands,
             summary->points, summary->total_seconds, pipeline::describe_strands(strands));
  return kExitOk;
}

}  // namespace

void add_build_command(CLI::App& app, Action& r_action) {
  auto options = std::make_shared<BuildOptions>();
  CLI::App* cmd = app.add_subcommand(
      "build", "Build the hair of a project (every stage) and export it");
  cmd->add_option("PROJECT", options->project, "Project file (.coif)")->required();
  cmd->add_option("--out", options->out, "Hair file to write: .glb .gltf .hair .data .usda")
      ->required();
  cmd->add_option("--strands", options->strands,
                  "Number of strands (overrides parameters.growth.strand_count)");
  cmd->add_option("--report", options->report,
                  "Also write a JSON report of each stage's time and size");
  cmd->callback([options, &r_action] { r_action = [options] { return run_build(*options); }; });
}

}  // namespace coif::cli
