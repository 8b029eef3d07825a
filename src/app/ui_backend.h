#pragma once
// Dear ImGui on the app's window: the GLFW platform backend (input, cursor, clipboard, HiDPI
// framebuffer scale) and the Vulkan renderer backend drawing inside the window's render pass.
// The panel, menus and overlays are plain ImGui calls between new_frame() and render().
#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"

namespace coif::app {

class WindowContext;

class UiBackend {
 public:
  /// Creates the ImGui context and both backends, uploads the font atlas. `ui_scale` scales
  /// fonts and sizes (the monitor's content scale on HiDPI screens).
  static Result<std::unique_ptr<UiBackend>> create(WindowContext& window, float ui_scale);
  ~UiBackend();
  UiBackend(const UiBackend&) = delete;
  UiBackend& operator=(const UiBackend&) = delete;

  /// Starts an ImGui frame (after glfwPollEvents).
  void new_frame();
  /// Finishes the ImGui frame; its draw data is recorded by record().
  void end_frame();
  /// Records the frame's draw data into a command buffer inside the window's render pass.
  void record(VkCommandBuffer cmd);

 private:
  explicit UiBackend(WindowContext& window) : window_(window) {}
  WindowContext& window_;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::uint64_t generation_ = 0;
  bool glfw_ready_ = false, vulkan_ready_ = false;
};

}  // namespace coif::app
