#pragma once
// `coif build PROJECT --out HAIR.glb [--strands N] [--report REPORT.json]` as a library call, so
// the command-line file stays thin and tests can run it: loads the project, runs every stage of
// a Pipeline with one progress bar per stage, exports the final strands through coif::io (the
// format by the extension of --out; glTF files also get the head mesh, .hair files a sidecar with
// the head, its scalp uv and the hair colour: coif/io/hair_sidecar.h), and writes a JSON report.
//
// Report (REPORT.json), times in seconds:
//   {"project": "...", "out": "...", "total_seconds": t, "threads": n,
//    "stages": [{"stage": "head", "available": true, "seconds": t,
//                "sizes": {"vertices": ..., ...}}, ...]}
// one entry per pipeline stage in order (sizes as in pipeline.h's StageReport), plus
// {"stage": "export", "seconds": t, "sizes": {"strands", "points", "bytes"}}.
#include <filesystem>
#include <optional>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/pipeline/pipeline.h"
#include "coif/pipeline/strand_accounting.h"

namespace coif::pipeline {

struct BuildArgs {
  std::filesystem::path project;
  std::filesystem::path out;                    ///< .glb .gltf .hair .data .usda
  std::optional<int> strands;                   ///< overrides parameters.growth.strand_count
  std::optional<std::filesystem::path> report;  ///< JSON report
};

struct BuildSummary {
  std::vector<StageReport> stages;
  double export_seconds = 0;
  double total_seconds = 0;
  std::size_t strands = 0, points = 0;
  /// The strand count asked for (--strands or parameters.growth.strand_count); with the
  /// stages' reports it says where the others went (strand_accounting.h).
  std::int64_t asked = 0;
};

/// Checks the arguments (output extension, report folder, strand count) before any work, then
/// builds and writes. Errors: BadInput/NotFound for the project or its files, Internal for
/// failures of the machinery; each names the file or option.
Result<BuildSummary> run_build(const BuildArgs& args, Progress& progress = null_progress());

}  // namespace coif::pipeline
