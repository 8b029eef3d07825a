#pragma once
// A small, self-contained growth rule for one strand, used by the density tool to add strands
// "grown from the field like the others" (paper Sec. 4, Hair Growth). The growth stage
// (src/growth, written separately) owns the real implementation; when it lands, replace the
// body of grow_strand() with a call to it, keeping this signature, or change density.cpp to
// call the growth stage directly. The rule here:
//   1. start at the root and take the first step along the scalp normal;
//   2. then advance `step` cm per step (default: half a field cell) along the field's
//      trilinear direction (field::sample), flipped when it points back against the previous
//      step;
//   3. stop when the strand reaches `length` cm (the last step is shortened to land exactly
//      on it), when the next point would leave the field's box, or when it would enter the head;
//   4. resample the path to `points` points by arc length, radius tapering linearly from
//      root_radius to tip_radius.
// A root from which not even one step can be taken gives no strand (std::nullopt).
#include <optional>

#include <glm/vec3.hpp>

#include "coif/styling/strand_ops.h"

namespace coif::head {
class HeadModel;
}
namespace coif::field {
struct OrientationField;
}

namespace coif::styling {

struct GrowStrandParams {
  double length = 25.0;       ///< cm, > 0
  double step = 0.0;          ///< cm per step; 0 = half the field's cell size
  int points = 32;            ///< points of the result, >= 2
  double root_radius = 0.006; ///< cm
  double tip_radius = 0.002;  ///< cm
  int max_steps = 100000;     ///< safety bound on the march
};

/// Grows one strand from `root` (cm, on the scalp) with outward unit `normal`. head may be
/// null (no inside test). The patch has no colour.
std::optional<StrandPatch> grow_strand(const field::OrientationField& field,
                                       const head::HeadModel* head, const glm::dvec3& root,
                                       const glm::dvec3& normal, const GrowStrandParams& params);

}  // namespace coif::styling
