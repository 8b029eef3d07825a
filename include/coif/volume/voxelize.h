#pragma once
// Guide-surface voxelization (paper section 4): each triangle marks the cells it overlaps
// (separating-axis test over the cells of its bounding box), and each marked cell takes the
// area-weighted mean flow of its triangles, where the weight is the area of the triangle clipped
// to the cell (so a triangle that grazes a corner counts little, one that crosses it counts fully)
// and the flow is interpolated at the clipped piece's centroid.
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/volume/volume.h"

namespace coif::volume {

/// One guide surface, borrowed from the surfaces stage.
struct SurfaceView {
  std::span<const glm::dvec3> vertices;    ///< #V positions, cm
  std::span<const glm::ivec3> triangles;   ///< #T vertex index triples
  std::span<const glm::dvec3> flow;        ///< #V flow vectors (any length; direction used)
};

struct VoxelizeStats {
  std::int64_t cells = 0;          ///< cells that became Surface
  std::int64_t cancelled = 0;      ///< overlapped cells left free: their flows summed to ~0
  std::int64_t skipped_removed = 0;///< overlapped cells that are body or deleted
};

/// Marks the cells the surfaces overlap as CellKind::Surface with their mean flow. Surfaces win
/// over scalp and skin constraints (the artist's explicit intent); body cells stay removed, and
/// deleted cells stay deleted (their flow is kept under the mark for a later Reset or Undo).
/// Cells with flows that cancel out (|mean| < 1e-6 of the mean length) stay free.
/// Refuses (naming the surface and the triangle or vertex) out-of-range indices, a flow array
/// of the wrong length, and non-finite positions or flows.
Result<VoxelizeStats> voxelize_surfaces(Volume& volume, std::span<const SurfaceView> surfaces,
                                        Progress& progress = null_progress());

}  // namespace coif::volume
