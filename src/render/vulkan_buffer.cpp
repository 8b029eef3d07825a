#include "coif/render/vulkan_buffer.h"

#include <cstring>

#include <fmt/format.h>

#include "coif/render/vulkan_commands.h"

namespace coif::render {

Result<std::uint32_t> find_memory_type(const VkPhysicalDeviceMemoryProperties& properties,
                                       std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                       VkMemoryPropertyFlags preferred) {
  int fallback = -1;
  for (std::uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    const VkMemoryPropertyFlags f = properties.memoryTypes[i].propertyFlags;
    if ((f & required) != required) continue;
    if ((f & preferred) == preferred) return i;
    if (fallback < 0) fallback = static_cast<int>(i);
  }
  if (fallback >= 0) return static_cast<std::uint32_t>(fallback);
  return internal_error(fmt::format(
      "the Vulkan device has no memory type with property flags 0x{:x} among the allowed types "
      "(bits 0x{:x})",
      required, type_bits));
}

Result<Buffer> create_buffer(const VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                             MemoryUse use) {
  if (size == 0) return bad_input("create_buffer: size is 0; Vulkan buffers need at least 1 byte");
  if ((usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) &&
      size > ctx.properties.limits.maxStorageBufferRange)
    return bad_input(fmt::format(
        "create_buffer: {} bytes exceed maxStorageBufferRange ({} bytes) of {}: split the data "
        "or lower its size",
        size, ctx.properties.limits.maxStorageBufferRange, ctx.device_name()));

  VkBufferCreateInfo bci{};
  bci.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  bci.size = size;
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer raw = VK_NULL_HANDLE;
  VkResult r = vkCreateBuffer(ctx.device, &bci, nullptr, &raw);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateBuffer", r);
  Buffer buf;
  buf.buffer = UniqueBuffer(ctx.device, raw);
  buf.size = size;

  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device, raw, &req);
  VkMemoryPropertyFlags required = 0, preferred = 0;
  switch (use) {
    case MemoryUse::DeviceLocal:
      preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      break;
    case MemoryUse::Upload:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::Readback:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  auto type = find_memory_type(ctx.memory_properties, req.memoryTypeBits, required, preferred);
  if (!type) return type.error();
  buf.memory_type = *type;
  buf.memory_flags = ctx.memory_properties.memoryTypes[*type].propertyFlags;

  VkMemoryAllocateInfo mai{};
  mai.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = *type;
  VkDeviceMemory mem = VK_NULL_HANDLE;
  r = vkAllocateMemory(ctx.device, &mai, nullptr, &mem);
  if (r != VK_SUCCESS)
    return vulkan_error(fmt::format("vkAllocateMemory of {} bytes", req.size), r);
  buf.memory = UniqueDeviceMemory(ctx.device, mem);
  r = vkBindBufferMemory(ctx.device, raw, mem, 0);
  if (r != VK_SUCCESS) return vulkan_error("vkBindBufferMemory", r);

  // Map whatever is host-visible, DeviceLocal included: on unified memory that saves a staging
  // copy in upload()/download().
  if (buf.memory_flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
    r = vkMapMemory(ctx.device, mem, 0, VK_WHOLE_SIZE, 0, &buf.mapped);
    if (r != VK_SUCCESS) return vulkan_error("vkMapMemory", r);
  }
  return buf;
}

void record_copy(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize size) {
  VkBufferCopy region{0, 0, size};
  vkCmdCopyBuffer(cmd, src.buffer, dst.buffer, 1, &region);
}

void record_barrier(VkCommandBuffer cmd, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                    VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
  VkMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  barrier.srcAccessMask = src_access;
  barrier.dstAccessMask = dst_access;
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

Status upload(const VulkanContext& ctx, const Buffer& dst, std::span<const std::byte> data) {
  if (data.size() > dst.size)
    return bad_input(fmt::format("upload: {} bytes do not fit a buffer of {} bytes", data.size(),
                                 dst.size));
  if (data.empty()) return {};
  if (dst.mapped) {
    // The host write must not race a GPU read of the same buffer still in flight.
    vkDeviceWaitIdle(ctx.device);
    std::memcpy(dst.mapped, data.data(), data.size());
    if (!(dst.memory_flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)) {
      VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, dst.memory, 0,
                                VK_WHOLE_SIZE};
      VkResult r = vkFlushMappedMemoryRanges(ctx.device, 1, &range);
      if (r != VK_SUCCESS) return vulkan_error("vkFlushMappedMemoryRanges", r);
    }
    return {};
  }
  auto staging = create_buffer(ctx, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
  if (!staging) return staging.error();
  std::memcpy(staging->mapped, data.data(), data.size());
  // Host writes before vkQueueSubmit are made visible to the device by the submission itself.
  return submit_one_shot(ctx, [&](VkCommandBuffer cmd) { record_copy(cmd, *staging, dst, data.size()); });
}

Status download(const VulkanContext& ctx, const Buffer& src, std::span<std::byte> r_data) {
  if (r_data.size() > src.size)
    return bad_input(fmt::format("download: {} bytes requested from a buffer of {} bytes",
                                 r_data.size(), src.size));
  if (r_data.empty()) return {};
  vkDeviceWaitIdle(ctx.device);
  if (src.mapped) {
    if (!(src.memory_flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)) {
      VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, src.memory, 0,
                                VK_WHOLE_SIZE};
      VkResult r = vkInvalidateMappedMemoryRanges(ctx.device, 1, &range);
      if (r != VK_SUCCESS) return vulkan_error("vkInvalidateMappedMemoryRanges", r);
    }
    std::memcpy(r_data.data(), src.mapped, r_data.size());
    return {};
  }
  auto staging = create_buffer(ctx, r_data.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  if (!staging) return staging.error();
  COIF_TRY(submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    record_copy(cmd, src, *staging, r_data.size());
    // A fence wait alone does not make device writes visible to the host.
    record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
  }));
  std::memcpy(r_data.data(), staging->mapped, r_data.size());
  return {};
}

}  // namespace coif::render
