#pragma once
// One-shot command submission: record, submit, wait on a fence. For setup, uploads, tests and
// offline renders; the interactive renderer keeps its own per-frame command buffers.
#include <cstdint>
#include <functional>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"
#include "coif/render/vulkan_context.h"

namespace coif::render {

/// Allocates a primary command buffer from ctx.command_pool, begins it (ONE_TIME_SUBMIT), calls
/// `record`, ends it, submits it to ctx.queue with a fresh fence and waits up to `timeout_ns`
/// (default 60 s: lavapipe is slow, but a hang must not stall a test run forever). The command
/// buffer and fence are freed before returning, also on error. Error on timeout (the device is
/// then still busy: the caller should destroy the context) or device loss.
Status submit_one_shot(const VulkanContext& ctx, const std::function<void(VkCommandBuffer)>& record,
                       std::uint64_t timeout_ns = 60'000'000'000ull);

}  // namespace coif::render
