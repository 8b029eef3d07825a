#pragma once
// Fidelity metrics: how far a rebuilt groom is from a ground-truth groom (issue #12), in 2D per
// rendered view and in 3D over the strands. Free functions over plain data; the numbers are the
// ones docs/fidelity.md tabulates, so each field below says exactly what it measures.
#include <cstdint>
#include <span>

#include "coif/core/result.h"
#include "coif/growth/strands.h"

namespace coif::fidelity {

// ---------------------------------------------------------------------------------------------
// 2D, one view.
//
// An AOV is the renderer's orientation AOV (render::RenderSettings::orientation_aov,
// render::Image::orientation): width*height*2 floats, row-major, rows top to bottom, per pixel
// (angle in [0, pi) of the projected strand direction, coverage in [0, 1]). Truth and rebuilt
// must be rendered with the same camera and size.

struct ViewCompareParams {
  /// Pixels compared for direction: coverage >= this in both AOVs. In [0, 1].
  float coverage = 0.5f;
  /// A pixel is in a silhouette when its coverage >= this (then the silhouette is closed, below).
  /// In (0, 1].
  float silhouette_coverage = 0.1f;
  /// Pixels, >= 0: radius of the elliptical structuring element of the morphological close
  /// (OpenCV) applied to each silhouette, so the gaps between separate strands of a sparse
  /// groom count as hair, as they do in a photo's hair region. 0: no close.
  int close_radius = 3;
};

struct ViewMetrics {
  /// Mean over the `compared` pixels of the angle between the two strand directions, sign-free
  /// (|a - b| modulo pi, folded into [0, 90]), degrees. NaN when no pixel is compared.
  double direction_error_deg = 0;
  /// |T ∩ R| / |T ∪ R| of the closed silhouettes T (truth) and R (rebuilt), in [0, 1]. NaN when
  /// both silhouettes are empty.
  double iou = 0;
  std::int64_t compared = 0;       ///< pixels with coverage >= params.coverage in both
  std::int64_t truth_pixels = 0;   ///< |T|, closed truth silhouette
  std::int64_t rebuilt_pixels = 0; ///< |R|, closed rebuilt silhouette
  std::int64_t intersection = 0;   ///< |T ∩ R|
};

/// Bad input when a span is not width*height*2 floats, the size is not positive, a parameter is
/// out of range, or a coverage (or a compared pixel's angle) is not finite.
Result<ViewMetrics> compare_views(std::span<const float> truth_aov,
                                  std::span<const float> rebuilt_aov, int width, int height,
                                  const ViewCompareParams& params = {});

// ---------------------------------------------------------------------------------------------
// 3D. Both strand sets in cm on the same head (the same world frame: +y up, +z out of the face).

struct VolumeCompareParams {
  /// cm, > 0: edge of the occupancy cells. Cells are axis-aligned cubes [i, i+1)*cell anchored at
  /// the world origin, so both sets share one lattice. A cell is occupied when a strand segment
  /// passes through it, found by sampling every segment at steps <= cell/4 (both ends
  /// included): a segment that only clips a cell's corner by less than that may miss it.
  double cell = 1.0;
  /// > 0: points sampled per direction for the two-way distance, uniformly by arc length over
  /// all segments of the set they are taken from (deterministic for a seed).
  int distance_samples = 20000;
  std::uint64_t seed = 1;
};

struct VolumeMetrics {
  /// |T ∩ R| / |T ∪ R| of the occupied cells, in [0, 1].
  double occupancy_iou = 0;
  /// Mean over the cells both occupy of the angle between the cells' line directions, degrees in
  /// [0, 90]. A cell's line direction is sign-free: the principal eigenvector of the structure
  /// tensor sum(len * d d^T) over the segment samples in it (d the unit segment direction, len
  /// the length each sample stands for), so a strand and its reverse agree. NaN when no cell is
  /// occupied by both.
  double direction_error_deg = 0;
  std::int64_t truth_cells = 0;    ///< |T|, cells the truth occupies
  std::int64_t rebuilt_cells = 0;  ///< |R|
  std::int64_t both_cells = 0;     ///< |T ∩ R|
  /// Mean, over distance_samples points on the truth strands, of the exact distance to the
  /// nearest rebuilt segment, cm (the rebuilt hair misses where the truth has hair).
  double truth_to_rebuilt_cm = 0;
  /// The same from rebuilt points to the nearest truth segment, cm (the rebuilt hair has hair
  /// where the truth has none).
  double rebuilt_to_truth_cm = 0;
  /// 90th percentiles (nearest rank) of the same two sets of distances, cm: a mean hides a
  /// tenth of the hair standing far off (a flared cap, strands through the face).
  double truth_to_rebuilt_p90_cm = 0;
  double rebuilt_to_truth_p90_cm = 0;
};

/// Bad input when a set is empty (no strands), its offsets do not match its positions, a strand
/// has fewer than 2 points, a position is not finite, or a parameter is out of range (cell not
/// positive and finite or too small for the strands' extent, distance_samples < 1). Radii and
/// colours are not read.
Result<VolumeMetrics> compare_strands(const Strands& truth, const Strands& rebuilt,
                                      const VolumeCompareParams& params = {});

}  // namespace coif::fidelity
