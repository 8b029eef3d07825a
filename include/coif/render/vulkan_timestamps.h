#pragma once
// GPU timestamps: how long recorded work took on the device, in nanoseconds.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"
#include "coif/render/vulkan_context.h"
#include "coif/render/vulkan_handle.h"

namespace coif::render {

struct TimestampQueries {
  UniqueQueryPool pool;
  std::uint32_t count = 0;
  double period_ns = 1.0;  ///< VkPhysicalDeviceLimits::timestampPeriod: ns per tick
  std::uint32_t valid_bits = 64;
};

/// A pool of `count` (> 0) timestamp queries. Internal error when the context's queue family
/// has no timestamps (timestampValidBits == 0).
Result<TimestampQueries> create_timestamp_queries(const VulkanContext& ctx, std::uint32_t count);

/// Records a reset of all queries; must precede the first record_timestamp in every submission
/// that reuses the pool (outside a render pass).
void record_reset(VkCommandBuffer cmd, const TimestampQueries& queries);

/// Records timestamp `index` written when all prior commands reach `stage`.
void record_timestamp(VkCommandBuffer cmd, const TimestampQueries& queries, std::uint32_t index,
                      VkPipelineStageFlagBits stage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);

/// The `count` timestamps in ns relative to timestamp 0 (so [0] == 0), after the submission that
/// wrote them finished (waits for the results). Handles wrap-around of valid_bits-wide counters.
Result<std::vector<double>> read_timestamps_ns(const VulkanContext& ctx,
                                               const TimestampQueries& queries);

}  // namespace coif::render
