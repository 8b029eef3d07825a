#pragma once
// 2D images with their own memory and one view, for render targets, shadow maps and storage
// images (the renderer's per-pixel list heads).
#include <cstdint>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"
#include "coif/render/vulkan_context.h"
#include "coif/render/vulkan_handle.h"

namespace coif::render {

/// A VkImage (2D, one mip level, one layer, one sample, optimal tiling) bound to its own
/// DEVICE_LOCAL-preferred memory, plus a view of the whole image. Move-only; members are
/// destroyed view, image, memory.
struct Image2D {
  UniqueDeviceMemory memory;
  UniqueImage image;
  UniqueImageView view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

/// True for the depth formats (the view then uses the DEPTH aspect).
bool is_depth_format(VkFormat format);

/// Creates a width x height image of `format` for `usage`. Bad input for a zero size, a size
/// above maxImageDimension2D, or a format/usage pair the device does not support (named).
Result<Image2D> create_image_2d(const VulkanContext& ctx, std::uint32_t width, std::uint32_t height,
                                VkFormat format, VkImageUsageFlags usage);

/// Records a layout transition of the whole image with a full memory dependency between the
/// given stages (the access masks cover every read and write those stages may do).
void record_image_barrier(VkCommandBuffer cmd, const Image2D& image, VkImageLayout old_layout,
                          VkImageLayout new_layout, VkPipelineStageFlags src_stage,
                          VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                          VkAccessFlags dst_access);

}  // namespace coif::render
