#include "coif/render/vulkan_info.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>
#include <vulkan/vulkan.h>

#include "coif/render/vulkan_context.h"

namespace coif::render {

Result<VulkanInfo> list_vulkan_devices() {
  VulkanInfo info;
  if (vkEnumerateInstanceVersion(&info.instance_version) != VK_SUCCESS)
    info.instance_version = VK_API_VERSION_1_0;

  std::uint32_t n = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateInstanceExtensionProperties(nullptr, &n, exts.data());
  exts.resize(n);
  const bool portability = std::any_of(exts.begin(), exts.end(), [](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME) == 0;
  });
  const char* portability_name = VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME;

  // No layers: the listing must work where the validation layer is not installed. Ask for the
  // highest version the loader has (at most 1.3) so vkGetPhysicalDeviceProperties2 is core.
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "coif info";
  app.apiVersion = std::min<std::uint32_t>(info.instance_version, VK_API_VERSION_1_3);
  VkInstanceCreateInfo ici{};
  ici.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  ici.pApplicationInfo = &app;
  if (portability) {
    ici.flags = VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
    ici.enabledExtensionCount = 1;
    ici.ppEnabledExtensionNames = &portability_name;
  }
  VkInstance instance = VK_NULL_HANDLE;
  VkResult r = vkCreateInstance(&ici, nullptr, &instance);
  const char* icd = std::getenv("VK_ICD_FILENAMES");
  const std::string icd_now = icd ? fmt::format("VK_ICD_FILENAMES is now \"{}\"", icd)
                                  : std::string("VK_ICD_FILENAMES is not set");
  auto no_driver = [&](std::string_view what) {
    return internal_error(fmt::format(
        "no Vulkan driver found ({}): install one (Debian: mesa-vulkan-drivers has the lavapipe "
        "CPU driver) or point VK_ICD_FILENAMES at its manifest, e.g. "
        "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json; {}",
        what, icd_now));
  };
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER) return no_driver("vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER");
  if (r != VK_SUCCESS) return vulkan_error("vkCreateInstance", r);
  // The instance is destroyed on every path below.
  struct DestroyOnExit {
    VkInstance instance;
    ~DestroyOnExit() { vkDestroyInstance(instance, nullptr); }
  } guard{instance};

  n = 0;
  r = vkEnumeratePhysicalDevices(instance, &n, nullptr);
  if (r != VK_SUCCESS) return vulkan_error("vkEnumeratePhysicalDevices", r);
  if (n == 0) return no_driver("vkEnumeratePhysicalDevices lists no device");
  std::vector<VkPhysicalDevice> devices(n);
  r = vkEnumeratePhysicalDevices(instance, &n, devices.data());
  if (r != VK_SUCCESS && r != VK_INCOMPLETE) return vulkan_error("vkEnumeratePhysicalDevices", r);
  devices.resize(n);

  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    VulkanDeviceInfo dev;
    dev.name = p.deviceName;
    dev.type = std::string(to_string(p.deviceType));
    dev.api_version = p.apiVersion;
    // VkPhysicalDeviceDriverProperties is core in 1.2; older devices may have it as
    // VK_KHR_driver_properties. Without either, the driver stays empty rather than guessed.
    bool has_driver_props = p.apiVersion >= VK_API_VERSION_1_2;
    if (!has_driver_props) {
      std::uint32_t dn = 0;
      vkEnumerateDeviceExtensionProperties(d, nullptr, &dn, nullptr);
      std::vector<VkExtensionProperties> dexts(dn);
      vkEnumerateDeviceExtensionProperties(d, nullptr, &dn, dexts.data());
      dexts.resize(dn);
      has_driver_props = std::any_of(dexts.begin(), dexts.end(), [](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME) == 0;
      });
    }
    if (has_driver_props && info.instance_version >= VK_API_VERSION_1_1) {
      VkPhysicalDeviceDriverProperties driver{};
      driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
      VkPhysicalDeviceProperties2 p2{};
      p2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
      p2.pNext = &driver;
      vkGetPhysicalDeviceProperties2(d, &p2);
      dev.driver = driver.driverInfo[0] != '\0'
                       ? fmt::format("{} ({})", driver.driverName, driver.driverInfo)
                       : std::string(driver.driverName);
    }
    info.devices.push_back(std::move(dev));
  }
  return info;
}

}  // namespace coif::render
