// The saxpy compute shader on lavapipe under the validation layer (with synchronization
// validation): every output exact, the tail past n untouched, and not one validation message.
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "coif/render/shaders.h"
#include "coif/render/vulkan_buffer.h"
#include "coif/render/vulkan_commands.h"
#include "coif/render/vulkan_compute.h"
#include "coif/render/vulkan_timestamps.h"
#include "vulkan_test_env.h"

namespace coif::render {
namespace {

using testing::describe;
using testing::validated_lavapipe_options;

struct SaxpyParams {
  float a;
  std::uint32_t n;
};

std::span<const std::byte> as_bytes_of(const std::vector<float>& v) {
  return std::as_bytes(std::span<const float>(v));
}

TEST(VulkanCompute, SaxpyIsExactAndValidationStaysSilent) {
  auto log = std::make_shared<ValidationLog>();
  {
    auto ctx = create_vulkan_context(validated_lavapipe_options(log));
    ASSERT_TRUE(ctx) << ctx.error().message;
    ASSERT_TRUE(ctx->validation_enabled);
    ASSERT_NE(ctx->messenger, VK_NULL_HANDLE);

    // n is not a multiple of the 64-wide workgroup, and the buffers are longer than n, so the
    // shader's bounds check is exercised and the tail must come back unchanged.
    constexpr std::uint32_t n = 100'003;
    constexpr std::uint32_t tail = 61;
    constexpr std::uint32_t size = n + tail;
    // a = 0.5 makes a*x exact, so the GPU's result equals the CPU's whether or not the driver
    // contracts the multiply-add into an FMA: one rounding either way.
    const float a = 0.5f;
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> dist(-1000.0f, 1000.0f);
    std::vector<float> x(size), y(size);
    for (auto& v : x) v = dist(rng);
    for (auto& v : y) v = dist(rng);

    const VkDeviceSize bytes = size * sizeof(float);
    auto x_staging = create_buffer(*ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    auto y_staging = create_buffer(*ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    auto x_dev = create_buffer(*ctx, bytes,
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               MemoryUse::DeviceLocal);
    auto y_dev = create_buffer(*ctx, bytes,
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                               MemoryUse::DeviceLocal);
    auto readback = create_buffer(*ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    ASSERT_TRUE(x_staging && y_staging && x_dev && y_dev && readback);
    ASSERT_NE(x_staging->mapped, nullptr);
    ASSERT_NE(readback->mapped, nullptr);
    EXPECT_TRUE(x_dev->memory_flags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    EXPECT_TRUE(readback->memory_flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    std::memcpy(x_staging->mapped, x.data(), bytes);
    std::memcpy(y_staging->mapped, y.data(), bytes);

    auto pipeline = create_compute_pipeline(*ctx, {"saxpy.comp", 2, sizeof(SaxpyParams)});
    ASSERT_TRUE(pipeline) << pipeline.error().message;
    const VkBuffer bindings[] = {x_dev->buffer, y_dev->buffer};
    ASSERT_TRUE(bind_storage_buffers(*ctx, *pipeline, bindings));
    auto timestamps = create_timestamp_queries(*ctx, 2);
    ASSERT_TRUE(timestamps) << timestamps.error().message;

    const SaxpyParams params{a, n};
    Status done = submit_one_shot(*ctx, [&](VkCommandBuffer cmd) {
      record_reset(cmd, *timestamps);
      record_copy(cmd, *x_staging, *x_dev, bytes);
      record_copy(cmd, *y_staging, *y_dev, bytes);
      record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                     VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
      record_timestamp(cmd, *timestamps, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
      record_dispatch(cmd, *pipeline, std::as_bytes(std::span(&params, 1)), group_count(n, 64));
      record_timestamp(cmd, *timestamps, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
      record_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                     VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
      record_copy(cmd, *y_dev, *readback, bytes);
      record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
    });
    ASSERT_TRUE(done) << done.error().message;

    std::vector<float> out(size);
    std::memcpy(out.data(), readback->mapped, bytes);
    int wrong = 0;
    for (std::uint32_t i = 0; i < size; ++i) {
      const float expected = i < n ? a * x[i] + y[i] : y[i];
      if (out[i] != expected && ++wrong <= 5)
        ADD_FAILURE() << "y[" << i << "] = " << out[i] << ", expected " << expected
                      << (i < n ? " (a*x+y)" : " (past n: unchanged)") << " from x = " << x[i]
                      << ", y = " << y[i];
    }
    EXPECT_EQ(wrong, 0) << "wrong elements of " << size;

    // download() (mapped path on lavapipe) must agree with the explicit readback.
    std::vector<float> again(size);
    ASSERT_TRUE(download(*ctx, *y_dev, std::as_writable_bytes(std::span(again))));
    EXPECT_EQ(0, std::memcmp(again.data(), out.data(), bytes));

    auto ns = read_timestamps_ns(*ctx, *timestamps);
    ASSERT_TRUE(ns) << ns.error().message;
    EXPECT_EQ((*ns)[0], 0.0);
    EXPECT_GT((*ns)[1], 0.0) << "the dispatch of " << n << " invocations took no time";
    std::printf("saxpy of %u floats on %s: %.3f ms GPU time\n", n,
                std::string(ctx->device_name()).c_str(), (*ns)[1] * 1e-6);
    // Buffers and pipeline go before the context (declaration order): no leak reports.
  }
  // Counted after the context is gone, so messages from vkDestroyDevice/vkDestroyInstance
  // (leaked objects) would fail the test too.
  EXPECT_EQ(log->count(), 0) << describe(*log);
}

TEST(VulkanCompute, UploadAndDownloadRoundTrip) {
  auto log = std::make_shared<ValidationLog>();
  {
    auto ctx = create_vulkan_context(validated_lavapipe_options(log));
    ASSERT_TRUE(ctx) << ctx.error().message;
    std::vector<float> data(1000);
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<float>(i) * 0.25f - 7.0f;
    auto buf = create_buffer(*ctx, data.size() * sizeof(float),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                             MemoryUse::DeviceLocal);
    ASSERT_TRUE(buf) << buf.error().message;
    ASSERT_TRUE(upload(*ctx, *buf, as_bytes_of(data)));
    std::vector<float> back(data.size(), -1.0f);
    ASSERT_TRUE(download(*ctx, *buf, std::as_writable_bytes(std::span(back))));
    EXPECT_EQ(back, data);
    // Too much data for the buffer is bad input, not a silent truncation.
    std::vector<float> big(data.size() + 1);
    Status s = upload(*ctx, *buf, as_bytes_of(big));
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().kind, ErrorKind::BadInput);
  }
  EXPECT_EQ(log->count(), 0) << describe(*log);
}

TEST(VulkanCompute, PipelineDescriptionErrorsNameTheField) {
  auto log = std::make_shared<ValidationLog>();
  {
    auto ctx = create_vulkan_context(validated_lavapipe_options(log));
    ASSERT_TRUE(ctx) << ctx.error().message;
    auto odd = create_compute_pipeline(*ctx, {"saxpy.comp", 2, 6});
    ASSERT_FALSE(odd);
    EXPECT_EQ(odd.error().kind, ErrorKind::BadInput);
    EXPECT_NE(odd.error().message.find("push_constant_bytes"), std::string::npos) << odd.error().message;
    auto unknown = create_compute_pipeline(*ctx, {"nope.comp", 2, 8});
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error().kind, ErrorKind::NotFound);
    EXPECT_NE(unknown.error().message.find("saxpy.comp"), std::string::npos) << unknown.error().message;
    EXPECT_NE(unknown.error().message.find("shaders/CMakeLists.txt"), std::string::npos);
    auto zero = create_buffer(*ctx, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
    ASSERT_FALSE(zero);
    EXPECT_EQ(zero.error().kind, ErrorKind::BadInput);
    auto huge = create_buffer(*ctx, VkDeviceSize{ctx->properties.limits.maxStorageBufferRange} + 4,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
    ASSERT_FALSE(huge);
    EXPECT_NE(huge.error().message.find("maxStorageBufferRange"), std::string::npos);
  }
  // The checks happen before any Vulkan call, so the layer has nothing to report.
  EXPECT_EQ(log->count(), 0) << describe(*log);
}

TEST(VulkanCompute, EmbeddedSaxpyIsSpirv) {
  auto words = shader_spirv("saxpy.comp");
  ASSERT_GE(words.size(), 5u);
  EXPECT_EQ(words[0], 0x07230203u);
  EXPECT_TRUE(shader_spirv("missing.comp").empty());
}

}  // namespace
}  // namespace coif::render
