#pragma once
// The 3D orientation field (paper section 4): one unit vector per voxel, defined in every cell of
// the volume's grid so that strands can sample it anywhere in the box, plus the two ways the
// growth stage reads it between cell centres.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/volume/grid.h"

namespace coif::field {

struct OrientationField {
  volume::Grid grid;
  /// grid.count() unit vectors, x-fastest like the volume. Every cell has one: removed cells,
  /// cells sealed off from all constraints and cells whose solved vector was ~0 (opposing
  /// constraints meeting) take the direction of the nearest cell that has its own (6-connected
  /// breadth-first search, ties broken by search order).
  std::vector<glm::vec3> direction;
  /// grid.count() flags: 1 where the direction is the cell's own (solved or constrained),
  /// 0 where it was filled in from a neighbour.
  std::vector<std::uint8_t> own;
};

/// Trilinear interpolation of the cell-centre vectors at p (cm), normalised. Points outside the
/// box are clamped to the nearest cell centres. Where the eight vectors cancel (|sum| ~ 0), the
/// vector of the cell containing p is returned.
glm::dvec3 sample(const OrientationField& field, const glm::dvec3& p);

/// The paper's growth rule: the weighted average of the 3x3x3 cells around the cell containing
/// p, with Gaussian weights exp(-|p - c|^2 / h^2) of the distance from p to each cell centre c
/// (h = cell size), over the cells that have their own direction; normalised. Falls back to
/// sample() where no such cell is near or the average cancels.
glm::dvec3 sample_neighbourhood(const OrientationField& field, const glm::dvec3& p);

}  // namespace coif::field
