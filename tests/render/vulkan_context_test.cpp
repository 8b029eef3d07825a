// The headless context: the messenger really counts (so zero-message assertions can fail),
// what it counts, and the user-facing errors for a missing driver, layer or device.
#include <filesystem>
#include <unistd.h>
#include <string>

#include <gtest/gtest.h>

#include "coif/render/vulkan_context.h"
#include "vulkan_test_env.h"

namespace coif::render {
namespace {

using testing::describe;
using testing::ScopedEnv;
using testing::validated_lavapipe_options;

bool contains(const std::string& text, std::string_view part) {
  return text.find(part) != std::string::npos;
}

bool any_message_contains(const ValidationLog& log, std::string_view part) {
  for (const auto& m : log.counted_messages())
    if (contains(m, part)) return true;
  return false;
}

TEST(VulkanContext, CreatesLavapipeWithComputeQueueAndValidation) {
  auto log = std::make_shared<ValidationLog>();
  {
    auto ctx = create_vulkan_context(validated_lavapipe_options(log));
    ASSERT_TRUE(ctx) << ctx.error().message;
    EXPECT_TRUE(contains(std::string(ctx->device_name()), "llvmpipe"));
    EXPECT_EQ(ctx->properties.deviceType, VK_PHYSICAL_DEVICE_TYPE_CPU);
    EXPECT_GE(ctx->properties.apiVersion, VK_API_VERSION_1_2);
    EXPECT_GE(ctx->instance_version, VK_API_VERSION_1_2);
    EXPECT_TRUE(ctx->queue_has_graphics);  // lavapipe's one family does everything
    EXPECT_NE(ctx->queue, VK_NULL_HANDLE);
    EXPECT_NE(ctx->command_pool, VK_NULL_HANDLE);
    EXPECT_EQ(ctx->validation_log, log);

    // Moving keeps the messenger working: its user data is the shared log, not the context.
    VulkanContext moved = std::move(*ctx);
    EXPECT_EQ(ctx->device, VK_NULL_HANDLE);
    EXPECT_NE(moved.device, VK_NULL_HANDLE);
  }
  EXPECT_EQ(log->count(), 0) << describe(*log);
}

TEST(VulkanContext, MessengerCatchesZeroSizeBuffer) {
  auto log = std::make_shared<ValidationLog>();
  auto ctx = create_vulkan_context(validated_lavapipe_options(log));
  ASSERT_TRUE(ctx) << ctx.error().message;
  ASSERT_EQ(log->count(), 0) << describe(*log);

  // size 0 breaks VUID-VkBufferCreateInfo-size-00912; the layer reports it and, because it
  // skips the call, lavapipe never sees the bad size.
  VkBufferCreateInfo bci{};
  bci.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  bci.size = 0;
  bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  const VkResult r = vkCreateBuffer(ctx->device, &bci, nullptr, &buffer);
  if (buffer != VK_NULL_HANDLE) vkDestroyBuffer(ctx->device, buffer, nullptr);

  EXPECT_GE(log->errors(), 1) << "vkCreateBuffer(size 0) returned " << to_string(r)
                              << " and the messenger saw nothing";
  EXPECT_TRUE(any_message_contains(*log, "VUID-VkBufferCreateInfo-size-00912")) << describe(*log);
}

TEST(VulkanContext, MessengerReportsLeakedObjectsAfterTheContextIsGone) {
  auto log = std::make_shared<ValidationLog>();
  {
    auto ctx = create_vulkan_context(validated_lavapipe_options(log));
    ASSERT_TRUE(ctx) << ctx.error().message;
    VkBufferCreateInfo bci{};
    bci.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    bci.size = 256;
    bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer leaked = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateBuffer(ctx->device, &bci, nullptr, &leaked), VK_SUCCESS);
    ASSERT_EQ(log->count(), 0) << describe(*log);
    // `leaked` is deliberately never destroyed: vkDestroyDevice must complain.
  }
  EXPECT_GE(log->errors(), 1);
  EXPECT_TRUE(any_message_contains(*log, "vkDestroyDevice")) << describe(*log);
}

TEST(VulkanContext, CountsValidationWarningsAndErrorsOfAnyTypeOnly) {
  ValidationLog log;
  constexpr auto kGeneral = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
  constexpr auto kValidation = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  constexpr auto kPerformance = VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  constexpr auto kInfo = VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT;
  constexpr auto kWarning = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
  constexpr auto kError = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  log.record(kInfo, kGeneral, "Loader Message", "searching for layers");
  log.record(kWarning, kGeneral, "Loader Message", "a layer is older than the loader");
  log.record(kWarning, kPerformance, "BestPractices", "small allocation");
  log.record(kInfo, kValidation, "", "informational");
  EXPECT_EQ(log.count(), 0);
  EXPECT_EQ(log.seen(), 4);
  log.record(kWarning, kValidation, "VUID-w", "validation warning");
  EXPECT_EQ(log.warnings(), 1);
  log.record(kError, kGeneral, "Loader Message", "general error");
  log.record(kError, kPerformance, "", "performance error");
  log.record(kError, kValidation, "VUID-e", "validation error");
  EXPECT_EQ(log.errors(), 3);
  EXPECT_EQ(log.count(), 4);
  ASSERT_EQ(log.counted_messages().size(), 4u);
  EXPECT_TRUE(contains(log.counted_messages()[0], "VUID-w"));
  log.reset();
  EXPECT_EQ(log.count(), 0);
  EXPECT_TRUE(log.counted_messages().empty());
}

TEST(VulkanContext, MissingValidationLayerSaysWhatToInstall) {
  // VK_LAYER_PATH replaces the loader's explicit-layer search folders: an empty one hides the
  // installed validation layer.
  std::string empty = (std::filesystem::temp_directory_path() / "coif-no-layers-XXXXXX").string();
  ASSERT_NE(mkdtemp(empty.data()), nullptr);
  auto ctx = [&] {
    ScopedEnv layers("VK_LAYER_PATH", empty);
    ContextOptions options;
    options.validation = true;
    return create_vulkan_context(options);
  }();
  std::filesystem::remove_all(empty);
  ASSERT_FALSE(ctx);
  EXPECT_TRUE(contains(ctx.error().message, "install vulkan-validationlayers")) << ctx.error().message;
  EXPECT_TRUE(contains(ctx.error().message, "VK_LAYER_KHRONOS_validation"));
}

TEST(VulkanContext, EnvironmentTurnsValidationOn) {
  ScopedEnv on("COIF_VK_VALIDATION", "1");
  auto ctx = create_vulkan_context({});
  ASSERT_TRUE(ctx) << ctx.error().message;
  EXPECT_TRUE(ctx->validation_enabled);
  EXPECT_NE(ctx->messenger, VK_NULL_HANDLE);
}

TEST(VulkanContext, NoDriverNamesVkIcdFilenames) {
  ScopedEnv icd("VK_ICD_FILENAMES", "/nonexistent/coif_icd.json");
  auto ctx = create_vulkan_context({});
  ASSERT_FALSE(ctx);
  EXPECT_EQ(ctx.error().kind, ErrorKind::Internal);
  EXPECT_TRUE(contains(ctx.error().message, "VK_ICD_FILENAMES")) << ctx.error().message;
  EXPECT_TRUE(contains(ctx.error().message, "lvp_icd.x86_64.json")) << ctx.error().message;
  EXPECT_TRUE(contains(ctx.error().message, "/nonexistent/coif_icd.json")) << ctx.error().message;
}

TEST(VulkanContext, DeviceNameSelectsOrListsTheDevices) {
  {
    ContextOptions options;
    options.device_name = "LLVMpipe";  // case does not matter
    auto ctx = create_vulkan_context(options);
    ASSERT_TRUE(ctx) << ctx.error().message;
    EXPECT_TRUE(contains(std::string(ctx->device_name()), "llvmpipe"));
  }
  {
    ScopedEnv device("COIF_VK_DEVICE", "no-such-gpu");
    auto ctx = create_vulkan_context({});
    ASSERT_FALSE(ctx);
    EXPECT_TRUE(contains(ctx.error().message, "COIF_VK_DEVICE")) << ctx.error().message;
    EXPECT_TRUE(contains(ctx.error().message, "no-such-gpu")) << ctx.error().message;
    EXPECT_TRUE(contains(ctx.error().message, "llvmpipe")) << ctx.error().message;
  }
}

TEST(VulkanContext, RequiredFeaturesAreCheckedByName) {
  VkPhysicalDeviceFeatures want{};
  want.sparseBinding = VK_TRUE;           // lavapipe 22.3 lacks sparse resources
  want.fragmentStoresAndAtomics = VK_TRUE;  // and has this (the PPLL needs it)
  VkPhysicalDeviceFeatures have{};
  have.fragmentStoresAndAtomics = VK_TRUE;
  auto missing = missing_features(want, have);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], "sparseBinding");
  want.inheritedQueries = VK_TRUE;  // the last member: the name table must reach it
  EXPECT_EQ(missing_features(want, have).back(), "inheritedQueries");

  ContextOptions options;
  options.required_features.fragmentStoresAndAtomics = VK_TRUE;
  auto ok = create_vulkan_context(options);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_TRUE(ok->enabled_features.fragmentStoresAndAtomics);

  options.required_features.sparseBinding = VK_TRUE;
  auto lacking = create_vulkan_context(options);
  ASSERT_FALSE(lacking);
  EXPECT_TRUE(contains(lacking.error().message, "sparseBinding")) << lacking.error().message;
}

}  // namespace
}  // namespace coif::render
