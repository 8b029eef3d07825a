#pragma once
// Level of detail for the interactive 3D view (issue 5, "the 3D view stays interactive on
// lavapipe"): while the camera moves, a controller picks from the previous frame's measured
// time how much of the hair to draw and at what resolution so a frame fits a budget (default
// 100 ms, 10 frames per second); when the camera stops the caller renders the full settings.
//
// The pieces, each usable alone:
//   * LodOrder / lod_order(): a once-per-groom ranking of the strands in which every prefix is
//     spread evenly over the scalp (bit-reversed rank along a Morton curve of the roots), so
//     lod_subset(order, f) draws a fraction f of the strands with the same density everywhere,
//     and a larger fraction always contains a smaller one (no popping while it adapts);
//   * interactive_settings(): the full RenderSettings turned into cheaper ones for a LodState
//     (reduced resolution, fewer exact fragments, a small shadow map, and alpha compensated so
//     the fewer strands cover the pixels about as much as all of them would);
//   * LodController: the feedback loop from frame time to LodState;
//   * upscale(): the reduced frame brought back to the window's size on the CPU (for headless
//     callers; a windowed caller can let the GPU sample the smaller image instead).
//
// Typical loop in the app:
//   LodOrder order = lod_order(strands);            // when the strands change
//   LodController lod;                               // per view
//   on a frame while the camera moves:
//     LodState st = lod.next(last_frame_ms);
//     std::vector<std::uint32_t> subset = lod_subset(order, st.strand_fraction);
//     Scene sc = scene; sc.strand_subset = subset;
//     Image img = renderer.render(sc, camera, interactive_settings(full, st));
//     measure last_frame_ms around render(); show upscale(img, full.width, full.height)
//   when the camera stops: render(scene, camera, full) once (and lod.reset() if the scene
//   changed a lot, so the next movement starts from the full-quality time again).
#include <cstdint>
#include <span>
#include <vector>

#include "coif/growth/strands.h"
#include "coif/render/hair_renderer.h"

namespace coif::render {

/// How much of the full frame an interactive frame draws.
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

struct LodControllerOptions {
  double budget_ms = 100.0;    ///< frame-time budget, ms (100: 10 frames per second)
  double headroom = 0.85;      ///< aims at headroom * budget so noise stays under the budget
  double dead_band = 0.6;      ///< a frame within [dead_band, 1] * budget keeps the state
  float min_fraction = 0.02f;  ///< fewest strands drawn, share
  float min_scale = 0.25f;     ///< smallest render scale
  float scale_step = 0.125f;   ///< render scales are multiples of this (fewer target resizes)
};

/// Feedback from frame time to LodState. The work of a frame is modelled as
/// strand_fraction * render_scale^2 of the full frame plus a fixed cost; each call moves the
/// work multiplicatively toward headroom * budget (in one step when over budget, by half the
/// log-ratio when under, so it backs off fast and grows without oscillating); a frame between
/// dead_band * budget and the budget keeps the state as it is.
class LodController {
 public:
  explicit LodController(LodControllerOptions options = {});

  /// `last_frame_ms`: measured time of the frame drawn with the state the previous call
  /// returned; on the first call (or after reset()) the time of a full-quality frame. Returns
  /// the state for the next frame. Non-finite or non-positive times leave the state as it is.
  LodState next(double last_frame_ms);

  /// The state the last next() returned (full quality before the first call).
  const LodState& state() const { return state_; }
  /// Back to full quality: the next next() reads its time as a full-quality frame's.
  void reset();
  const LodControllerOptions& options() const { return options_; }

 private:
  LodControllerOptions options_;
  LodState state_;
  double work_ = 1.0;  // strand_fraction * render_scale^2 of state_
};

/// Bilinear resize of `image` (rgba, linear, orientation channels) to width x height; the
/// orientation angle is taken from the nearest pixel (angles do not average). Stats are kept.
Image upscale(const Image& image, std::uint32_t width, std::uint32_t height);

}  // namespace coif::render
