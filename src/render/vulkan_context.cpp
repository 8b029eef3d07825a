#include "coif/render/vulkan_context.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "coif/core/log.h"

namespace coif::render {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kLavapipeIcd = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";

// Member names of VkPhysicalDeviceFeatures in declaration order (Vulkan 1.3.239 header); the
// struct is nothing but VkBool32s, so it can be walked as an array.
constexpr std::array<std::string_view, 55> kFeatureNames = {
    "robustBufferAccess", "fullDrawIndexUint32", "imageCubeArray", "independentBlend",
    "geometryShader", "tessellationShader", "sampleRateShading", "dualSrcBlend", "logicOp",
    "multiDrawIndirect", "drawIndirectFirstInstance", "depthClamp", "depthBiasClamp",
    "fillModeNonSolid", "depthBounds", "wideLines", "largePoints", "alphaToOne", "multiViewport",
    "samplerAnisotropy", "textureCompressionETC2", "textureCompressionASTC_LDR",
    "textureCompressionBC", "occlusionQueryPrecise", "pipelineStatisticsQuery",
    "vertexPipelineStoresAndAtomics", "fragmentStoresAndAtomics",
    "shaderTessellationAndGeometryPointSize", "shaderImageGatherExtended",
    "shaderStorageImageExtendedFormats", "shaderStorageImageMultisample",
    "shaderStorageImageReadWithoutFormat", "shaderStorageImageWriteWithoutFormat",
    "shaderUniformBufferArrayDynamicIndexing", "shaderSampledImageArrayDynamicIndexing",
    "shaderStorageBufferArrayDynamicIndexing", "shaderStorageImageArrayDynamicIndexing",
    "shaderClipDistance", "shaderCullDistance", "shaderFloat64", "shaderInt64", "shaderInt16",
    "shaderResourceResidency", "shaderResourceMinLod", "sparseBinding", "sparseResidencyBuffer",
    "sparseResidencyImage2D", "sparseResidencyImage3D", "sparseResidency2Samples",
    "sparseResidency4Samples", "sparseResidency8Samples", "sparseResidency16Samples",
    "sparseResidencyAliased", "variableMultisampleRate", "inheritedQueries"};
static_assert(sizeof(VkPhysicalDeviceFeatures) == kFeatureNames.size() * sizeof(VkBool32),
              "VkPhysicalDeviceFeatures changed: update kFeatureNames");

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string icd_env_description() {
  const char* v = std::getenv("VK_ICD_FILENAMES");
  return v ? fmt::format("VK_ICD_FILENAMES is now \"{}\"", v) : "VK_ICD_FILENAMES is not set";
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

VKAPI_ATTR VkBool32 VKAPI_CALL debug_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user_data) {
  auto* log = static_cast<ValidationLog*>(user_data);
  log->record(severity, type, data->pMessageIdName ? data->pMessageIdName : "",
              data->pMessage ? data->pMessage : "");
  return VK_FALSE;  // never abort the call: the spec reserves VK_TRUE for layer testing
}

bool has_extension(const std::vector<VkExtensionProperties>& exts, const char* name) {
  return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

Result<std::vector<VkExtensionProperties>> instance_extensions(const char* layer) {
  std::uint32_t n = 0;
  VkResult r = vkEnumerateInstanceExtensionProperties(layer, &n, nullptr);
  if (r != VK_SUCCESS) return vulkan_error("vkEnumerateInstanceExtensionProperties", r);
  std::vector<VkExtensionProperties> exts(n);
  r = vkEnumerateInstanceExtensionProperties(layer, &n, exts.data());
  if (r != VK_SUCCESS && r != VK_INCOMPLETE)
    return vulkan_error("vkEnumerateInstanceExtensionProperties", r);
  exts.resize(n);
  return exts;
}

Error no_driver_error(std::string_view what) {
  return internal_error(fmt::format(
      "no Vulkan driver found ({}). Install one (Debian: mesa-vulkan-drivers provides the "
      "lavapipe CPU driver) and, if the loader still finds none, point VK_ICD_FILENAMES at its "
      "manifest, e.g. VK_ICD_FILENAMES={}; {}.",
      what, kLavapipeIcd, icd_env_description()));
}

Error missing_layer_error() {
  return internal_error(fmt::format(
      "Vulkan validation was requested (ContextOptions::validation or COIF_VK_VALIDATION=1) but "
      "the loader finds no {} layer: install vulkan-validationlayers (Debian package), check "
      "VK_LAYER_PATH if it is set, or turn validation off (unset COIF_VK_VALIDATION).",
      kValidationLayer));
}

bool layer_present(const char* name) {
  std::uint32_t n = 0;
  if (vkEnumerateInstanceLayerProperties(&n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(n);
  if (vkEnumerateInstanceLayerProperties(&n, layers.data()) < 0) return false;
  layers.resize(n);
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

struct Candidate {
  VkPhysicalDevice device = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  std::uint32_t queue_family = 0;
  bool graphics = false;
  std::uint32_t timestamp_bits = 0;
  std::string rejected;  ///< why it cannot be used; empty when usable
};

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

Candidate examine(VkPhysicalDevice device, const VkPhysicalDeviceFeatures& required) {
  Candidate c;
  c.device = device;
  vkGetPhysicalDeviceProperties(device, &c.properties);
  if (c.properties.apiVersion < VK_API_VERSION_1_2) {
    c.rejected = fmt::format("supports only Vulkan {}.{}, Coif needs 1.2",
                             VK_API_VERSION_MAJOR(c.properties.apiVersion),
                             VK_API_VERSION_MINOR(c.properties.apiVersion));
    return c;
  }
  std::uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &n, families.data());
  // A family that does both is preferred: the renderer records compute (resolve) and graphics
  // (ribbons) into the same command buffers, and one queue needs no ownership transfers.
  int best = -1;
  for (std::uint32_t i = 0; i < n; ++i) {
    const VkQueueFlags f = families[i].queueFlags;
    if (!(f & VK_QUEUE_COMPUTE_BIT) || families[i].queueCount == 0) continue;
    const bool graphics = f & VK_QUEUE_GRAPHICS_BIT;
    if (best < 0 || (graphics && !c.graphics)) {
      best = static_cast<int>(i);
      c.graphics = graphics;
      c.timestamp_bits = families[i].timestampValidBits;
    }
  }
  if (best < 0) {
    c.rejected = "has no queue family with compute";
    return c;
  }
  c.queue_family = static_cast<std::uint32_t>(best);
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(device, &supported);
  const auto missing = missing_features(required, supported);
  if (!missing.empty()) c.rejected = fmt::format("lacks {}", fmt::join(missing, ", "));
  return c;
}

}  // namespace

VkDebugUtilsMessengerCreateInfoEXT validation_messenger_info(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  // INFO is asked for so it reaches log::debug; VERBOSE is too noisy to be worth formatting.
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = debug_callback;
  info.pUserData = log;
  return info;
}


std::string to_string(VkResult result) {
  switch (result) {
#define COIF_VK_CASE(x) case x: return #x;
    COIF_VK_CASE(VK_SUCCESS)
    COIF_VK_CASE(VK_NOT_READY)
    COIF_VK_CASE(VK_TIMEOUT)
    COIF_VK_CASE(VK_EVENT_SET)
    COIF_VK_CASE(VK_EVENT_RESET)
    COIF_VK_CASE(VK_INCOMPLETE)
    COIF_VK_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    COIF_VK_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    COIF_VK_CASE(VK_ERROR_INITIALIZATION_FAILED)
    COIF_VK_CASE(VK_ERROR_DEVICE_LOST)
    COIF_VK_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    COIF_VK_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    COIF_VK_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    COIF_VK_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    COIF_VK_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    COIF_VK_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    COIF_VK_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    COIF_VK_CASE(VK_ERROR_FRAGMENTED_POOL)
    COIF_VK_CASE(VK_ERROR_UNKNOWN)
    COIF_VK_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    COIF_VK_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    COIF_VK_CASE(VK_ERROR_FRAGMENTATION)
    COIF_VK_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    COIF_VK_CASE(VK_ERROR_SURFACE_LOST_KHR)
    COIF_VK_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    COIF_VK_CASE(VK_SUBOPTIMAL_KHR)
    COIF_VK_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    COIF_VK_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef COIF_VK_CASE
    default: return fmt::format("VkResult({})", static_cast<int>(result));
  }
}

Error vulkan_error(std::string_view what, VkResult result) {
  return internal_error(fmt::format("{} failed: {}", what, to_string(result)));
}

std::string_view to_string(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

std::vector<std::string_view> missing_features(const VkPhysicalDeviceFeatures& features,
                                               const VkPhysicalDeviceFeatures& supported) {
  VkBool32 want[kFeatureNames.size()];
  VkBool32 have[kFeatureNames.size()];
  std::memcpy(want, &features, sizeof want);
  std::memcpy(have, &supported, sizeof have);
  std::vector<std::string_view> missing;
  for (std::size_t i = 0; i < kFeatureNames.size(); ++i)
    if (want[i] && !have[i]) missing.push_back(kFeatureNames[i]);
  return missing;
}

// --- ValidationLog -------------------------------------------------------------------------

void ValidationLog::record(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                           VkDebugUtilsMessageTypeFlagsEXT type, std::string_view message_id,
                           std::string_view message) {
  seen_.fetch_add(1);
  const bool is_error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  const bool is_warning = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
  const bool is_validation = type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  const char* kind = is_validation                                          ? "validation"
                     : (type & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) ? "performance"
                                                                            : "general";
  const bool counted = is_error || (is_warning && is_validation);
  if (counted) {
    (is_error ? errors_ : warnings_).fetch_add(1);
    std::lock_guard lock(mutex_);
    if (kept_.size() < 64)
      kept_.push_back(fmt::format("[{} {}] {}: {}", kind, is_error ? "error" : "warning",
                                  message_id, message));
  }
  if (is_error)
    log::error("vulkan {}: {}", kind, message);
  else if (is_warning)
    log::warning("vulkan {}: {}", kind, message);
  else
    log::debug("vulkan {}: {}", kind, message);
}

std::vector<std::string> ValidationLog::counted_messages() const {
  std::lock_guard lock(mutex_);
  return kept_;
}

void ValidationLog::reset() {
  std::lock_guard lock(mutex_);
  warnings_ = 0;
  errors_ = 0;
  seen_ = 0;
  kept_.clear();
}

// --- VulkanContext -------------------------------------------------------------------------

VulkanContext::~VulkanContext() { destroy(); }

VulkanContext::VulkanContext(VulkanContext&& other) noexcept { *this = std::move(other); }

VulkanContext& VulkanContext::operator=(VulkanContext&& other) noexcept {
  if (this == &other) return *this;
  destroy();
  instance = std::exchange(other.instance, VK_NULL_HANDLE);
  messenger = std::exchange(other.messenger, VK_NULL_HANDLE);
  physical_device = std::exchange(other.physical_device, VK_NULL_HANDLE);
  device = std::exchange(other.device, VK_NULL_HANDLE);
  queue = std::exchange(other.queue, VK_NULL_HANDLE);
  command_pool = std::exchange(other.command_pool, VK_NULL_HANDLE);
  queue_family = other.queue_family;
  queue_has_graphics = other.queue_has_graphics;
  instance_version = other.instance_version;
  api_version = other.api_version;
  properties = other.properties;
  memory_properties = other.memory_properties;
  enabled_features = other.enabled_features;
  timestamp_valid_bits = other.timestamp_valid_bits;
  validation_enabled = other.validation_enabled;
  validation_log = std::move(other.validation_log);
  destroy_messenger_ = std::exchange(other.destroy_messenger_, nullptr);
  return *this;
}

void VulkanContext::destroy() {
  // Reverse order of creation. The messenger lives until after vkDestroyDevice so leaked
  // device objects are reported; the instance's own messenger (chained into
  // VkInstanceCreateInfo) reports what vkDestroyInstance finds, and validation_log is still
  // alive then because it is released only after this body.
  if (device != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device);
    if (command_pool != VK_NULL_HANDLE) vkDestroyCommandPool(device, command_pool, nullptr);
    vkDestroyDevice(device, nullptr);
  }
  command_pool = VK_NULL_HANDLE;
  device = VK_NULL_HANDLE;
  queue = VK_NULL_HANDLE;
  if (messenger != VK_NULL_HANDLE && destroy_messenger_)
    destroy_messenger_(instance, messenger, nullptr);
  messenger = VK_NULL_HANDLE;
  if (instance != VK_NULL_HANDLE) vkDestroyInstance(instance, nullptr);
  instance = VK_NULL_HANDLE;
  physical_device = VK_NULL_HANDLE;
}

Result<VulkanContext> create_vulkan_context(const ContextOptions& options) {
  VulkanContext ctx;
  ctx.validation_log = options.validation_log ? options.validation_log
                                              : std::make_shared<ValidationLog>();
  ctx.validation_enabled = options.validation || env_or_empty("COIF_VK_VALIDATION") == "1";

  // vkEnumerateInstanceVersion is a loader entry point of 1.1; a 1.0 loader cannot run Coif.
  if (vkEnumerateInstanceVersion(&ctx.instance_version) != VK_SUCCESS ||
      ctx.instance_version < VK_API_VERSION_1_2)
    return internal_error(fmt::format(
        "the Vulkan loader offers version {}.{}, Coif needs 1.2 or newer: install libvulkan1 "
        "from Debian 12 or newer",
        VK_API_VERSION_MAJOR(ctx.instance_version), VK_API_VERSION_MINOR(ctx.instance_version)));

  auto exts = instance_extensions(nullptr);
  if (!exts) return exts.error();
  std::vector<const char*> enabled_exts;
  std::vector<const char*> layers;
  VkInstanceCreateFlags flags = 0;
  // Portability enumeration lists non-conformant (MoltenVK-style) drivers; enable it only where
  // the loader has it, as older loaders fail instance creation on unknown extensions.
  if (has_extension(*exts, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    enabled_exts.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }

  VkDebugUtilsMessengerCreateInfoEXT debug_info = validation_messenger_info(ctx.validation_log.get());
  VkValidationFeatureEnableEXT sync_feature =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT validation_features{};
  validation_features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  validation_features.enabledValidationFeatureCount = 1;
  validation_features.pEnabledValidationFeatures = &sync_feature;
  const void* next = nullptr;

  if (ctx.validation_enabled) {
    if (!layer_present(kValidationLayer)) return missing_layer_error();
    layers.push_back(kValidationLayer);
    auto layer_exts = instance_extensions(kValidationLayer);
    if (!layer_exts) return layer_exts.error();
    if (!has_extension(*exts, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) &&
        !has_extension(*layer_exts, VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
      return internal_error(
          "neither the Vulkan loader nor the validation layer offers VK_EXT_debug_utils, so "
          "validation messages cannot be received: update vulkan-validationlayers");
    enabled_exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    // Chained into the instance so vkCreateInstance/vkDestroyInstance are validated too.
    next = &debug_info;
    if (options.synchronization_validation) {
      if (!has_extension(*layer_exts, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
        return internal_error(
            "synchronization validation was requested but the validation layer lacks "
            "VK_EXT_validation_features: update vulkan-validationlayers");
      enabled_exts.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
      debug_info.pNext = &validation_features;
    }
  }

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = options.application_name.c_str();
  app.pEngineName = "coif";
  app.apiVersion = ctx.api_version;
  VkInstanceCreateInfo ici{};
  ici.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  ici.pNext = next;
  ici.flags = flags;
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = static_cast<std::uint32_t>(enabled_exts.size());
  ici.ppEnabledExtensionNames = enabled_exts.data();
  VkResult r = vkCreateInstance(&ici, nullptr, &ctx.instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER) return no_driver_error("vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER");
  if (r == VK_ERROR_LAYER_NOT_PRESENT) return missing_layer_error();
  if (r != VK_SUCCESS) return vulkan_error("vkCreateInstance", r);

  if (ctx.validation_enabled) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx.instance, "vkCreateDebugUtilsMessengerEXT"));
    ctx.destroy_messenger_ = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (!create || !ctx.destroy_messenger_)
      return internal_error("VK_EXT_debug_utils is enabled but vkCreateDebugUtilsMessengerEXT "
                            "is missing: the validation layer install is broken");
    debug_info.pNext = nullptr;
    r = create(ctx.instance, &debug_info, nullptr, &ctx.messenger);
    if (r != VK_SUCCESS) return vulkan_error("vkCreateDebugUtilsMessengerEXT", r);
  }

  // --- physical device ---
  std::uint32_t n = 0;
  r = vkEnumeratePhysicalDevices(ctx.instance, &n, nullptr);
  if (r != VK_SUCCESS) return vulkan_error("vkEnumeratePhysicalDevices", r);
  if (n == 0) return no_driver_error("vkEnumeratePhysicalDevices lists no device");
  std::vector<VkPhysicalDevice> devices(n);
  r = vkEnumeratePhysicalDevices(ctx.instance, &n, devices.data());
  if (r != VK_SUCCESS && r != VK_INCOMPLETE) return vulkan_error("vkEnumeratePhysicalDevices", r);
  devices.resize(n);

  std::string wanted = options.device_name;
  const char* wanted_from = "ContextOptions::device_name";
  if (wanted.empty()) {
    wanted = env_or_empty("COIF_VK_DEVICE");
    wanted_from = "COIF_VK_DEVICE";
  }
  const std::string wanted_lower = lower(wanted);

  std::vector<Candidate> candidates;
  for (VkPhysicalDevice d : devices) {
    Candidate c = examine(d, options.required_features);
    if (c.rejected.empty() && !wanted.empty() &&
        lower(c.properties.deviceName).find(wanted_lower) == std::string::npos)
      c.rejected = fmt::format("does not match {}=\"{}\"", wanted_from, wanted);
    candidates.push_back(std::move(c));
  }
  const Candidate* chosen = nullptr;
  for (const Candidate& c : candidates) {
    if (!c.rejected.empty()) continue;
    if (!chosen || type_rank(c.properties.deviceType) > type_rank(chosen->properties.deviceType))
      chosen = &c;
  }
  if (!chosen) {
    std::string list;
    for (const Candidate& c : candidates)
      list += fmt::format("\n  {} ({}): {}", c.properties.deviceName,
                          to_string(c.properties.deviceType), c.rejected);
    return internal_error(fmt::format(
        "no usable Vulkan device among the {} found (Coif needs Vulkan 1.2 and a compute queue{}):{}"
        "\nChoose another with COIF_VK_DEVICE=<part of the name>, or unset it.",
        candidates.size(), wanted.empty() ? "" : ", and a name match", list));
  }
  ctx.physical_device = chosen->device;
  ctx.properties = chosen->properties;
  ctx.queue_family = chosen->queue_family;
  ctx.queue_has_graphics = chosen->graphics;
  ctx.timestamp_valid_bits = chosen->timestamp_bits;
  vkGetPhysicalDeviceMemoryProperties(ctx.physical_device, &ctx.memory_properties);

  // --- logical device ---
  std::uint32_t dn = 0;
  vkEnumerateDeviceExtensionProperties(ctx.physical_device, nullptr, &dn, nullptr);
  std::vector<VkExtensionProperties> device_exts(dn);
  vkEnumerateDeviceExtensionProperties(ctx.physical_device, nullptr, &dn, device_exts.data());
  device_exts.resize(dn);
  std::vector<const char*> enabled_device_exts;
  // The spec requires enabling VK_KHR_portability_subset wherever a device offers it.
  if (has_extension(device_exts, "VK_KHR_portability_subset"))
    enabled_device_exts.push_back("VK_KHR_portability_subset");

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{};
  qci.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  qci.queueFamilyIndex = ctx.queue_family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  ctx.enabled_features = options.required_features;
  VkDeviceCreateInfo dci{};
  dci.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = static_cast<std::uint32_t>(enabled_device_exts.size());
  dci.ppEnabledExtensionNames = enabled_device_exts.data();
  dci.pEnabledFeatures = &ctx.enabled_features;
  r = vkCreateDevice(ctx.physical_device, &dci, nullptr, &ctx.device);
  if (r != VK_SUCCESS)
    return vulkan_error(fmt::format("vkCreateDevice on {}", ctx.properties.deviceName), r);
  vkGetDeviceQueue(ctx.device, ctx.queue_family, 0, &ctx.queue);

  VkCommandPoolCreateInfo pci{};
  pci.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx.queue_family;
  r = vkCreateCommandPool(ctx.device, &pci, nullptr, &ctx.command_pool);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateCommandPool", r);

  log::info("vulkan: {} ({}), Vulkan {}.{}.{}{}", ctx.properties.deviceName,
            to_string(ctx.properties.deviceType), VK_API_VERSION_MAJOR(ctx.properties.apiVersion),
            VK_API_VERSION_MINOR(ctx.properties.apiVersion),
            VK_API_VERSION_PATCH(ctx.properties.apiVersion),
            ctx.validation_enabled ? ", validation on" : "");
  return ctx;
}

}  // namespace coif::render
