#pragma once
// Keeps hair out of the head and body after a styling tool moved it. Tools that pull or offset
// points (wisps toward a cluster's mean, curls around the strand, extend along the field) can
// carry a few points under the skin where the hair lies on it (neck, shoulders). Like a
// collision pass in a groom tool, every point found inside the body (HeadModel::inside, through
// a HeadOccupancy grid so the test is cheap) moves to its closest surface point plus
// kSurfaceOffset along the outward normal. Roots are never moved.
#include <cstddef>

#include "coif/growth/strands.h"

namespace coif::head {
class HeadModel;
}

namespace coif::styling {

/// Moves every non-root point that lies inside `head` out to the surface; returns how many
/// points moved. Deterministic and parallel over strands.
std::size_t push_out_of_body(Strands& strands, const head::HeadModel& head);

}  // namespace coif::styling
