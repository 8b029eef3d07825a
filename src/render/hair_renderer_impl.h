#pragma once
// Private to the hair renderer (src/render/hair_renderer*.cpp): the per-frame constants the
// shaders read, and the renderer's Vulkan objects. The frame's steps live in their own files:
// hair_renderer.cpp (set-up, the scene's arrays, the pass order), hair_compute_raster.cpp (the
// compute rasteriser and the key light's deep opacity map).
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <vulkan/vulkan.h>

#include "coif/render/hair_bindings.h"
#include "coif/render/hair_renderer.h"
#include "coif/render/vulkan_buffer.h"
#include "coif/render/vulkan_handle.h"
#include "coif/render/vulkan_image.h"
#include "coif/render/vulkan_timestamps.h"

namespace coif::render {

// Mirrors CameraGPU and Frame in shaders/hair_common.glsl (std140: only vec4/mat4 members, so
// the C++ layout is the same).
struct CameraGPU {
  glm::mat4 view_proj;
  glm::vec4 eye;
  glm::vec4 forward;
  glm::vec4 viewport;
  glm::vec4 lens;
};
struct FrameConstants {
  CameraGPU cam[2];
  glm::vec4 key_pos, key_color, fill_pos, fill_color, ambient;
  glm::vec4 hair_color, spec1, spec2, hair_params, skin;
  glm::vec4 shadow, shadow_params;
  glm::vec4 model;
  glm::uvec4 counts;
};
static_assert(sizeof(CameraGPU) == 128);
static_assert(sizeof(FrameConstants) == 2 * 128 + 14 * 16);

inline constexpr VkDeviceSize kNodeBytes = 20;  // struct Node in shaders/ppll.glsl
inline constexpr VkDeviceSize kOutColorBytes = 16;  // per pixel: the resolve's float RGBA
inline constexpr VkDeviceSize kOpacityTexelBytes = 64;  // kOpacityStride uints, opacity_map.glsl
inline constexpr std::uint32_t kMaxK = 32;
inline constexpr std::uint32_t kTimestampCount = 5;
inline constexpr std::uint32_t kTileSize = COIF_TILE_SIZE;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
inline constexpr VkFormat kHeadColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

inline constexpr VkShaderStageFlags kAllStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

/// One camera's bins for the compute rasteriser (shaders/hair_tiles.glsl): its points
/// projected, the per-tile segment counts and offsets, and the one list of (tile, segment) pairs.
struct TileBins {
  Buffer projected, tile_count, tile_offset, tile_list;
  std::uint32_t tiles_x = 0, tiles_y = 0;
  std::uint32_t list_capacity = 0;  ///< entries the list holds
  std::uint32_t tiles() const { return tiles_x * tiles_y; }
};

struct HairRenderer::Impl {
  VulkanContext ctx;  // first member: destroyed last

  UniqueDescriptorSetLayout set_layout;
  UniqueDescriptorPool descriptor_pool;
  // The frame's resources; set_light differs only in the bins (the key light's instead of the
  // view's), so the same compute passes serve both cameras.
  VkDescriptorSet set = VK_NULL_HANDLE, set_light = VK_NULL_HANDLE;
  UniquePipelineLayout layout;
  UniqueRenderPass rp_depth, rp_head, rp_hair;
  UniquePipeline pipe_shadow_head, pipe_head, pipe_hair;
  UniquePipeline pipe_resolve, pipe_raster;
  UniquePipeline pipe_project, pipe_scan, pipe_bin, pipe_opacity;
  std::uint32_t resolve_k = 0, raster_k = 0;
  UniqueSampler sampler;
  TimestampQueries timestamps;
  bool has_timestamps = false;

  std::uint32_t shadow_size = 0, width = 0, height = 0;
  Image2D shadow_head, head_color, head_depth, heads;
  UniqueFramebuffer fb_shadow_head, fb_head, fb_hair;

  Buffer ubo, points, point_info, point_color, hair_indices, head_vertices, head_indices;
  Buffer band_indices;  // the segments that reach the band being drawn (bands only)
  Buffer nodes, counter, out_color, out_aov;
  Buffer point_shade, opacity;
  TileBins view_bins, light_bins;
  std::uint32_t opacity_size = 0;
  std::uint32_t node_capacity = 0;
  // Hair fragments of the last frame and its size: a frame of the same size that needed bands
  // starts with bands, without first drawing the whole frame only to count its fragments.
  std::uint32_t last_fragments = 0, last_width = 0, last_height = 0;

  Status init();
  Status init_compute();
  Result<UniqueRenderPass> make_render_pass(bool color, VkImageLayout depth_initial,
                                            VkImageLayout depth_subpass, VkImageLayout depth_final,
                                            bool load_depth);
  Result<UniquePipeline> make_graphics_pipeline(const char* vert, const char* frag,
                                                bool vertex_input, bool depth_write,
                                                bool depth_bias, VkRenderPass rp);
  Result<UniquePipeline> make_compute_pipeline(const char* shader, const std::uint32_t* k);
  Status ensure_resolve(std::uint32_t k);
  Status ensure_raster(std::uint32_t k);
  Status ensure_targets(std::uint32_t w, std::uint32_t h, std::uint32_t s);
  Status ensure_buffer(Buffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage, MemoryUse use);
  /// Sizes `bins` for a w x h target and `points` points, its list for at least `pairs` entries.
  Status ensure_bins(TileBins& bins, std::uint32_t w, std::uint32_t h, std::size_t points,
                     std::uint32_t pairs);
  /// Sizes the per-point shading and the s x s opacity map.
  Status ensure_compute_buffers(std::size_t points, std::uint32_t opacity_texels_per_side);
  void write_descriptors();
  /// Records the compute rasteriser's binning of every segment for camera 0 (key light) or 1
  /// (view), then, for the light, its opacity map, for the view the K-buffer raster into
  /// out_color. `point_count`: strand points in `points`.
  void record_bins(VkCommandBuffer cmd, std::uint32_t camera, std::uint32_t point_count);
  void record_opacity_map(VkCommandBuffer cmd);
  void record_raster(VkCommandBuffer cmd);
  /// Records copies of both cameras' pair totals into counter[1] (light) and counter[2] (view).
  void record_bin_totals(VkCommandBuffer cmd, bool light, bool view);
  Result<Image> render(const Scene& scene, const Camera& camera, const RenderSettings& settings);
};

}  // namespace coif::render
