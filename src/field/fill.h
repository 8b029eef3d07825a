#pragma once
// Normalisation and hole filling of a solved field (internal to coif::field).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/field/orientation_field.h"

namespace coif::field::detail {

/// Turns raw per-cell vectors (grid.count(), double) into unit directions: vectors shorter than
/// `min_length` and cells with own[i] == 0 take the direction of the nearest cell that has a
/// valid one (multi-source 6-connected BFS). Returns the number of filled cells.
std::int64_t normalise_and_fill(const std::vector<glm::dvec3>& raw, double min_length,
                                OrientationField& field);

}  // namespace coif::field::detail
