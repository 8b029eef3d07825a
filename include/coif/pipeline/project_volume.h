#pragma once
// The project's volume section (document.h) in the volume stage's terms: the grid spec (auto box
// around the head and guide surfaces, or the explicit box) and the pruning edits.
#include <span>
#include <vector>

#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/volume/volume.h"
#include "coif/volume/volume_edit.h"
#include "coif/volume/voxelize.h"

namespace coif::pipeline {

/// Auto bounds: the head's bounding box and every surface vertex, grown by bounds.margin.
/// Explicit bounds: as given. Errors name "volume.bounds" / "volume.cell_size".
Result<volume::VolumeSpec> volume_spec(const project::Volume& v, const head::HeadModel& head,
                                       std::span<const volume::SurfaceView> surfaces);

/// The document's edit records as volume edits, in order (unselect with a shape becomes a
/// select with mode Remove; without one, clearing the selection).
std::vector<volume::VolumeEdit> volume_edits(std::span<const project::VolumeEdit> edits);

}  // namespace coif::pipeline
