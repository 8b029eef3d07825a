#pragma once
// Buffers with their own memory, chosen by what the host does with them.
#include <cstddef>
#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"
#include "coif/render/vulkan_context.h"
#include "coif/render/vulkan_handle.h"

namespace coif::render {

enum class MemoryUse {
  /// GPU-only data (node buffers, strand segments): DEVICE_LOCAL where the device has it. On
  /// unified memory (lavapipe, integrated GPUs) such memory may also be host-visible, and then
  /// Buffer::mapped is set, but code must not rely on it: use upload/download helpers.
  DeviceLocal,
  /// Host writes, GPU reads (staging, per-frame constants): HOST_VISIBLE | HOST_COHERENT, mapped.
  Upload,
  /// GPU writes, host reads (readback): HOST_VISIBLE | HOST_COHERENT, HOST_CACHED preferred so
  /// reading on the CPU is not uncached; mapped.
  Readback,
};

/// A VkBuffer bound at offset 0 to its own VkDeviceMemory. Move-only; destroys the buffer
/// before its memory (member order).
struct Buffer {
  UniqueDeviceMemory memory;
  UniqueBuffer buffer;
  VkDeviceSize size = 0;                  ///< bytes requested (the allocation may be larger)
  std::uint32_t memory_type = 0;          ///< index into VkPhysicalDeviceMemoryProperties
  VkMemoryPropertyFlags memory_flags = 0; ///< property flags of that memory type
  void* mapped = nullptr;  ///< persistent mapping of the whole buffer when host-visible, else null

  /// The mapped bytes (empty when not host-visible).
  std::span<std::byte> bytes() const {
    return mapped ? std::span<std::byte>(static_cast<std::byte*>(mapped), size)
                  : std::span<std::byte>();
  }
};

/// Index of a memory type allowed by `type_bits` (VkMemoryRequirements::memoryTypeBits) with
/// all `required` flags, preferring one that also has all `preferred` flags. Error when none.
Result<std::uint32_t> find_memory_type(const VkPhysicalDeviceMemoryProperties& properties,
                                       std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                       VkMemoryPropertyFlags preferred = 0);

/// Creates a buffer of `size` bytes (> 0) for `usage`. Upload and Readback buffers are mapped.
/// Bad input for size 0 or a size above the device's maxStorageBufferRange when `usage` has
/// STORAGE_BUFFER (lavapipe: 128 MiB), naming the limit.
Result<Buffer> create_buffer(const VulkanContext& ctx, VkDeviceSize size,
                             VkBufferUsageFlags usage, MemoryUse use);

/// Copies `data` into the start of `dst`. Host-visible `dst`: a memcpy. Otherwise through a
/// temporary staging buffer and a one-shot copy (dst needs TRANSFER_DST usage); waits.
Status upload(const VulkanContext& ctx, const Buffer& dst, std::span<const std::byte> data);

/// Copies the first r_data.size() bytes of `src` into r_data, the mirror of upload() (src needs
/// TRANSFER_SRC usage when it is not host-visible). Waits for the device to go idle first, so
/// whatever wrote `src` is finished.
Status download(const VulkanContext& ctx, const Buffer& src, std::span<std::byte> r_data);

/// Records a copy of `size` bytes from src to dst (both offsets 0).
void record_copy(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize size);

/// Records a global memory barrier: the simplest correct dependency between two commands in one
/// command buffer (e.g. TRANSFER write -> COMPUTE_SHADER read).
void record_barrier(VkCommandBuffer cmd, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                    VkPipelineStageFlags dst_stage, VkAccessFlags dst_access);

}  // namespace coif::render
