#pragma once
// How well the sketch stage lifts the suite's strokes into 3D (issue #18 item 1): the suite
// traces every stroke along a truth strand, so the true depth of each lifted control point is
// known. Per stroke knot (sketch/sketch.h: SketchedStroke::head_view.points[i], the photo
// control point after snapping, in head-view cm) the truth depth is that of the truth strand's
// point whose projection into the view is nearest the knot (searched forward along the strand
// from the previous knot's, so a strand crossing itself in the photo is not matched backwards),
// and the error is |lifted depth - truth depth| along the view axis, cm.
#include <cstddef>
#include <span>
#include <vector>

#include "coif/core/result.h"
#include "coif/growth/strands.h"

namespace coif::sketch {
struct Sketch;
}

namespace coif::fidelity {

struct LiftError {
  int points = 0;          ///< control points measured
  int far = 0;             ///< of them, lifted more than `tolerance_cm` from the truth's depth
  double mean_cm = 0;      ///< mean |depth error|, cm
  double max_cm = 0;
  /// By how the sketch placed them (sketch::DepthSource order: override, head, hull, strokes,
  /// interpolated, plane): points, and of them far.
  int by_source[6] = {0, 0, 0, 0, 0, 0};
  int far_by_source[6] = {0, 0, 0, 0, 0, 0};
  double bias_by_source[6] = {0, 0, 0, 0, 0, 0};  ///< mean lifted - truth depth, cm
  std::vector<int> view_points, view_far;  ///< per sketch view
  double share_far() const { return points > 0 ? double(far) / points : 0.0; }
};

/// `stroke_strands`: the truth strand of every stroke in document order (views in order, each
/// view's strokes in order; trace_project's r_strands). BadInput when the counts disagree or a
/// strand index is out of range.
Result<LiftError> measure_lift_error(const Strands& truth, const sketch::Sketch& sketch,
                                     std::span<const std::size_t> stroke_strands,
                                     double tolerance_cm = 1.5);

}  // namespace coif::fidelity
