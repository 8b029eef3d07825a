#pragma once
// What Vulkan this machine offers, for `coif info` and for choosing a device.
#include <cstdint>
#include <string>
#include <vector>

#include "coif/core/result.h"

namespace coif::render {

struct VulkanDeviceInfo {
  std::string name;            ///< VkPhysicalDeviceProperties::deviceName
  std::string type;            ///< "discrete", "integrated", "virtual", "cpu" or "other"
  std::uint32_t api_version;   ///< packed VK_MAKE_API_VERSION
  std::string driver;          ///< driver name and info (VK_KHR_driver_properties) when known
};

struct VulkanInfo {
  std::uint32_t instance_version = 0;
  std::vector<VulkanDeviceInfo> devices;
};

/// Creates a throwaway instance (no layers) and lists its physical devices. Fails with a
/// message naming VK_ICD_FILENAMES when the loader finds no driver.
Result<VulkanInfo> list_vulkan_devices();

}  // namespace coif::render
