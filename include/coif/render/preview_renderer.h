#pragma once
// The preview pass (issue 15 item 3): a fast frame for the app's 3D view while the camera
// moves and right after an edit, at the view's full resolution with every strand.
//
// Strands are drawn as opaque 1-pixel lines and the head as triangles, both rasterized in
// compute shaders (no fixed-function rasterizer: on lavapipe its per-primitive setup is most of
// a frame's cost) into one 32-bit key per pixel: quantized view depth in the high bits, the id
// of the segment or triangle in the low bits, kept by atomicMin, so the nearest fragment wins
// and ties go to the lower id (the image is the same on every run). No transparency and no
// sort. Shading is per strand point (Kajiya-Kay with the RenderSettings' lights and colours)
// with the key light's visibility from a shadow map of the hair and head (light depth of the
// first occluder; the depth below it, times PreviewSettings::shadow_density, is the optical
// depth: a cheap stand-in for the full renderer's shadows); a resolve pass interpolates the
// winner's colours at each pixel.
//
// Passes of one frame, one command buffer: clear; when the scene or the light changed, the
// shadow map (hair lines, head triangles, a 3x3 minimum so light does not leak between fibres
// sparser than a texel) and the key light's visibility per point (kept while only the camera
// moves); shade and project points and head vertices; view keys (hair lines, head triangles,
// a plain read before each atomic); resolve into the 8-bit sRGB image read back by the host.
// Compared with the full renderer: opaque 1-pixel fibres (no coverage, no transparency, so
// thin hair looks denser), the fill light without highlights, no Marschner model.
//
// Usage:
//   auto preview = PreviewRenderer::create(hair_renderer.context());  // borrows the device
//   preview->set_scene(scene);          // uploads; again only when the hair or head change
//   Image img = *preview->render(camera, settings);   // every frame
#include <cstdint>
#include <memory>

#include "coif/core/result.h"
#include "coif/render/camera.h"
#include "coif/render/hair_renderer.h"
#include "coif/render/vulkan_context.h"

namespace coif::render {

struct PreviewSettings {
  /// Texels per side of the key light's shadow map (first hair or head depth), >= 16.
  std::uint32_t shadow_map_size = 512;
  /// Optical depth per cm of hair below the first occluder from the light, >= 0 (0: no
  /// self-shadow): the full renderer's default absorption / fibre spacing (0.35 / 0.08 cm).
  float shadow_density = 4.375f;
  /// Light-depth bias, cm, so surfaces do not shadow themselves.
  float shadow_bias_cm = 0.1f;
  /// Segments plus head triangles the pass keeps ids for: 2^20 leaves 12 bits of depth
  /// (about 0.015 cm over a 60 cm scene). Strands with more points are drawn through every
  /// k-th point (and their tips), k the smallest stride that fits: every strand stays, and a
  /// frame's cost, which follows the point count, stays near that of 20k strands of 48 points
  /// (30k such strands are drawn through every other point).
  std::uint32_t max_ids = 1u << 20;
};

struct PreviewStats {
  std::uint32_t strands = 0;       ///< strands drawn
  std::uint32_t points = 0;        ///< points drawn (after the stride)
  std::uint32_t point_stride = 1;  ///< every k-th point of each strand, and its tip
  std::uint32_t triangles = 0;     ///< head triangles drawn
  std::uint32_t depth_bits = 0;    ///< bits of the quantized view depth in the pixel key
  /// The key light's shadow map and per-point visibility were made for this frame (the first
  /// after set_scene() or a change of the light or the shadow settings); other frames reuse them.
  bool shadows_recomputed = false;
  /// GPU time of the passes, ms (0 without timestamps); shadow_ms is 0 on frames that reuse
  /// the shadows.
  double shadow_ms = 0, shade_ms = 0, raster_ms = 0, resolve_ms = 0, total_ms = 0;
};

class PreviewRenderer {
 public:
  /// Builds the pipelines on `ctx`, which must outlive the renderer and be used from the same
  /// thread (the command pool and queue are shared, as with every VulkanContext user).
  static Result<PreviewRenderer> create(const VulkanContext& ctx);

  PreviewRenderer(PreviewRenderer&&) noexcept;
  PreviewRenderer& operator=(PreviewRenderer&&) noexcept;
  ~PreviewRenderer();

  /// Uploads the hair and head of `scene` (strand_subset honoured; head normals computed
  /// when empty) for the following render() calls; the arrays may be freed afterwards. Bad
  /// input for invalid strands or head arrays, as HairRenderer::render.
  Status set_scene(const Scene& scene, const PreviewSettings& preview = {});

  /// Renders the last scene set. Uses width, height, background, key and fill lights, ambient,
  /// the hair colour, diffuse, specular lobes and variation, skin colour, head_holdout,
  /// shadow.enabled, exposure and tonemap of `settings`; the rest (K-buffer, opacity, AOV) is
  /// the full renderer's. Image::rgba only (no linear colour, no AOV); its alpha is 255 on
  /// hair and head and the background's elsewhere.
  Result<Image> render(const Camera& camera, const RenderSettings& settings,
                       const PreviewSettings& preview = {});

  /// What the last render() drew.
  const PreviewStats& stats() const;

 private:
  struct Impl;
  explicit PreviewRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace coif::render
