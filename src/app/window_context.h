#pragma once
// The app's window and its Vulkan presentation: a GLFW window, an instance with the surface
// extensions GLFW asks for (and the Khronos validation layer when asked), a device with a queue
// that draws and presents, and a swapchain recreated on resize. Minimised windows (a zero-size
// framebuffer) skip frames.
//
// One frame, in one command buffer:
//   1. the swapchain image is cleared and each view's pixels (already shaded offscreen by the
//      hair renderer or composed on the CPU) are copied into its rectangle from a staging
//      buffer (transfer);
//   2. one render pass that loads those pixels draws the UI (Dear ImGui) on top;
//   3. optionally a rectangle of the finished image is copied back (PNG export of a view,
//      with its overlays; and the end-to-end test's screenshots).
// The swapchain format is UNORM (B8G8R8A8 or R8G8B8A8): view pixels arrive sRGB-encoded and
// ImGui's colours are sRGB values, so neither may be encoded again.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"
#include "coif/render/vulkan_context.h"

struct GLFWwindow;

namespace coif::app {

struct WindowOptions {
  int width = 1600;   ///< screen coordinates
  int height = 900;
  std::string title = "Coif";
  bool validation = false;  ///< VK_LAYER_KHRONOS_validation with a counting messenger
  std::shared_ptr<render::ValidationLog> validation_log;  ///< created when null
};

/// Pixels for one view rectangle of the framebuffer, rows top to bottom, RGBA8 sRGB.
struct ViewPixels {
  int x = 0, y = 0;            ///< framebuffer pixels, top-left
  int width = 0, height = 0;
  std::span<const std::uint8_t> rgba;  ///< width*height*4
};

/// A rectangle of the presented frame, read back after the UI was drawn (RGBA8, top to bottom).
struct Readback {
  int x = 0, y = 0, width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

class WindowContext {
 public:
  /// Opens the window and sets up Vulkan. Errors name what is missing: no display (DISPLAY /
  /// WAYLAND_DISPLAY unset), no Vulkan driver, no device that can present to the window.
  static Result<std::unique_ptr<WindowContext>> create(const WindowOptions& options);
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  GLFWwindow* window() const { return window_; }
  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  VkRenderPass render_pass() const { return render_pass_; }
  std::uint32_t image_count() const { return std::uint32_t(images_.size()); }
  std::uint32_t min_image_count() const { return min_image_count_; }
  VkExtent2D extent() const { return extent_; }
  const std::string& device_name() const { return device_name_; }
  const std::shared_ptr<render::ValidationLog>& validation_log() const { return log_; }
  /// Raised whenever the swapchain was recreated (the UI backend must be told the new count).
  std::uint64_t swapchain_generation() const { return generation_; }

  /// Draws one frame: the views' pixels, then `record_ui` inside the render pass, then the
  /// readback of `readback`'s rectangle when given (filled in place). Returns false without
  /// drawing when the window is minimised or the swapchain had to be recreated first (the
  /// caller just draws the next frame).
  Result<bool> draw_frame(std::span<const ViewPixels> views,
                          const std::function<void(VkCommandBuffer)>& record_ui,
                          Readback* readback = nullptr);

  /// Runs `record` in a one-time command buffer and waits for it (font upload).
  Status submit_now(const std::function<void(VkCommandBuffer)>& record);

  /// Waits until the device is idle (before destroying what the frames use).
  void wait_idle() const;

 private:
  WindowContext() = default;
  Status create_swapchain();
  void destroy_swapchain();

  GLFWwindow* window_ = nullptr;
  std::shared_ptr<render::ValidationLog> log_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_{};
  std::string device_name_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;

  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  bool bgra_ = true;  ///< swapchain is B8G8R8A8: view pixels are swizzled into the staging buffer
  VkExtent2D extent_{0, 0};
  std::uint32_t min_image_count_ = 2;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> rendered_;  ///< one per swapchain image (present waits on it)
  std::uint64_t generation_ = 0;

  struct HostBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
  };
  Status ensure(HostBuffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage);
  void release(HostBuffer& b);
  HostBuffer staging_, readback_;
};

}  // namespace coif::app
