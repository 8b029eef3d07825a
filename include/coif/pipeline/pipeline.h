#pragma once
// The Pipeline (ARCHITECTURE.md): the cached output of every stage of one project and a dirty
// flag per stage. An edit marks its stage and every stage after it dirty (project/dirty.h);
// update() recomputes only the dirty stages, in data-flow order, so the GUI re-solves the field
// after a stroke edit without reloading photos. The GUI and the CLI (`coif build`) drive it.
//
//   stage      cached output                                 recomputed when
//   head       head::HeadModel                               the document's "head" changes
//   imaging    one 2D orientation field per view             Imaging is dirty
//   sketch     2D and lifted 3D splines of every stroke      Sketch is dirty
//   surfaces   guide surfaces (sketched, then templates)     Surfaces is dirty
//   volume     voxel grid with edits and constraints         Volume is dirty (the body removal
//                                                            is kept while grid and head stay)
//   field      3D orientation field (a FieldSolver kept      Field is dirty (warm start from
//              across updates)                               the previous solution)
//   growth     strands before styling                        Growth is dirty
//   styling    strands after the styling steps               Styling is dirty
// The sketch and surfaces stages take part when their libraries are in the build (CMake adds
// them when the coif::sketch / coif::surfaces targets exist); likewise styling. Without one, its
// output is empty (no guide surfaces; strands unstyled) and update() logs a warning when the
// document asks for it.
//
// Not thread-safe: one thread drives a Pipeline; stages parallelise inside.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/field/field_solve.h"
#include "coif/growth/strands.h"
#include "coif/head/head_model.h"
#include "coif/imaging/orientation_field.h"
#include "coif/pipeline/photo_masks.h"
#include "coif/project/commands.h"
#include "coif/project/dirty.h"
#include "coif/project/document.h"
#include "coif/project/validate.h"
#include "coif/volume/volume.h"
#include "coif/volume/voxelize.h"

namespace coif::sketch {
struct Sketch;
}

namespace coif::pipeline {

/// The stages the Pipeline reports on, in data-flow order (head first: it is loaded once and
/// read by sketch, volume, growth and styling).
enum class PipelineStage : std::uint8_t {
  Head, Imaging, Sketch, Surfaces, Volume, Field, Growth, Styling,
};
inline constexpr int kPipelineStageCount = 8;
std::string_view to_string(PipelineStage s);

/// What one stage did in its last run.
struct StageReport {
  PipelineStage stage = PipelineStage::Head;
  int runs = 0;               ///< recomputations since the Pipeline was made
  bool ran_last_update = false;
  bool available = true;      ///< false when the stage's library is not in this build
  double seconds = 0;         ///< wall-clock time of its last run
  /// Sizes of its last output, by name, in a fixed order per stage: head "vertices",
  /// "triangles", "scalp_cm2"; imaging "views", "fields", "pixels"; sketch "strokes";
  /// surfaces "surfaces", "triangles"; volume "cells", "free", "surface", "scalp", "skin",
  /// "body", "deleted", "carved" (outside the photo hull), "hull_views" (views that
  /// carved), "masks_computed" (hair masks computed from photos so far: cache misses);
  /// field "unknowns", "iterations" (largest of the three components),
  /// "levels", "converged", "warm"; growth "follicles", "strands", "points", "steps",
  /// "stopped_length", "stopped_edge", "stopped_wall", "stopped_body" (stuck at a wall or the
  /// body), "slid_body", "slid_wall" (strands deflected by them at least once), "dropped",
  /// "body_tests", "follicle_seconds", "grow_seconds", "mean_length_cm", "bald" (of
  /// "dropped", the roots the length map made bald); styling "steps",
  /// "strands", "points".
  std::vector<std::pair<std::string, double>> sizes;
};

/// Problems of `doc` that only a stage can judge, found without running anything: every styling
/// step's tool, parameters and selection. `coif check` reports them, and update() refuses to
/// start on them, so a bad step fails a build at once instead of after the growth stage.
std::vector<project::Problem> check_stage_inputs(const project::Document& doc);

struct PipelineOptions {
  /// Overrides parameters.growth.strand_count (`coif build --strands`).
  std::optional<int> strand_count;
};

class Pipeline {
 public:
  explicit Pipeline(project::Document doc, PipelineOptions options = {});
  ~Pipeline();
  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;

  const project::Document& document() const;
  /// Replaces the document (after an undo, a redo or the GUI's own History::apply) and marks
  /// `dirty` (each set stage and every stage after it).
  void set_document(project::Document doc, project::StageMask dirty = project::kAllStages);
  /// Applies an edit to the pipeline's document (project::apply_command: validated, unchanged
  /// on error) and marks the stages it invalidates (project::dirty_stages).
  Status apply(const project::Command& command);
  /// Marks stages dirty; a set stage dirties every stage after it as well.
  void mark_dirty(project::StageMask mask);
  /// Dirty stages (project::Stage bits; Render is never recomputed here).
  project::StageMask dirty() const;

  void set_options(const PipelineOptions& options);
  const PipelineOptions& options() const;

  /// Recomputes the dirty stages in order, each as one progress stage. On error the stage that
  /// failed and the ones after it stay dirty (their previous outputs are dropped), the ones
  /// before it keep their new outputs; the error names the stage's input.
  Status update(Progress& progress = null_progress());
  /// Like update(), but stops after stage `last` (the stages after it stay dirty): `coif
  /// check` weaves the guide surfaces without growing hair.
  Status update_through(project::Stage last, Progress& progress = null_progress());

  // Outputs; each is valid once update() has computed it (asserts otherwise).
  const head::HeadModel& head() const;
  /// One per view (empty where a view needs no field).
  const std::vector<imaging::OrientationField>& view_fields() const;
  /// The sketch stage's strokes (fitted, snapped and lifted), for drawing them; nullptr before
  /// it ran, after it failed, and in a build without the sketch and surfaces stages.
  const sketch::Sketch* sketch() const;
  /// The guide surfaces (sketched, then templates) as the volume stage borrows them; they
  /// point into the pipeline's cache and stay valid until the next update().
  std::vector<volume::SurfaceView> surface_views() const;
  const volume::Volume& volume() const;
  /// The photos' hair masks of the visual hull (cached across updates; empty states before
  /// the volume stage ran with the hull on).
  const PhotoMasks& photo_masks() const;
  const field::OrientationField& field() const;
  /// Strands before styling.
  const Strands& grown_strands() const;
  /// Strands after the styling steps: the pipeline's final hair.
  const Strands& strands() const;

  const StageReport& report(PipelineStage stage) const;
  /// Every stage's report, in order.
  std::vector<StageReport> reports() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace coif::pipeline
