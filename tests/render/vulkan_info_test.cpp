// list_vulkan_devices() for `coif info`: finds lavapipe with its driver, and names
// VK_ICD_FILENAMES when there is no driver.
#include <string>

#include <gtest/gtest.h>

#include "coif/render/vulkan_info.h"
#include "vulkan_test_env.h"

namespace coif::render {
namespace {

TEST(VulkanInfo, ListsLavapipeWithItsDriver) {
  auto info = list_vulkan_devices();
  ASSERT_TRUE(info) << info.error().message;
  EXPECT_GE(info->instance_version, VK_API_VERSION_1_2);
  const VulkanDeviceInfo* lavapipe = nullptr;
  for (const auto& d : info->devices)
    if (d.name.find("llvmpipe") != std::string::npos) lavapipe = &d;
  ASSERT_NE(lavapipe, nullptr) << "no llvmpipe among " << info->devices.size() << " devices";
  EXPECT_EQ(lavapipe->type, "cpu");
  EXPECT_GE(lavapipe->api_version, VK_API_VERSION_1_2);
  EXPECT_NE(lavapipe->driver.find("llvmpipe"), std::string::npos) << lavapipe->driver;
  EXPECT_NE(lavapipe->driver.find("Mesa"), std::string::npos) << lavapipe->driver;
}

TEST(VulkanInfo, NoDriverNamesVkIcdFilenames) {
  testing::ScopedEnv icd("VK_ICD_FILENAMES", "/nonexistent/coif_icd.json");
  auto info = list_vulkan_devices();
  ASSERT_FALSE(info);
  EXPECT_NE(info.error().message.find("VK_ICD_FILENAMES"), std::string::npos) << info.error().message;
}

}  // namespace
}  // namespace coif::render
