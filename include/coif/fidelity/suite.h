#pragma once
// The fidelity suite's runner (issue #12 item 1, `coif fidelity`): for every groom,
//   1. generate the ground truth (fidelity/groom.h) and write it as DIR/<groom>/truth.hair;
//   2. render it from the front, left and back (fidelity/photos.h): DIR/<groom>/front.png ...,
//      keeping the truth's orientation AOV of each view;
//   3. trace at most 20 strokes on those photos into DIR/<groom>/<groom>.coif (fidelity/trace.h);
//   4. load that project and build it with pipeline::Pipeline (whatever the pipeline is today);
//   5. render the rebuilt hair from the same cameras and score each view against the truth's AOV
//      (compare_views) and the strands in 3D (compare_strands), fidelity/metrics.h;
//   6. write the side-by-side picture (photos above, rebuilt hair below, `thumb` px per view).
// The report (docs/fidelity.md) is written from the results by fidelity/report.h.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/fidelity/diagnose.h"
#include "coif/fidelity/lift_error.h"
#include "coif/fidelity/metrics.h"
#include "coif/fidelity/photos.h"
#include "coif/fidelity/stroke_mode.h"
#include "coif/fidelity/trace.h"
#include "coif/render/vulkan_context.h"

namespace coif::fidelity {

struct SuiteOptions {
  std::filesystem::path out_dir = "out/fidelity";  ///< DIR: one folder per groom
  /// Side-by-side pictures, one <groom>.png each; empty: none.
  std::filesystem::path images_dir;
  std::vector<std::string> grooms;  ///< names; empty: every groom
  int strands = 8000;               ///< truth strands, and the rebuilt project's strand_count
  std::uint64_t seed = 1;
  PhotoFraming framing;             ///< photo size and framing
  int thumb = 320;                  ///< px per view in the side-by-side picture
  TraceOptions trace;
  ViewCompareParams view_compare;
  VolumeCompareParams volume_compare;
  render::ContextOptions render_context;
  /// The projects built per groom, one result row each (fidelity/stroke_mode.h): the traced
  /// strokes by default; `coif fidelity --mode all` adds photos only and suggested strokes.
  std::vector<StrokeMode> modes = {StrokeMode::Traced};
  int suggested_strokes = 20;  ///< in the whole project (over the views), StrokeMode::Suggested
  /// Also score each stage's output against the truth (fidelity/diagnose.h: masks, hull,
  /// growth's reach, the field at the truth's cells); `coif fidelity --diagnose`.
  bool diagnose = false;
};

struct GroomResult {
  std::string name;               ///< the groom's, with ", photos only" etc. for other modes
  StrokeMode mode = StrokeMode::Traced;
  std::string description;
  int truth_strands = 0;
  int rebuilt_strands = 0;
  int strokes = 0;
  int surfaces = 0;
  std::array<ViewMetrics, 3> views{};  ///< kSuiteSides order
  VolumeMetrics volume{};
  /// The sketch stage's lifted depths against the truth (fidelity/lift_error.h), on the strokes
  /// as first traced (before any redraw: a redraw is what a failed lift costs the artist).
  LiftError lift{};
  int redraws = 0;                ///< surfaces redrawn because the surfaces stage refused them
  double truth_length_cm = 0;     ///< median
  double build_seconds = 0;       ///< the pipeline's update
  std::filesystem::path picture;  ///< the side-by-side PNG, or empty
  std::optional<Diagnosis> diagnosis;  ///< with SuiteOptions::diagnose
  /// When a stage failed for this groom (the others still run): what failed, with its message.
  std::string error;
};

struct SuiteRun {
  std::vector<GroomResult> grooms;
  std::string device;    ///< the Vulkan device that rendered
  double seconds = 0;    ///< wall-clock time of the whole run
};

/// Runs the suite. A groom whose build fails gets its error in GroomResult::error and the run
/// goes on; an unknown groom name or an unusable output folder fails the whole run first.
Result<SuiteRun> run_suite(const SuiteOptions& options, Progress& progress = null_progress());

/// Targets of issue #12, mean over the views / in 3D.
struct Targets {
  double direction_error_deg = 10.0;  ///< at most
  double iou = 0.85;                  ///< at least
  double occupancy_iou = 0.7;         ///< at least
  double direction_error_3d_deg = 15.0;  ///< at most
};

/// Mean of the views' direction errors and IoUs (NaN views skipped).
double mean_direction_error(const GroomResult& r);
double mean_iou(const GroomResult& r);
bool meets_targets(const GroomResult& r, const Targets& targets = {});

/// The markdown report: what the suite is, the command, machine and date, the targets, one
/// table per groom (views and 3D) with pass/fail, a summary table and the pictures (linked
/// relative to `doc_path`'s folder).
std::string format_report(const SuiteRun& run, const SuiteOptions& options,
                          const std::string& command, const std::filesystem::path& doc_path);

/// "CPU model, N threads" from /proc/cpuinfo (what the report's machine line says).
std::string describe_machine();

}  // namespace coif::fidelity
