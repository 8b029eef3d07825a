#pragma once
// Thinned, reduced-resolution frames of the full renderer (issue 5), for the photo views' hair
// overlay (src/app/photo_hair.cpp). The 3D view draws with the preview pass instead
// (render/preview_renderer.h), every strand at full resolution, while the camera moves.
//
// The pieces, each usable alone:
//   * LodOrder / lod_order(): a once-per-groom ranking of the strands in which every prefix is
//     spread evenly over the scalp (bit-reversed rank along a Morton curve of the roots), so
//     lod_subset(order, f) draws a fraction f of the strands with the same density everywhere,
//     and a larger fraction always contains a smaller one (no popping);
//   * interactive_settings(): the full RenderSettings turned into cheaper ones for a LodState
//     (reduced resolution, fewer exact fragments, a small shadow map, and alpha compensated so
//     the fewer strands cover the pixels about as much as all of them would);
//   * upscale(): the reduced frame brought back to the view's size on the CPU.
#include <cstdint>
#include <span>
#include <vector>

#include "coif/growth/strands.h"
#include "coif/render/hair_renderer.h"

namespace coif::render {

/// How much of the full frame a reduced frame draws.
struct LodState {
  float strand_fraction = 1.0f;  ///< share of the strands drawn, (0, 1]
  float render_scale = 1.0f;     ///< image width and height relative to the full frame, (0, 1]
  bool full_quality() const { return strand_fraction >= 1.0f && render_scale >= 1.0f; }
};

/// A ranking of strands: strand i is drawn at fraction f when rank[i] < f * strand count.
/// #strands entries, a permutation of 0..#strands-1.
struct LodOrder {
  std::vector<std::uint32_t> rank;
};

/// Ranks the strands of `strands` by the bit-reversed position of their root along a Morton
/// (Z-order) curve through the roots' bounding box: the first n of the order are (close to)
/// every (#strands/n)-th strand along the curve, so each scalp region keeps its share. Depends
/// only on the root positions, so it is the same on every run.
LodOrder lod_order(const Strands& strands);

/// Sorted indices of the strands with rank < round(fraction * #strands), at least one strand
/// when there are any. fraction is clamped to [0, 1].
std::vector<std::uint32_t> lod_subset(const LodOrder& order, float fraction);

/// Settings for an interactive frame: width and height times render_scale (at least 16
/// pixels), point_stride = round(1 / render_scale) up to 4 (segments keep their length in
/// pixels), strand_density = 1 / strand_fraction (every drawn strand stands for that many
/// fibres, see RenderSettings::strand_density), k_nearest at most 4, the shadow map at most
/// 256 texels with no PCF (shadows stay on: without them the hair looks flat), the Kajiya-Kay
/// model shaded per strand point (RenderSettings::per_point_shading) and no AOV. Everything else (lights, colours, camera framing) as in `full`.
RenderSettings interactive_settings(const RenderSettings& full, const LodState& state);

/// Bilinear resize of `image` (rgba, linear, orientation channels) to width x height; the
/// orientation angle is taken from the nearest pixel (angles do not average). Stats are kept.
Image upscale(const Image& image, std::uint32_t width, std::uint32_t height);

}  // namespace coif::render
