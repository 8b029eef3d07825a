#pragma once
// The project's volume section (document.h) in the volume stage's terms: the grid spec (auto box
// around the head and guide surfaces, or the explicit box) and the pruning edits.
#include <cmath>
#include <span>
#include <vector>

#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/volume/volume.h"
#include "coif/volume/volume_edit.h"
#include "coif/volume/voxelize.h"

namespace coif::pipeline {

/// What else bounds the hair, for the automatic box.
struct AutoBoxHints {
  /// Longest strand, cm (parameters.growth.length); 0 = unknown (then the head's bounds say
  /// how far down hair may fall).
  double hair_length = 0;
  /// World box of the hair the photos show (their masks through the views' cameras), per
  /// axis; NaN on an axis no view measures.
  glm::dvec3 hair_min{NAN}, hair_max{NAN};
};

/// How far the automatic box reaches past the scalp's bounding box, cm: room for the hair's
/// own thickness over the crown and sides and for lengths falling down the back, so that the
/// box's faces never cut the hair flat (issue 12: a bob's crown ended in a plane at the box).
inline constexpr double kAutoBoxAbove = 8.0;
inline constexpr double kAutoBoxSides = 8.0;
inline constexpr double kAutoBoxBehind = 10.0;

/// Auto bounds, grown by bounds.margin at the end: the union of
///   - the head's bounding box (head, neck, shoulders: hair may lie on any of them),
///   - the scalp's bounding box grown kAutoBoxAbove up, kAutoBoxSides to both sides and
///     kAutoBoxBehind backwards, and down by hints.hair_length (clamped to the head's bottom),
///   - every surface vertex,
///   - the photos' hair extent (hints.hair_min / hair_max), clamped to 30 cm around the head,
/// Explicit bounds: as given. Errors name "volume.bounds" / "volume.cell_size".
Result<volume::VolumeSpec> volume_spec(const project::Volume& v, const head::HeadModel& head,
                                       std::span<const volume::SurfaceView> surfaces,
                                       const AutoBoxHints& hints = {});

/// The document's edit records as volume edits, in order (unselect with a shape becomes a
/// select with mode Remove; without one, clearing the selection).
std::vector<volume::VolumeEdit> volume_edits(std::span<const project::VolumeEdit> edits);

}  // namespace coif::pipeline
