// The compute rasteriser and the key light's deep opacity map (issue 15): strands binned to
// screen tiles and rasterised with analytic coverage in compute passes, shared by the view (a
// K-buffer per pixel, shaders/hair_raster.comp) and the key light (the opacity map,
// shaders/hair_opacity.comp). Lavapipe pays for every triangle the graphics pipeline sets up
// (two per segment); here a segment costs one projection per point and a test per pixel of
// the tiles it reaches. Only core Vulkan 1.2: 32-bit integer buffer atomics, shared memory and
// barriers; no subgroup operations, no float atomics.
#include <algorithm>

#include <fmt/format.h>

#include "coif/render/vulkan_compute.h"
#include "hair_renderer_impl.h"

namespace coif::render {

Result<UniquePipeline> HairRenderer::Impl::make_compute_pipeline(const char* shader,
                                                                 const std::uint32_t* k) {
  auto module = create_shader_module(ctx, shader);
  if (!module) return module.error();
  VkSpecializationMapEntry entry{0, 0, sizeof(std::uint32_t)};
  VkSpecializationInfo spec{1, &entry, sizeof(std::uint32_t), k};
  VkComputePipelineCreateInfo cci{};
  cci.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  cci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  cci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cci.stage.module = *module;
  cci.stage.pName = "main";
  cci.stage.pSpecializationInfo = k ? &spec : nullptr;
  cci.layout = layout;
  VkPipeline p = VK_NULL_HANDLE;
  VkResult r = vkCreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &cci, nullptr, &p);
  if (r != VK_SUCCESS)
    return vulkan_error(fmt::format("vkCreateComputePipelines for shaders/{}", shader), r);
  return UniquePipeline(ctx.device, p);
}

Status HairRenderer::Impl::init_compute() {
  struct {
    UniquePipeline* pipe;
    const char* shader;
  } const pipes[] = {{&pipe_project, "hair_project.comp"},
                     {&pipe_scan, "hair_tile_scan.comp"},
                     {&pipe_bin, "hair_tile_bin.comp"},
                     {&pipe_opacity, "hair_opacity.comp"}};
  for (const auto& p : pipes) {
    auto made = make_compute_pipeline(p.shader, nullptr);
    if (!made) return made.error();
    *p.pipe = std::move(*made);
  }
  return {};
}

Status HairRenderer::Impl::ensure_raster(std::uint32_t k) {
  if (pipe_raster && raster_k == k) return {};
  pipe_raster.reset();
  auto made = make_compute_pipeline("hair_raster.comp", &k);
  if (!made) return made.error();
  pipe_raster = std::move(*made);
  raster_k = k;
  return {};
}

Status HairRenderer::Impl::ensure_bins(TileBins& bins, std::uint32_t w, std::uint32_t h,
                                       std::size_t point_count, std::uint32_t pairs) {
  bins.tiles_x = group_count(w, kTileSize);
  bins.tiles_y = group_count(h, kTileSize);
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  COIF_TRY(ensure_buffer(bins.projected, VkDeviceSize(point_count) * 16, storage, MemoryUse::DeviceLocal));
  COIF_TRY(ensure_buffer(bins.tile_count, VkDeviceSize(bins.tiles()) * 4,
                         storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal));
  COIF_TRY(ensure_buffer(bins.tile_offset, VkDeviceSize(bins.tiles() + 1) * 4,
                         storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         MemoryUse::DeviceLocal));
  COIF_TRY(ensure_buffer(bins.tile_list, VkDeviceSize(std::max(pairs, 64u)) * 4, storage,
                         MemoryUse::DeviceLocal));
  bins.list_capacity = static_cast<std::uint32_t>(
      std::min<VkDeviceSize>(bins.tile_list.size / 4, 0xffffffffu));
  return {};
}

Status HairRenderer::Impl::ensure_compute_buffers(std::size_t point_count, std::uint32_t s) {
  COIF_TRY(ensure_buffer(point_shade, VkDeviceSize(point_count) * 16,
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal));
  COIF_TRY(ensure_buffer(opacity, VkDeviceSize(s) * s * kOpacityTexelBytes,
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         MemoryUse::DeviceLocal));
  opacity_size = s;
  return {};
}

namespace {

void compute_to_compute(VkCommandBuffer cmd) {
  record_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                 VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

void push_bins(VkCommandBuffer cmd, VkPipelineLayout layout, std::uint32_t camera,
               const TileBins& bins) {
  const std::uint32_t pc[4] = {camera, bins.tiles_x, bins.tiles_y, bins.list_capacity};
  vkCmdPushConstants(cmd, layout, kAllStages, 0, sizeof pc, pc);
}

}  // namespace

void HairRenderer::Impl::record_bins(VkCommandBuffer cmd, std::uint32_t camera,
                                     std::uint32_t point_count) {
  const TileBins& bins = camera == 0 ? light_bins : view_bins;
  const VkDescriptorSet s = camera == 0 ? set_light : set;
  vkCmdFillBuffer(cmd, bins.tile_count.buffer, 0, VkDeviceSize(bins.tiles()) * 4, 0);
  // The fill, and whatever read the bins or wrote the shadow map before, is done.
  record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT,
                 VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                 VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &s, 0, nullptr);
  push_bins(cmd, layout, camera, bins);
  const std::uint32_t point_groups = group_count(std::max(point_count, 1u), 64);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe_project);
  vkCmdDispatch(cmd, point_groups, 1, 1);
  compute_to_compute(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe_scan);
  vkCmdDispatch(cmd, 1, 1, 1);
  compute_to_compute(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe_bin);
  vkCmdDispatch(cmd, point_groups, 1, 1);
  compute_to_compute(cmd);
}

void HairRenderer::Impl::record_opacity_map(VkCommandBuffer cmd) {
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set_light, 0, nullptr);
  push_bins(cmd, layout, 0, light_bins);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe_opacity);
  vkCmdDispatch(cmd, light_bins.tiles_x, light_bins.tiles_y, 1);
  // Read by the view's point shading (compute), the hair's vertex shader and the head's fragments.
  record_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                     VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_SHADER_READ_BIT);
}

void HairRenderer::Impl::record_raster(VkCommandBuffer cmd) {
  // The head pass's colour and depth are read as textures.
  record_barrier(cmd, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT,
                 VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
  push_bins(cmd, layout, 1, view_bins);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe_raster);
  vkCmdDispatch(cmd, view_bins.tiles_x, view_bins.tiles_y, 1);
  record_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                 VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_ACCESS_HOST_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT);
}

void HairRenderer::Impl::record_bin_totals(VkCommandBuffer cmd, bool light, bool view) {
  record_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                 VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT);
  if (light) {
    const VkBufferCopy c{VkDeviceSize(light_bins.tiles()) * 4, 4, 4};
    vkCmdCopyBuffer(cmd, light_bins.tile_offset.buffer, counter.buffer, 1, &c);
  }
  if (view) {
    const VkBufferCopy c{VkDeviceSize(view_bins.tiles()) * 4, 8, 4};
    vkCmdCopyBuffer(cmd, view_bins.tile_offset.buffer, counter.buffer, 1, &c);
  }
  record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_ACCESS_HOST_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT);
}

}  // namespace coif::render
