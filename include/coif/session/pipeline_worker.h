#pragma once
// Runs the Pipeline (pipeline/pipeline.h) on a background thread so the UI never waits for a
// field solve, and hands the UI immutable snapshots of its outputs, shaped for drawing.
//
//   PipelineWorker worker;                                 // starts the thread
//   worker.submit(session.document(), session.take_dirty(), session.revision());
//   ...each frame:
//   auto snap = worker.latest();                           // nullptr until the first update
//   WorkerProgress p = worker.progress();                  // busy, stage name, fraction
//   if (cancel_clicked) worker.cancel();
//
// Superseding: the worker keeps at most one pending submission; a newer one replaces it (their
// dirty masks are merged, so no invalidation is lost). When a submission arrives while an update
// runs, the running update is cancelled (Progress::request_cancel) when the new edit dirties the
// stage being computed or an earlier one, because that stage's result would be recomputed
// anyway; otherwise (the edit only touches later stages, e.g. a styling slider during the field
// solve) the running update finishes, is published, and the new one follows. While the head
// loads (it cannot stop midway; the cancel takes effect right after it) every edit cancels.
// Stages finished before a cancel keep their outputs (Pipeline::update's contract) and the
// cancelled stage stays dirty, so only the cancelled stage's partial work is lost. A superseded
// update is still published (outcome Superseded) so the stages it finished, e.g. the splines
// of a stroke being dragged, show at once.
//
// The worker owns the Pipeline and its caches (a stroke edit recomputes sketch..styling only).
// Snapshots share the parts that did not change with the previous snapshot (shared_ptr), so a
// styling edit does not copy the volume. Destruction cancels the running update and joins.
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/pipeline/pipeline.h"
#include "coif/project/dirty.h"
#include "coif/project/document.h"
#include "coif/volume/volume.h"

namespace coif::session {

/// A triangle mesh for drawing (a guide surface, the head).
struct DrawMesh {
  std::string name;                    ///< "surfaces[0]", "templates[1] (bun)", "head"
  std::vector<glm::vec3> positions;    ///< #V positions, world cm
  std::vector<glm::vec3> normals;      ///< #V unit normals (head) or empty
  std::vector<glm::vec3> flow;         ///< #V unit flow directions (guide surfaces) or empty
  std::vector<std::uint32_t> indices;  ///< 3*#T vertex indices, counter-clockwise
};

/// One stroke's splines, sampled as polylines for drawing.
struct StrokeCurves {
  int view = 0;                          ///< index into Document::views
  int stroke = 0;                        ///< index into that view's strokes
  std::vector<glm::vec2> photo;          ///< the 2D spline, photo pixels (x right, y down)
  std::vector<glm::vec2> control;        ///< its control points after snapping, photo pixels
  std::vector<glm::vec3> lifted;         ///< the lifted 3D spline, world cm
  std::vector<glm::vec3> lifted_control; ///< the lifted control points, world cm
};

/// What a volume cell shows as. One state per cell, by priority: Hidden, Deleted, Selected win
/// over the cell's kind (a selected surface cell shows as Selected).
enum class CellState : std::uint8_t {
  Free,      ///< unknown of the solve
  Surface,   ///< constrained by a guide surface
  Scalp,     ///< constrained to the scalp normal
  Skin,      ///< constrained to gravity x skin normal
  Body,      ///< removed: inside the head/body
  Deleted,   ///< pruned by the user
  Selected,  ///< in the volume tools' selection
  Hidden,    ///< hidden from display by the user
};
std::string_view to_string(CellState s);
/// The state of a cell from its kind and CellMark bits (priority as above).
CellState cell_state(volume::CellKind kind, std::uint8_t marks);

struct VolumeCells {
  glm::ivec3 dims{0};            ///< cells along x, y, z
  glm::vec3 origin{0.0f};        ///< minimum corner, world cm
  float cell_size = 0;           ///< cell edge, cm
  /// dims.x*dims.y*dims.z states, cell (i, j, k) at i + dims.x * (j + dims.y * k).
  std::vector<CellState> state;
  std::vector<volume::CellKind> kind;  ///< same layout: the kind under the marks
  std::vector<std::uint8_t> marks;     ///< same layout: volume::CellMark bits
};

/// One view's 2D orientation field (imaging stage), for the photo overlay.
struct ViewField {
  int width = 0, height = 0;     ///< photo pixels; 0 x 0 when the view needs no field
  std::vector<float> angle;      ///< width*height radians in [0, pi), row-major, y down
  std::vector<float> confidence; ///< width*height in [0, 1]
};

/// One view's hair mask as the volume stage's visual hull saw it (after the brush edits), for
/// the Mask tool's overlay.
struct ViewMask {
  int width = 0, height = 0;       ///< photo pixels; 0 x 0 when no mask was made for the view
  std::vector<std::uint8_t> hair;  ///< width*height, 1 = hair, row-major, y down
  bool used = false;               ///< it carved the volume
  std::string method;              ///< "alpha", "segment", or ""
  std::string skipped;             ///< why it carves nothing ("" when used)
};

/// How an update ended.
enum class UpdateOutcome : std::uint8_t {
  Done,        ///< every stage succeeded
  Failed,      ///< a stage failed: status holds its message (naming the stage's input)
  Cancelled,   ///< cancel() stopped it
  Superseded,  ///< a newer submission stopped it; the stages finished before are published
};
std::string_view to_string(UpdateOutcome o);

/// The pipeline's outputs at one revision of the document. Immutable once published.
/// Each part is null when the pipeline has never produced it; `current[stage]` tells whether a
/// part belongs to `revision` (false: left over from an earlier revision because this update
/// failed or was cancelled before that stage; the UI may draw it greyed out).
struct PipelineSnapshot {
  std::uint64_t revision = 0;   ///< the submission's revision
  UpdateOutcome outcome = UpdateOutcome::Done;
  Status status;                ///< success for Done, else the error (Cancelled kind for both
                                ///< Cancelled and Superseded)
  /// Parts by pipeline::PipelineStage: head, imaging (fields), sketch (curves), surfaces,
  /// volume (cells and view masks), field (no part of its own: the orientation field stays in the worker), growth
  /// (grown_strand_count), styling (strands).
  std::array<bool, pipeline::kPipelineStageCount> current{};

  std::shared_ptr<const DrawMesh> head;
  std::shared_ptr<const std::vector<ViewField>> view_fields;    ///< one per view
  std::shared_ptr<const std::vector<StrokeCurves>> curves;      ///< every stroke, view order
  std::shared_ptr<const std::vector<DrawMesh>> surfaces;        ///< guide surfaces
  std::shared_ptr<const VolumeCells> volume;
  std::shared_ptr<const std::vector<ViewMask>> view_masks;      ///< one per view (volume stage)
  std::shared_ptr<const Strands> strands;                       ///< final (styled) strands
  std::size_t grown_strand_count = 0;                           ///< strands before styling
  std::vector<pipeline::StageReport> reports;                   ///< every stage, in order
  double update_seconds = 0;                                    ///< wall time of this update

  /// True when every part belongs to `revision` and the update succeeded.
  bool complete() const;
};

/// The worker's progress, readable from the UI thread at any time.
struct WorkerProgress {
  bool busy = false;              ///< an update is running or pending
  std::string stage;              ///< the running stage ("field"), "" when idle
  double fraction = 0;            ///< of the running stage, [0, 1]
  int stage_index = -1;           ///< PipelineStage of the running stage, -1 when idle
  std::uint64_t revision = 0;     ///< of the running update
};

/// The superseding rule above: true when a submission dirtying `new_dirty` should cancel an
/// update that is computing pipeline stage `running_stage` (a PipelineStage index; -1 when it
/// is between stages or has not begun one).
bool supersede_cancels(project::StageMask new_dirty, int running_stage);

class PipelineWorker {
 public:
  explicit PipelineWorker(pipeline::PipelineOptions options = {});
  ~PipelineWorker();
  PipelineWorker(const PipelineWorker&) = delete;
  PipelineWorker& operator=(const PipelineWorker&) = delete;

  /// Queues the document at `revision` with the stages `dirty` since the last submission
  /// (EditSession::take_dirty). Replaces a pending submission (masks merged); may cancel the
  /// running update (see the top of this file). Revisions must not decrease.
  void submit(project::Document doc, project::StageMask dirty, std::uint64_t revision);
  /// Changes the pipeline options (a strand count override for a fast preview) from the next
  /// update on; dirties growth when the strand count changes. Queues an update of the last
  /// submitted document when nothing is pending (before the first submit: only stores them).
  void set_options(pipeline::PipelineOptions options);

  /// The newest published snapshot, or nullptr before the first update finished.
  std::shared_ptr<const PipelineSnapshot> latest() const;
  WorkerProgress progress() const;
  /// An update is running or pending.
  bool busy() const;
  /// Cancels the running update and drops the pending one; the cancelled update is published
  /// with an ErrorKind::Cancelled status. The next submit() starts again.
  void cancel();
  /// Holds new updates back: the running one (if any) finishes, submissions keep merging into
  /// one pending job until resume(). (For batches of edits that should be one update, and for
  /// tests that need the merge to happen whatever the thread timing.)
  void pause();
  void resume();

  /// Blocks until a snapshot of at least `revision` is published and nothing is pending or
  /// running, or `timeout` passes; true when it was. (Exports, tests.)
  bool wait_for(std::uint64_t revision, std::chrono::milliseconds timeout) const;

  /// Updates started since the worker was made (for tests and the status line).
  int updates_started() const { return updates_started_.load(); }

 private:
  class Reporter;
  struct Job {
    std::optional<project::Document> doc;  ///< nullopt: the pipeline's document stays
    project::StageMask dirty = 0;
    std::uint64_t revision = 0;
    std::optional<pipeline::PipelineOptions> options;
  };
  void run();
  void run_job(Job job);
  std::shared_ptr<const PipelineSnapshot> make_snapshot(const Job& job, const Status& status,
                                                        UpdateOutcome outcome, double seconds);

  std::unique_ptr<pipeline::Pipeline> pipeline_;  // touched by the worker thread only
  std::unique_ptr<Reporter> reporter_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<Job> pending_;
  bool running_ = false;
  bool stop_ = false;
  std::uint64_t running_revision_ = 0;
  std::uint64_t last_submitted_ = 0;
  bool submitted_ = false;
  std::optional<pipeline::PipelineOptions> early_options_;  // set_options before any submit
  bool user_cancel_ = false;  // the running update is being cancelled by cancel()
  bool paused_ = false;       // pause(): pending jobs wait for resume()
  std::shared_ptr<const PipelineSnapshot> latest_;
  std::atomic<int> updates_started_{0};
  std::thread thread_;
};

}  // namespace coif::session
