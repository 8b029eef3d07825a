#pragma once
// Cut tool (paper Sec. 5, "cutting and extending"): shortens the selected strands by arc length
// from the root, by a plane (the root's side is kept), or by a 3D brush (a ball: the strand is
// cut where it first enters the ball). The cut point is interpolated on the segment it falls on
// and becomes the new tip; radius and colour are re-tapered along the shorter strand so the root
// keeps its radius and the new tip the old tip radius (strand_ops.h, retaper).
//
// Strands that the cut does not reach (shorter than the length, never crossing the plane, never
// entering the ball) are left bit for bit. A strand whose root lies on the far side of the plane
// is judged from its root (the root side is "kept"), so a plane never removes a whole strand; a
// strand whose root is inside the ball is left alone (a strand cannot be cut at its root).
//
// Feather (point cutting, thinning shears): with `feather` f > 0 cm every cut strand is cut a
// further u_i cm of arc length toward its root, u_i = f * Beta(2, 2) drawn per strand from
// (seed, strand index), so the cut edge is a band about f deep instead of a plane or a sphere.
// Beta(2, 2) (the median of three uniforms: density 6x(1-x), mean f/2, sd 0.22 f) fades to no
// ends at both edges of the band, so neither the unfeathered cut nor the deepest one shows as a
// line. Length mode: strand i keeps [0, length - u_i] (so strands slightly shorter than `length`
// are cut too). Plane and sphere: strand i is cut u_i before the point where the unfeathered cut
// falls on it; strands the unfeathered cut does not reach stay bit for bit. No end ever lies
// beyond the unfeathered cut, and no strand loses more than half of what the unfeathered cut
// would keep (a strand crossing the plane 1 cm from its root is not feathered down to nothing).
// feather = 0 is the exact cut, bit for bit, whatever the seed.
#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/selection.h"

namespace coif::styling {

enum class CutMode {
  Length,  ///< keep arc length [0, length] from the root
  Plane,   ///< keep the part before the first crossing of the plane
  Sphere,  ///< keep the part before the first entry into the ball
};

struct CutParams {
  CutMode mode = CutMode::Length;
  double length = 10.0;                  ///< Length: cm from the root, > 0
  glm::dvec3 plane_point{0.0};           ///< Plane: a point on it, cm
  glm::dvec3 plane_normal{0.0, 1.0, 0.0};  ///< Plane: normal (any length > 0)
  glm::dvec3 center{0.0};                ///< Sphere: centre, cm
  double radius = 1.0;                   ///< Sphere: radius, cm, > 0
  double feather = 0.0;                  ///< depth of the feathered edge, cm, >= 0 (0: exact cut)
  std::uint64_t seed = 0;                ///< per-strand feather offsets (the styling step's seed)
};

/// Feather offset of strand `index`, cm in [0, feather] (Beta(2, 2) scaled; header comment).
double feather_offset(double feather, std::uint64_t seed, std::size_t index);

/// "cut: length must be > 0 cm, found -1" style errors, before anything is changed.
Status check(const CutParams& params);

/// Cuts the selected strands in place. Roots never move; every strand keeps >= 2 points.
Status cut(Strands& strands, const Mask& mask, const CutParams& params);

}  // namespace coif::styling
