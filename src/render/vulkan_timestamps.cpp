#include "coif/render/vulkan_timestamps.h"

#include <fmt/format.h>

namespace coif::render {

Result<TimestampQueries> create_timestamp_queries(const VulkanContext& ctx, std::uint32_t count) {
  if (count == 0) return bad_input("create_timestamp_queries: count is 0");
  if (ctx.timestamp_valid_bits == 0)
    return internal_error(fmt::format("{} has no timestamps on its queue family {}",
                                      ctx.device_name(), ctx.queue_family));
  VkQueryPoolCreateInfo ci{};
  ci.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
  ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  ci.queryCount = count;
  VkQueryPool pool = VK_NULL_HANDLE;
  VkResult r = vkCreateQueryPool(ctx.device, &ci, nullptr, &pool);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateQueryPool", r);
  TimestampQueries q;
  q.pool = UniqueQueryPool(ctx.device, pool);
  q.count = count;
  q.period_ns = ctx.properties.limits.timestampPeriod;
  q.valid_bits = ctx.timestamp_valid_bits;
  return q;
}

void record_reset(VkCommandBuffer cmd, const TimestampQueries& queries) {
  vkCmdResetQueryPool(cmd, queries.pool, 0, queries.count);
}

void record_timestamp(VkCommandBuffer cmd, const TimestampQueries& queries, std::uint32_t index,
                      VkPipelineStageFlagBits stage) {
  vkCmdWriteTimestamp(cmd, stage, queries.pool, index);
}

Result<std::vector<double>> read_timestamps_ns(const VulkanContext& ctx,
                                               const TimestampQueries& queries) {
  std::vector<std::uint64_t> ticks(queries.count);
  VkResult r = vkGetQueryPoolResults(ctx.device, queries.pool, 0, queries.count,
                                     ticks.size() * sizeof(std::uint64_t), ticks.data(),
                                     sizeof(std::uint64_t),
                                     VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
  if (r != VK_SUCCESS) return vulkan_error("vkGetQueryPoolResults", r);
  // Only the low valid_bits bits count; differences modulo 2^valid_bits survive one wrap.
  const std::uint64_t mask =
      queries.valid_bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << queries.valid_bits) - 1;
  std::vector<double> ns(queries.count);
  for (std::uint32_t i = 0; i < queries.count; ++i)
    ns[i] = static_cast<double>((ticks[i] - ticks[0]) & mask) * queries.period_ns;
  return ns;
}

}  // namespace coif::render
