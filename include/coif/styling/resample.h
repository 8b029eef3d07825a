#pragma once
// Fiber adjustment (paper Sec. 5): gives the selected strands `points` points each, evenly
// spaced by arc length along the old polyline (root and tip copied exactly), radius and colour
// interpolated by arc length. The shape is kept up to the chord error of the new sampling:
// resampling to at least the old count moves no point off the old polyline, and the old
// polyline's corners are cut by at most ~(segment length)^2 * curvature / 8.
#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/selection.h"

namespace coif::styling {

struct ResampleParams {
  int points = 32;  ///< new point count per strand, 2..100000
};

Status check(const ResampleParams& params);

Status resample(Strands& strands, const Mask& mask, const ResampleParams& params);

}  // namespace coif::styling
