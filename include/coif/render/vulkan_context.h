#pragma once
// A headless Vulkan context: instance (Vulkan 1.2 API), optional Khronos validation with a
// counting debug messenger, one physical device, one logical device with one queue that does
// compute (and graphics when the family has it), and a command pool for that queue.
// Plain structs and a free create_* function in the manner of vk-bootstrap; no window, no GLFW.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"

namespace coif::render {

/// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc.; the number for codes this table does not know.
std::string to_string(VkResult result);

/// Builds an internal_error "<what> failed: VK_ERROR_..." for a failed Vulkan call.
Error vulkan_error(std::string_view what, VkResult result);

/// Counts what the validation layer reports through VK_EXT_debug_utils. Shared (shared_ptr)
/// between the caller and the context so messages sent while the device and instance are
/// destroyed (leaked objects are reported there) are still counted after the context is gone.
///
/// What counts: messages of type VALIDATION with severity WARNING or ERROR, plus ERROR messages
/// of any type. GENERAL info/warnings (the loader's "searching for layer..." chatter, layer
/// version notices) and PERFORMANCE warnings are logged but not counted, because they say
/// nothing about the correctness of our API use and would make "zero messages" tests flaky
/// across loader and driver versions.
class ValidationLog {
 public:
  /// Called by the messenger callback (any thread).
  void record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
              std::string_view message_id, std::string_view message);

  int warnings() const { return warnings_.load(); }
  int errors() const { return errors_.load(); }
  /// warnings() + errors(): what tests assert is zero.
  int count() const { return warnings() + errors(); }
  /// Every message seen, counted or not (info included).
  int seen() const { return seen_.load(); }
  /// The first counted messages ("[error] VUID-...: text"), at most 64 kept, for test output.
  std::vector<std::string> counted_messages() const;
  /// Forgets the counts and the kept messages (e.g. after a test provoked an error on purpose).
  void reset();

 private:
  std::atomic<int> warnings_{0};
  std::atomic<int> errors_{0};
  std::atomic<int> seen_{0};
  mutable std::mutex mutex_;
  std::vector<std::string> kept_;
};

/// The debug messenger Coif installs: info, warnings and errors of every type go to `log`
/// (which must outlive the messenger), and to coif::log. For windowed contexts (the app) that
/// create their own instance.
VkDebugUtilsMessengerCreateInfoEXT validation_messenger_info(ValidationLog* log);

struct ContextOptions {
  /// Enables VK_LAYER_KHRONOS_validation and the debug messenger. The environment variable
  /// COIF_VK_VALIDATION=1 turns it on as well (and =0 does not turn it off when this is true).
  bool validation = false;
  /// With validation: also enable the layer's synchronization validation (missing barriers,
  /// hazards between commands). Slower; the tests turn it on.
  bool synchronization_validation = false;
  /// Case-insensitive substring of the device name to use (e.g. "llvmpipe"). Empty: the
  /// environment variable COIF_VK_DEVICE, and if that is unset too, the best device by type
  /// (discrete, then integrated, virtual, CPU).
  std::string device_name;
  /// Core features the device must have; they are enabled on the logical device. Devices
  /// lacking one are skipped (and named in the error when none is left).
  VkPhysicalDeviceFeatures required_features{};
  /// Where validation messages are counted; created when null. Pass your own to read the counts
  /// after the context is destroyed.
  std::shared_ptr<ValidationLog> validation_log;
  std::string application_name = "coif";
};

/// Owns the instance, messenger, device and command pool; destroys them in reverse order of
/// creation. Move-only. Every Buffer, pipeline, ... made from it must be destroyed first.
/// Not thread-safe: record and submit from one thread (the command pool and queue are shared).
struct VulkanContext {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;  ///< null without validation
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  bool queue_has_graphics = false;  ///< the queue family also supports graphics
  VkCommandPool command_pool = VK_NULL_HANDLE;  ///< for `queue`, resettable command buffers

  std::uint32_t instance_version = 0;          ///< what the loader offers (vkEnumerateInstanceVersion)
  std::uint32_t api_version = VK_API_VERSION_1_2;  ///< what the instance and device were created for
  VkPhysicalDeviceProperties properties{};      ///< of physical_device (name, limits, ...)
  VkPhysicalDeviceMemoryProperties memory_properties{};
  VkPhysicalDeviceFeatures enabled_features{};
  std::uint32_t timestamp_valid_bits = 0;       ///< of the queue family; 0: no timestamps

  bool validation_enabled = false;
  std::shared_ptr<ValidationLog> validation_log;  ///< never null

  VulkanContext() = default;
  ~VulkanContext();
  VulkanContext(VulkanContext&& other) noexcept;
  VulkanContext& operator=(VulkanContext&& other) noexcept;
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  std::string_view device_name() const { return properties.deviceName; }
  /// Waits for the device to finish everything and destroys every handle (also the destructor).
  void destroy();

 private:
  PFN_vkDestroyDebugUtilsMessengerEXT destroy_messenger_ = nullptr;
  friend Result<VulkanContext> create_vulkan_context(const ContextOptions& options);
};

/// Creates the context. Errors (ErrorKind::Internal, for the user):
///  - no Vulkan driver: names VK_ICD_FILENAMES and the lavapipe manifest;
///  - validation requested but VK_LAYER_KHRONOS_validation missing: "install vulkan-validationlayers";
///  - no device with Vulkan 1.2, a compute queue and the required features, or none matching
///    the requested name: lists the devices found.
Result<VulkanContext> create_vulkan_context(const ContextOptions& options = {});

/// Names of the VkPhysicalDeviceFeatures members set in `features` but not in `supported`.
std::vector<std::string_view> missing_features(const VkPhysicalDeviceFeatures& features,
                                               const VkPhysicalDeviceFeatures& supported);

/// "discrete", "integrated", "virtual", "cpu" or "other".
std::string_view to_string(VkPhysicalDeviceType type);

}  // namespace coif::render
