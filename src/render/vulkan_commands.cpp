#include "coif/render/vulkan_commands.h"

#include "coif/render/vulkan_handle.h"

namespace coif::render {

Status submit_one_shot(const VulkanContext& ctx, const std::function<void(VkCommandBuffer)>& record,
                       std::uint64_t timeout_ns) {
  VkCommandBufferAllocateInfo cai{};
  cai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  cai.commandPool = ctx.command_pool;
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkResult r = vkAllocateCommandBuffers(ctx.device, &cai, &cmd);
  if (r != VK_SUCCESS) return vulkan_error("vkAllocateCommandBuffers", r);
  // Frees the command buffer on every return path (after the fence, declared later, is gone).
  struct FreeOnExit {
    const VulkanContext& ctx;
    VkCommandBuffer cmd;
    ~FreeOnExit() { vkFreeCommandBuffers(ctx.device, ctx.command_pool, 1, &cmd); }
  } guard{ctx, cmd};

  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  r = vkBeginCommandBuffer(cmd, &begin);
  if (r != VK_SUCCESS) return vulkan_error("vkBeginCommandBuffer", r);
  record(cmd);
  r = vkEndCommandBuffer(cmd);
  if (r != VK_SUCCESS) return vulkan_error("vkEndCommandBuffer", r);

  VkFenceCreateInfo fci{};
  fci.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  VkFence raw_fence = VK_NULL_HANDLE;
  r = vkCreateFence(ctx.device, &fci, nullptr, &raw_fence);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateFence", r);
  UniqueFence fence(ctx.device, raw_fence);

  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  r = vkQueueSubmit(ctx.queue, 1, &si, fence);
  if (r != VK_SUCCESS) return vulkan_error("vkQueueSubmit", r);
  r = vkWaitForFences(ctx.device, 1, &raw_fence, VK_TRUE, timeout_ns);
  if (r != VK_SUCCESS) {
    // Destroying a pending fence or command buffer is invalid, so wait for the device after
    // all: the call still reports the overrun, but returns only once the work is done.
    vkDeviceWaitIdle(ctx.device);
    if (r == VK_TIMEOUT)
      return internal_error(
          "a Vulkan submission did not finish within its timeout: the work is too large for "
          "this device (lavapipe runs on the CPU) or the GPU hangs");
    return vulkan_error("vkWaitForFences", r);
  }
  return {};
}

}  // namespace coif::render
