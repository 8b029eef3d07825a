#include "ui_backend.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "coif/core/log.h"
#include "window_context.h"

namespace coif::app {
namespace {

void check_vk(VkResult r) {
  if (r != VK_SUCCESS) log::error("Dear ImGui's Vulkan backend: {}", render::to_string(r));
}

}  // namespace

Result<std::unique_ptr<UiBackend>> UiBackend::create(WindowContext& window, float ui_scale) {
  std::unique_ptr<UiBackend> ui(new UiBackend(window));
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // layout is the app's, not a file in the working directory
  io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.ScaleAllSizes(ui_scale);
  ImFontConfig font;
  font.SizePixels = 13.0f * ui_scale;
  io.Fonts->AddFontDefault(&font);

  // Descriptor sets: the backend needs one for the font; a few spare.
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
  VkDescriptorPoolCreateInfo dpi{};
  dpi.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  dpi.maxSets = 16;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = sizes;
  if (VkResult r = vkCreateDescriptorPool(window.device(), &dpi, nullptr, &ui->pool_); r != VK_SUCCESS) {
    return render::vulkan_error("vkCreateDescriptorPool (UI)", r);
  }
  ui->glfw_ready_ = ImGui_ImplGlfw_InitForVulkan(window.window(), true);
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = window.instance();
  info.PhysicalDevice = window.physical_device();
  info.Device = window.device();
  info.QueueFamily = window.queue_family();
  info.Queue = window.queue();
  info.DescriptorPool = ui->pool_;
  info.MinImageCount = window.min_image_count();
  info.ImageCount = window.image_count();
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_vk;
  ui->vulkan_ready_ = ImGui_ImplVulkan_Init(&info, window.render_pass());
  if (!ui->glfw_ready_ || !ui->vulkan_ready_) {
    return internal_error("Dear ImGui's GLFW or Vulkan backend failed to start");
  }
  ui->generation_ = window.swapchain_generation();
  Status fonts = window.submit_now([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  if (!fonts) {
    return fonts.error();
  }
  return ui;
}

UiBackend::~UiBackend() {
  window_.wait_idle();
  if (vulkan_ready_) ImGui_ImplVulkan_Shutdown();
  if (glfw_ready_) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  if (pool_) vkDestroyDescriptorPool(window_.device(), pool_, nullptr);
}

void UiBackend::new_frame() {
  if (window_.swapchain_generation() != generation_) {
    ImGui_ImplVulkan_SetMinImageCount(window_.min_image_count());
    generation_ = window_.swapchain_generation();
  }
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void UiBackend::end_frame() { ImGui::Render(); }

void UiBackend::record(VkCommandBuffer cmd) {
  ImDrawData* data = ImGui::GetDrawData();
  if (data) ImGui_ImplVulkan_RenderDrawData(data, cmd);
}

}  // namespace coif::app
