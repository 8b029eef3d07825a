#pragma once
// Normalisation and hole filling of a solved field (internal to coif::field).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/field/orientation_field.h"

namespace coif::field::detail {

/// Gives every cell with own[i] == 0 the direction of the nearest cell with own[i] == 1
/// (multi-source 6-connected BFS; ties go to the source first in index order). Only sources next
/// to a hole are queued: the others never claim a cell, so the result is that of the full
/// multi-source search. Returns the number of filled cells.
std::int64_t fill_from_nearest(OrientationField& field);

}  // namespace coif::field::detail
