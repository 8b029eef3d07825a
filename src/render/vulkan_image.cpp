#include "coif/render/vulkan_image.h"

#include <fmt/format.h>

#include "coif/render/vulkan_buffer.h"

namespace coif::render {

bool is_depth_format(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return true;
    default:
      return false;
  }
}

Result<Image2D> create_image_2d(const VulkanContext& ctx, std::uint32_t width, std::uint32_t height,
                                VkFormat format, VkImageUsageFlags usage) {
  const std::uint32_t max_dim = ctx.properties.limits.maxImageDimension2D;
  if (width == 0 || height == 0 || width > max_dim || height > max_dim)
    return bad_input(fmt::format(
        "create_image_2d: {} x {} pixels is outside 1..{} (maxImageDimension2D of {}): choose a "
        "smaller image size",
        width, height, max_dim, ctx.device_name()));
  VkImageFormatProperties fp{};
  VkResult r = vkGetPhysicalDeviceImageFormatProperties(ctx.physical_device, format,
                                                        VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL,
                                                        usage, 0, &fp);
  if (r != VK_SUCCESS)
    return bad_input(fmt::format(
        "create_image_2d: {} does not support format {} with usage 0x{:x} ({})",
        ctx.device_name(), static_cast<int>(format), usage, to_string(r)));

  VkImageCreateInfo ici{};
  ici.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = format;
  ici.extent = {width, height, 1};
  ici.mipLevels = 1;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = usage;
  ici.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage raw = VK_NULL_HANDLE;
  r = vkCreateImage(ctx.device, &ici, nullptr, &raw);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateImage", r);
  Image2D img;
  img.image = UniqueImage(ctx.device, raw);
  img.format = format;
  img.width = width;
  img.height = height;

  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device, raw, &req);
  auto type = find_memory_type(ctx.memory_properties, req.memoryTypeBits, 0,
                               VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!type) return type.error();
  VkMemoryAllocateInfo mai{};
  mai.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = *type;
  VkDeviceMemory mem = VK_NULL_HANDLE;
  r = vkAllocateMemory(ctx.device, &mai, nullptr, &mem);
  if (r != VK_SUCCESS)
    return vulkan_error(fmt::format("vkAllocateMemory of {} bytes for an image", req.size), r);
  img.memory = UniqueDeviceMemory(ctx.device, mem);
  r = vkBindImageMemory(ctx.device, raw, mem, 0);
  if (r != VK_SUCCESS) return vulkan_error("vkBindImageMemory", r);

  VkImageViewCreateInfo vci{};
  vci.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  vci.image = raw;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = format;
  vci.subresourceRange = {static_cast<VkImageAspectFlags>(is_depth_format(format)
                                                              ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                              : VK_IMAGE_ASPECT_COLOR_BIT),
                          0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  r = vkCreateImageView(ctx.device, &vci, nullptr, &view);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateImageView", r);
  img.view = UniqueImageView(ctx.device, view);
  return img;
}

void record_image_barrier(VkCommandBuffer cmd, const Image2D& image, VkImageLayout old_layout,
                          VkImageLayout new_layout, VkPipelineStageFlags src_stage,
                          VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                          VkAccessFlags dst_access) {
  VkImageMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = old_layout;
  b.newLayout = new_layout;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image.image;
  b.subresourceRange = {static_cast<VkImageAspectFlags>(is_depth_format(image.format)
                                                            ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                            : VK_IMAGE_ASPECT_COLOR_BIT),
                        0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

}  // namespace coif::render
