#pragma once
// Part lines (issue #18): a stroke of role "part" drawn on the scalp makes the hair fall away
// from it on either side, as combed hair does at a parting. After the body constraints
// (constraints.h), every cell of the first layer around the body whose nearest body point p is
// on the scalp within `reach` cm of a part line takes
//   normalize(ramp a + lift n),  a = the unit tangent at p pointing away from the line
//                                    (p - q, q the line's nearest point, with its components
//                                    along n and along the line removed),
//                                ramp = min(1, |p - q| / (cell / 2)),
// n the scalp normal: the scalp rule's lift, with "away from the line" in place of downhill.
// Cells on the line itself (ramp 0) rise along n, where the two sides meet. Toward the edge of
// the reach the direction blends back into the cell's own scalp direction (weights 1 - s and
// s, s = smoothstep(reach / 2, reach, |p - q|)), so the part fades into the rest of the
// scalp's flow instead of ending in a seam; cells the scalp rule left free (the crown, near
// surfaces) take the part's direction where it has full weight and stay free beyond. Surface
// cells keep their flow (surfaces win, as everywhere).
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/volume/volume.h"

namespace coif::volume {

struct PartLineOptions {
  double reach = 4.0;  ///< cm from the line the part decides the flow, > 0
  double lift = 0.6;   ///< the scalp rule's lift (ScalpFlowOptions::lift), >= 0
};

struct PartLineStats {
  std::int64_t cells = 0;  ///< scalp-layer cells whose direction the part lines set or blended
};

/// The direction a part line gives at scalp point `p` with unit normal `n`, for the line's
/// nearest point `q` and unit tangent `t` there (zero vector never: on the line it is n).
glm::dvec3 part_direction(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& q,
                          const glm::dvec3& t, double cell_size, double lift);

/// Applies every part line (3D polylines, cm, >= 2 points each, on or near the scalp: each
/// point is moved to its nearest body point first) to the scalp layer of `volume`.
Result<PartLineStats> apply_part_lines(Volume& volume, const BodyQuery& body,
                                       std::span<const std::vector<glm::dvec3>> lines,
                                       const PartLineOptions& options = {});

}  // namespace coif::volume
