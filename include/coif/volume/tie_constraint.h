#pragma once
// Ties (hair bands, issue #18), the volume's part: the cells inside a tie's ring are held along
// the tie's normal, so the field converges to the ring and leaves it the way hair leaves a
// band; the strands of the tied region are drawn through it by growth/tie_routing.h.
//
// A cell is inside when its centre lies within the ring's radius of the axis (the line through
// `center` along `normal`) and within one cell of the ring's plane (a slab two cells thick, so
// the constraint cannot slip between cell centres); at least the cell holding the centre is
// taken, however small the ring. Inside cells become CellKind::Surface with the unit normal as
// their flow, like a short guide surface through the ring: after the body constraints, so the
// scalp rule's "free near surfaces" does not see them. Body cells and walls (deleted, carved)
// are left as they are.
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/volume/volume.h"

namespace coif::volume {

/// A tie in world space: the ring's centre (cm), the unit direction hair passes through it,
/// and its radius (cm, > 0).
struct TieRing {
  glm::dvec3 center{0.0};
  glm::dvec3 normal{0.0, 0.0, -1.0};
  double radius = 1.5;
};

/// The ring as the tool and growth use it: the normal made unit. BadInput (naming `where`) for
/// a zero or non-finite normal, a non-finite centre, or a radius that is not > 0.
Result<TieRing> make_tie_ring(const glm::dvec3& center, const glm::dvec3& normal, double radius,
                              std::string_view where = "tie");

struct TieConstraintStats {
  std::int64_t cells = 0;  ///< cells constrained along a tie's normal
};

Result<TieConstraintStats> apply_tie_constraints(Volume& volume, std::span<const TieRing> ties);

}  // namespace coif::volume
