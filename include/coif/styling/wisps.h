#pragma once
// Wisps (paper Sec. 5): groups the selected strands into k clusters by k-means and pulls every
// member toward its cluster's central fibre, more strongly toward the tip.
//
//   1. Features: each selected strand resampled to `feature_points` points by arc length
//      (root to tip), 3 coordinates each: a #selected x (3 * feature_points) float matrix.
//   2. cv::kmeans (KMEANS_PP_CENTERS, one attempt, `iterations` iterations or centre shift
//      < 1e-4 cm) with cv::theRNG().state = seed, so one seed gives one clustering.
//      k is clamped to the number of selected strands.
//   3. Central fibre of cluster m: every member resampled to C points by normalised arc length
//      t_c = c / (C - 1) (C = the members' largest point count), and the mean of
//      corresponding points taken: centre_m(t_c) = mean over members of p(t_c).
//   4. Pull: a member's point at normalised arc length t (its own points, not resampled) moves
//      to p + s(t) * (centre(t) - p), s(t) = strength * t^exponent, centre(t) interpolated
//      linearly between the C samples. The root (t = 0) stays; at the tip every member's
//      distance to the central fibre shrinks by exactly (1 - strength).
// Radius and colour are unchanged; point counts are unchanged.
#include <cstdint>
#include <vector>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/selection.h"

namespace coif::styling {

struct WispParams {
  int k = 100;             ///< number of wisps, >= 1
  double strength = 0.7;   ///< [0, 1]: 1 collapses tips onto the central fibre
  double exponent = 1.0;   ///< > 0: how fast the pull grows from root to tip
  int feature_points = 8;  ///< 2..64 points per strand in the k-means features
  int iterations = 10;     ///< 1..1000 k-means iterations
  std::uint64_t seed = 1;
};

struct WispResult {
  /// #strands cluster labels, -1 for unselected strands.
  std::vector<int> label;
  int k = 0;  ///< clusters actually used (k clamped to the selection)
};

Status check(const WispParams& params);

/// Applies the wisps to the selected strands in place.
Result<WispResult> make_wisps(Strands& strands, const Mask& mask, const WispParams& params);

}  // namespace coif::styling
