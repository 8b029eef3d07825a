#pragma once
// The offscreen hair renderer (issues 5, 15): strands as camera-facing ribbons with analytic
// coverage (anti-aliasing), order-independent transparency through a K-buffer of the K nearest
// fragments plus a cheaply blended tail, deep opacity maps from a key light (the head casts and
// receives its shadows too), Kajiya-Kay or Marschner shading, and a Lambert-shaded head mesh.
//
// Passes of one frame, all in one command buffer:
//   1. shadow: the head's depth from the key light (orthographic), and the hair's deep opacity
//      map in compute (shaders/hair_opacity.comp: the fibres counted along each light ray);
//   2. head: the opaque head mesh into colour + depth (background where there is no head);
//   3. hair, RasterMode::Compute: segments projected, binned to 8x8-pixel tiles
//      and rasterised per tile in compute, each pixel keeping its K nearest fragments;
//      RasterMode::LinkedList (the reference and the default): ribbons drawn by the graphics pipeline with early
//      depth test against the head, every fragment shaded and appended to its pixel's list,
//      then resolved in compute. Both blend the K nearest and average the tail the same way.
// Nothing is dropped silently. Compute: the tile lists are sized from the last frame and,
// when the frame needed more, grown and the frame rendered again. Linked list: the node pool
// grows likewise up to maxStorageBufferRange; past that the hair is drawn and resolved in
// horizontal bands (scissor), each with the whole pool, and only a single image row with more
// fragments than the pool is reported as dropped (RenderStats::dropped_fragments and a
// warning). Level of detail for interactive frames: coif/render/level_of_detail.h.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/render/camera.h"
#include "coif/render/vulkan_context.h"

namespace coif::render {

/// What to draw. Non-owning views: the arrays must outlive the render() call.
struct Scene {
  /// Hair, or null for none. Validated with coif::validate(Strands); per-point colours used
  /// when present (linear RGB), else HairShading::base_color.
  const Strands* strands = nullptr;
  /// Head (or any opaque) triangle mesh: #V positions (cm), #V unit normals (or empty: the
  /// renderer computes area-weighted vertex normals), #T*3 vertex indices. Empty: no head.
  /// Both sides of every triangle are drawn, so winding does not matter.
  std::span<const glm::vec3> head_positions;
  std::span<const glm::vec3> head_normals;
  std::span<const std::uint32_t> head_indices;
  /// Empty: every strand. Else the indices (each < #strands, any order, no repeats) of the
  /// strands to draw, without copying the strands: the level of detail's lod_subset(). Strand
  /// colour variation follows the original index, so a subset looks like a thinning of the whole.
  std::span<const std::uint32_t> strand_subset;
};

struct Light {
  glm::vec3 position;  ///< cm. The key light's shadows treat it as directional from here to
                       ///< the scene centre; shading uses the direction from each point.
  glm::vec3 color;     ///< linear RGB
  float intensity;     ///< multiplies color
};

struct HairShading {
  glm::vec3 base_color{0.11f, 0.055f, 0.028f};  ///< linear RGB (medium brown)
  float opacity = 0.75f;           ///< alpha of one fibre covering a whole pixel, (0, 1]
  float diffuse = 0.8f;            ///< Kajiya-Kay diffuse weight
  glm::vec3 primary_specular{0.30f, 0.28f, 0.26f};  ///< R lobe colour (not tinted)
  float primary_exponent = 120.0f;
  /// Tangent shifts along the fibre normal, T' = normalize(T + shift * N) with T root->tip:
  /// positive moves the highlight toward the root (R), negative toward the tip (TRT).
  float primary_shift = 0.08f;
  glm::vec3 secondary_specular{0.9f, 0.8f, 0.7f};  ///< TRT lobe colour, times base_color
  float secondary_exponent = 24.0f;
  float secondary_shift = -0.12f;
  float color_variation = 0.15f;  ///< per-strand brightness variation, fraction in [0, 1)
  /// ShadingModel::Marschner only: longitudinal roughness (radians-like, Karis's beta = r^2)
  /// and the cuticle tilt alpha (radians) that shifts R toward the root and TT/TRT toward the tip.
  float marschner_roughness = 0.35f;
  float marschner_shift = 0.035f;
};

/// How fibres reflect light.
enum class ShadingModel : std::uint32_t {
  /// Kajiya-Kay diffuse and two shifted specular lobes (Scheuermann 2004): cheap, the default.
  KajiyaKay = 0,
  /// A Marschner-style approximation (Marschner et al. 2003 as fitted by Karis, "Physically
  /// Based Hair Shading in Unreal", 2016): R, TT (back-lit glow) and TRT lobes, each a
  /// longitudinal Gaussian times an azimuthal term with Fresnel and the hair colour as
  /// absorption, plus the Kajiya-Kay diffuse for multiple scattering. The quality option.
  Marschner = 1,
};

struct ShadowSettings {
  bool enabled = true;
  std::uint32_t map_size = 1024;   ///< texels per side of the key light's depth map of the head
  /// Texels per side of the key light's deep opacity map of the hair: per texel the first
  /// fibre's depth and, in 8 depth intervals behind it, the fibres found there (count, mean
  /// depth, spread), 64 bytes a texel; the hair's shadows are soft, so it is coarser than the
  /// head's map (its cost follows the texels each segment reaches). The light reaching a point falls by exp(-absorption) per
  /// fibre really between it and the light (a fibre's coverage of a texel counts that fraction).
  std::uint32_t opacity_map_size = 256;
  float absorption = 0.35f;        ///< per fibre in front (one fibre covering the texel: 1)
  /// Depth behind a fibre before the fibres at that depth shadow a point (cm): a fibre does not
  /// shadow itself across one texel or between neighbouring texels of the filter.
  float self_bias_cm = 0.05f;
  std::uint32_t pcf_radius = 1;    ///< (2r+1)^2 texel taps, in both maps
  float head_bias_cm = 0.05f;      ///< keeps the head from shadowing itself (acne)
};

/// How the hair's fragments are made.
enum class RasterMode : std::uint32_t {
  /// Compute passes: segments binned to 8x8-pixel tiles, each tile's pixels tested against
  /// its segments with analytic coverage, the K nearest kept per pixel and the rest blended
  /// order-independently; memory is the (tile, segment) pairs.
  Compute = 0,
  /// The graphics pipeline's ribbons into a per-pixel linked list, resolved by a compute pass
  /// (the reference path; pool growth and bands as described at the top of this file).
  LinkedList = 1,
};

struct RenderSettings {
  std::uint32_t width = 512;   ///< pixels
  std::uint32_t height = 512;
  glm::vec4 background{0.045f, 0.05f, 0.06f, 1.0f};  ///< linear RGB + alpha
  Light key{{25.0f, 45.0f, 55.0f}, {1.0f, 0.96f, 0.9f}, 2.2f};
  Light fill{{-45.0f, 5.0f, 30.0f}, {0.55f, 0.65f, 1.0f}, 0.35f};
  glm::vec3 ambient{0.05f, 0.05f, 0.06f};
  HairShading hair;
  glm::vec3 skin_color{0.50f, 0.33f, 0.26f};  ///< linear RGB of the head mesh
  /// The head hides the hair behind it but is not drawn: its pixels keep the background
  /// (transparent with a transparent background), for hair composited over a photo.
  bool head_holdout = false;
  ShadowSettings shadow;
  std::uint32_t k_nearest = 8;        ///< fragments sorted and blended exactly, 1..32
  float min_ribbon_width_px = 1.0f;   ///< thinner fibres are drawn this wide with less alpha
  /// Nodes in the first pool; 0: 4 per pixel. Grows on overflow up to max_node_bytes.
  std::uint32_t initial_node_capacity = 0;
  /// Largest node pool in bytes; 0: the device's maxStorageBufferRange (128 MiB on lavapipe).
  /// When even that pool cannot hold the frame's fragments, the hair is drawn and resolved in
  /// horizontal bands (scissored), each with the whole pool, so nothing is dropped; the image
  /// is the same as with one large enough pool.
  std::uint64_t max_node_bytes = 0;
  ShadingModel shading_model = ShadingModel::KajiyaKay;
  /// The linked list stays the default: on lavapipe the compute rasteriser gives the same image
  /// (RenderRegression.ComputeMatchesTheLinkedList) but is not yet faster (docs/benchmarks.md).
  RasterMode raster = RasterMode::LinkedList;
  /// Fibres each drawn strand stands for, >= 1 (level of detail: 1 / strand fraction). A
  /// fragment's alpha a becomes 1 - (1 - a)^strand_density, the transmittance of that many
  /// fibres, so a thinned groom covers the pixels about as much as the whole one.
  float strand_density = 1.0f;
  /// Shade the hair once per strand point (vertex shader) and interpolate, instead of once per
  /// fragment: several times cheaper fill, slightly softer highlights on long segments. The
  /// level of detail turns it on.
  bool per_point_shading = false;
  /// Draw every point_stride-th point of each strand (and always its root and tip), >= 1:
  /// fewer, longer segments. Level of detail: on lavapipe a frame's cost is mostly triangle
  /// setup, about 2 per segment in each of the shadow and fill passes.
  std::uint32_t point_stride = 1;
  bool orientation_aov = false;  ///< fill Image::orientation
  float exposure = 1.0f;         ///< multiplies linear colour before the 8-bit sRGB encoding
  /// Compresses highlights with the ACES filmic curve (Narkowicz's fit) before the sRGB
  /// encoding, instead of clipping at 1. Image::linear is never tone-mapped.
  bool tonemap = true;
};

struct RenderStats {
  std::uint32_t fragments = 0;          ///< hair fragments the last attempt produced
  std::uint32_t node_capacity = 0;      ///< pool size of the last attempt, nodes
  std::uint32_t dropped_fragments = 0;  ///< fragments that did not fit the largest pool
  std::uint32_t attempts = 0;           ///< renders needed (more than 1 after pool growth)
  std::uint32_t bands = 1;              ///< horizontal bands the hair was drawn in (pool too small)
  /// RasterMode::Compute: (tile, segment) pairs binned for the view and for the key light.
  std::uint32_t view_pairs = 0, light_pairs = 0;
  /// GPU time of the last attempt's passes, ms (0 without timestamps); with bands, the fill and
  /// resolve times are summed over the bands.
  double shadow_ms = 0.0, head_ms = 0.0, hair_fill_ms = 0.0, resolve_ms = 0.0, total_ms = 0.0;
};

/// A rendered frame, rows top to bottom.
struct Image {
  std::uint32_t width = 0, height = 0;
  /// width*height*4: colour composited over RenderSettings::background, tone-mapped and
  /// sRGB-encoded, and linear alpha. With an opaque background alpha is 255; with a transparent
  /// one the colour is premultiplied by alpha (associated, what OpenImageIO expects).
  std::vector<std::uint8_t> rgba;
  std::vector<float> linear;       ///< width*height*4, linear RGB (before exposure) and alpha
  /// Empty, or (with RenderSettings::orientation_aov) width*height*2: ch0 the nearest hair
  /// fragment's strand direction, radians in [0, pi) from +x toward +y (down the rows);
  /// ch1 the pixel's hair coverage in [0, 1] (0: no hair, and then ch0 is 0).
  std::vector<float> orientation;
  RenderStats stats;
};

/// Bad input naming the field for out-of-range settings (size 0, k_nearest outside 1..32,
/// opacity outside (0, 1], a negative self-shadow bias, ...).
Status validate(const RenderSettings& settings);

/// "compute" or "ppll" (what `coif render --raster` takes).
const char* to_string(RasterMode mode);
/// Parses "compute" or "ppll"; bad input naming both otherwise.
Result<RasterMode> parse_raster_mode(std::string_view text);

/// Stateful renderer: owns its Vulkan context, pipelines and buffers, and reuses them across
/// frames (buffers and images grow or are recreated only when a frame needs other sizes).
class HairRenderer {
 public:
  /// Creates the context (fragmentStoresAndAtomics is added to the required features) and the
  /// pipelines. Errors as create_vulkan_context().
  static Result<HairRenderer> create(ContextOptions options = {});

  HairRenderer(HairRenderer&&) noexcept;
  HairRenderer& operator=(HairRenderer&&) noexcept;
  ~HairRenderer();

  /// Renders one frame. Bad input for invalid strands, head arrays (sizes, indices out of
  /// range), camera or settings.
  Result<Image> render(const Scene& scene, const Camera& camera, const RenderSettings& settings);

  const VulkanContext& context() const;

 private:
  struct Impl;
  explicit HairRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The whole headless render for `coif render`: creates a renderer, renders, writes the PNG
/// (atomically, see write_png) and, when `orientation_exr` is not empty, the AOV as EXR (and
/// turns settings.orientation_aov on for that). Returns the stats.
Result<RenderStats> render_to_files(const Scene& scene, const Camera& camera,
                                    const RenderSettings& settings,
                                    const std::filesystem::path& png,
                                    const std::filesystem::path& orientation_exr = {},
                                    const ContextOptions& options = {});

}  // namespace coif::render
