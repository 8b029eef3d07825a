#include "window_context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include "coif/core/log.h"

namespace coif::app {
namespace {

#define COIF_VK(call)                                                        \
  do {                                                                       \
    if (const VkResult r_ = (call); r_ != VK_SUCCESS)                        \
      return render::vulkan_error(#call, r_);                                \
  } while (false)

std::string glfw_error_text() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown GLFW error";
}

bool has_layer(const char* name) {
  std::uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool has_device_extension(VkPhysicalDevice device, const char* name) {
  std::uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &n, exts.data());
  return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

int device_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                   VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
  VkImageMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

}  // namespace

Result<std::unique_ptr<WindowContext>> WindowContext::create(const WindowOptions& options) {
  std::unique_ptr<WindowContext> w(new WindowContext());
  w->log_ = options.validation_log ? options.validation_log
                                   : std::make_shared<render::ValidationLog>();
  if (!glfwInit())
    return internal_error(fmt::format(
        "cannot open a window: {} (is a display available? DISPLAY or WAYLAND_DISPLAY must be "
        "set; run headless subcommands such as `coif build` and `coif render` instead)",
        glfw_error_text()));
  if (!glfwVulkanSupported())
    return internal_error(
        "GLFW finds no Vulkan loader or driver: install mesa-vulkan-drivers (lavapipe) and set "
        "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window grows with the scale
  w->window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!w->window_)
    return internal_error(fmt::format("cannot create the window: {}", glfw_error_text()));

  // Instance: what GLFW needs for the surface, plus debug utils with validation.
  std::uint32_t glfw_count = 0;
  const char** glfw_exts = glfwGetRequiredInstanceExtensions(&glfw_count);
  std::vector<const char*> exts(glfw_exts, glfw_exts + glfw_count);
  std::vector<const char*> layers;
  const bool validation = options.validation;
  if (validation) {
    if (!has_layer("VK_LAYER_KHRONOS_validation"))
      return internal_error("--validation needs VK_LAYER_KHRONOS_validation: install "
                            "vulkan-validationlayers");
    layers.push_back("VK_LAYER_KHRONOS_validation");
    exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "coif";
  app.apiVersion = VK_API_VERSION_1_2;
  VkInstanceCreateInfo ici{};
  ici.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  ici.pApplicationInfo = &app;
  ici.enabledExtensionCount = std::uint32_t(exts.size());
  ici.ppEnabledExtensionNames = exts.data();
  ici.enabledLayerCount = std::uint32_t(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  VkDebugUtilsMessengerCreateInfoEXT dbg = render::validation_messenger_info(w->log_.get());
  if (validation) ici.pNext = &dbg;  // also reports on instance creation and destruction
  COIF_VK(vkCreateInstance(&ici, nullptr, &w->instance_));
  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(w->instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create) COIF_VK(create(w->instance_, &dbg, nullptr, &w->messenger_));
  }
  COIF_VK(glfwCreateWindowSurface(w->instance_, w->window_, nullptr, &w->surface_));

  // Device: the best-ranked one with a queue family that draws and presents to this surface.
  std::uint32_t n = 0;
  vkEnumeratePhysicalDevices(w->instance_, &n, nullptr);
  std::vector<VkPhysicalDevice> devices(n);
  vkEnumeratePhysicalDevices(w->instance_, &n, devices.data());
  int best_rank = 99;
  std::string seen;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(d, &props);
    seen += fmt::format("{}{}", seen.empty() ? "" : ", ", props.deviceName);
    if (!has_device_extension(d, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) continue;
    std::uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> families(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, families.data());
    for (std::uint32_t q = 0; q < qn; ++q) {
      VkBool32 present = VK_FALSE;
      vkGetPhysicalDeviceSurfaceSupportKHR(d, q, w->surface_, &present);
      if (!present || !(families[q].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
      if (device_rank(props.deviceType) < best_rank) {
        best_rank = device_rank(props.deviceType);
        w->physical_device_ = d;
        w->queue_family_ = q;
        w->device_name_ = props.deviceName;
      }
      break;
    }
  }
  if (!w->physical_device_)
    return internal_error(fmt::format(
        "no Vulkan device can draw into the window (found: {}); with lavapipe set "
        "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json",
        seen.empty() ? "none" : seen));
  vkGetPhysicalDeviceMemoryProperties(w->physical_device_, &w->memory_);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{};
  qci.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  qci.queueFamilyIndex = w->queue_family_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  const char* dev_exts[] = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  VkDeviceCreateInfo dci{};
  dci.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = 1;
  dci.ppEnabledExtensionNames = dev_exts;
  COIF_VK(vkCreateDevice(w->physical_device_, &dci, nullptr, &w->device_));
  vkGetDeviceQueue(w->device_, w->queue_family_, 0, &w->queue_);

  VkCommandPoolCreateInfo pci{};
  pci.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = w->queue_family_;
  COIF_VK(vkCreateCommandPool(w->device_, &pci, nullptr, &w->pool_));
  VkCommandBufferAllocateInfo cai{};
  cai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  cai.commandPool = w->pool_;
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  COIF_VK(vkAllocateCommandBuffers(w->device_, &cai, &w->cmd_));
  VkFenceCreateInfo fci{};
  fci.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  COIF_VK(vkCreateFence(w->device_, &fci, nullptr, &w->fence_));
  VkSemaphoreCreateInfo sci{};
  sci.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  COIF_VK(vkCreateSemaphore(w->device_, &sci, nullptr, &w->acquired_));
  COIF_TRY(w->create_swapchain());
  log::info("window on {} ({}x{} pixels)", w->device_name_, w->extent_.width, w->extent_.height);
  return w;
}

WindowContext::~WindowContext() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    destroy_swapchain();
    if (render_pass_) vkDestroyRenderPass(device_, render_pass_, nullptr);
    release(staging_);
    release(readback_);
    if (acquired_) vkDestroySemaphore(device_, acquired_, nullptr);
    if (fence_) vkDestroyFence(device_, fence_, nullptr);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void WindowContext::wait_idle() const {
  if (device_) vkDeviceWaitIdle(device_);
}

Status WindowContext::create_swapchain() {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  VkSurfaceCapabilitiesKHR caps;
  COIF_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical_device_, surface_, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {  // the surface takes the swapchain's size
    extent.width = std::clamp(std::uint32_t(std::max(fb_w, 0)), caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(std::uint32_t(std::max(fb_h, 0)), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) {  // minimised: nothing to draw into
    extent_ = extent;
    return {};
  }
  std::uint32_t fn = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical_device_, surface_, &fn, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(fn);
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical_device_, surface_, &fn, formats.data());
  auto pick = std::find_if(formats.begin(), formats.end(), [](const VkSurfaceFormatKHR& f) {
    return f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM;
  });
  if (pick == formats.end())
    return internal_error("the window's surface offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM format");
  format_ = pick->format;
  bgra_ = format_ == VK_FORMAT_B8G8R8A8_UNORM;
  const VkImageUsageFlags need = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if ((caps.supportedUsageFlags & need) != need)
    return internal_error("the window's swapchain images cannot be copied into (no TRANSFER_DST usage)");
  VkImageUsageFlags usage = need;
  if (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

  min_image_count_ = std::max(2u, caps.minImageCount);
  std::uint32_t count = min_image_count_ + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  VkSwapchainKHR old = swapchain_;
  VkSwapchainCreateInfoKHR sci{};
  sci.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  sci.surface = surface_;
  sci.minImageCount = count;
  sci.imageFormat = format_;
  sci.imageColorSpace = pick->colorSpace;
  sci.imageExtent = extent;
  sci.imageArrayLayers = 1;
  sci.imageUsage = usage;
  sci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  sci.preTransform = caps.currentTransform;
  sci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                           ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                           : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  sci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available; no tearing
  sci.clipped = VK_TRUE;
  sci.oldSwapchain = old;
  VkSwapchainKHR fresh = VK_NULL_HANDLE;
  COIF_VK(vkCreateSwapchainKHR(device_, &sci, nullptr, &fresh));
  destroy_swapchain();  // the old one's views, framebuffers and the chain itself
  swapchain_ = fresh;
  extent_ = extent;
  ++generation_;

  std::uint32_t n = 0;
  vkGetSwapchainImagesKHR(device_, swapchain_, &n, nullptr);
  images_.resize(n);
  vkGetSwapchainImagesKHR(device_, swapchain_, &n, images_.data());

  if (!render_pass_) {
    VkAttachmentDescription color{};
    color.format = format_;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // keep the views copied in before the pass
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription sub{};
    sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    sub.colorAttachmentCount = 1;
    sub.pColorAttachments = &ref;
    VkSubpassDependency deps[2]{};
    // The copies of the views finish before the UI blends over them.
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[0].srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    // The UI's writes finish before a readback copies them.
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo rpi{};
    rpi.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    rpi.attachmentCount = 1;
    rpi.pAttachments = &color;
    rpi.subpassCount = 1;
    rpi.pSubpasses = &sub;
    rpi.dependencyCount = 2;
    rpi.pDependencies = deps;
    COIF_VK(vkCreateRenderPass(device_, &rpi, nullptr, &render_pass_));
  }
  VkSemaphoreCreateInfo semi{};
  semi.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  for (VkImage image : images_) {
    VkImageViewCreateInfo vci{};
    vci.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    vci.image = image;
    vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vci.format = format_;
    vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    COIF_VK(vkCreateImageView(device_, &vci, nullptr, &view));
    views_.push_back(view);
    VkFramebufferCreateInfo fbi{};
    fbi.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fbi.renderPass = render_pass_;
    fbi.attachmentCount = 1;
    fbi.pAttachments = &view;
    fbi.width = extent.width;
    fbi.height = extent.height;
    fbi.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    COIF_VK(vkCreateFramebuffer(device_, &fbi, nullptr, &fb));
    framebuffers_.push_back(fb);
    VkSemaphore s = VK_NULL_HANDLE;
    COIF_VK(vkCreateSemaphore(device_, &semi, nullptr, &s));
    rendered_.push_back(s);
  }
  return {};
}

void WindowContext::destroy_swapchain() {
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(device_, fb, nullptr);
  for (VkImageView v : views_) vkDestroyImageView(device_, v, nullptr);
  for (VkSemaphore s : rendered_) vkDestroySemaphore(device_, s, nullptr);
  framebuffers_.clear();
  views_.clear();
  rendered_.clear();
  images_.clear();
  if (swapchain_) vkDestroySwapchainKHR(device_, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

Status WindowContext::ensure(HostBuffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  if (b.size >= bytes && b.buffer) return {};
  release(b);
  VkBufferCreateInfo bci{};
  bci.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  bci.size = std::max<VkDeviceSize>(bytes, 4);
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  COIF_VK(vkCreateBuffer(device_, &bci, nullptr, &b.buffer));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device_, b.buffer, &req);
  const VkMemoryPropertyFlags want =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  std::uint32_t type = UINT32_MAX;
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((req.memoryTypeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) {
      type = i;
      break;
    }
  if (type == UINT32_MAX) return internal_error("no host-visible coherent memory for the window's staging buffer");
  VkMemoryAllocateInfo mai{};
  mai.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = type;
  COIF_VK(vkAllocateMemory(device_, &mai, nullptr, &b.memory));
  COIF_VK(vkBindBufferMemory(device_, b.buffer, b.memory, 0));
  COIF_VK(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  b.size = bci.size;
  return {};
}

void WindowContext::release(HostBuffer& b) {
  if (b.buffer) vkDestroyBuffer(device_, b.buffer, nullptr);
  if (b.memory) vkFreeMemory(device_, b.memory, nullptr);  // unmaps
  b = {};
}

Status WindowContext::submit_now(const std::function<void(VkCommandBuffer)>& record) {
  COIF_VK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
  COIF_VK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  COIF_VK(vkBeginCommandBuffer(cmd_, &bi));
  record(cmd_);
  COIF_VK(vkEndCommandBuffer(cmd_));
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd_;
  COIF_VK(vkResetFences(device_, 1, &fence_));
  COIF_VK(vkQueueSubmit(queue_, 1, &si, fence_));
  COIF_VK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
  return {};
}

Result<bool> WindowContext::draw_frame(std::span<const ViewPixels> views,
                                       const std::function<void(VkCommandBuffer)>& record_ui,
                                       Readback* readback) {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  if (fb_w == 0 || fb_h == 0) return false;  // minimised
  if (!swapchain_ || std::uint32_t(fb_w) != extent_.width || std::uint32_t(fb_h) != extent_.height) {
    vkDeviceWaitIdle(device_);
    COIF_TRY(create_swapchain());
    return false;
  }
  COIF_VK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));

  // The views' pixels into the staging buffer (swizzled to the swapchain's channel order).
  VkDeviceSize bytes = 0;
  for (const ViewPixels& v : views) bytes += VkDeviceSize(v.width) * VkDeviceSize(v.height) * 4;
  COIF_TRY(ensure(staging_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT));
  std::vector<VkBufferImageCopy> copies;
  VkDeviceSize at = 0;
  for (const ViewPixels& v : views) {
    // Clip to the framebuffer; the buffer keeps the whole rectangle's rows.
    const int x0 = std::max(v.x, 0), y0 = std::max(v.y, 0);
    const int x1 = std::min(v.x + v.width, int(extent_.width)), y1 = std::min(v.y + v.height, int(extent_.height));
    const std::size_t n = std::size_t(v.width) * std::size_t(v.height) * 4;
    if (v.rgba.size() < n || x1 <= x0 || y1 <= y0) continue;
    auto* dst = static_cast<std::uint8_t*>(staging_.mapped) + at;
    if (bgra_) {
      for (std::size_t i = 0; i < n; i += 4) {
        dst[i] = v.rgba[i + 2];
        dst[i + 1] = v.rgba[i + 1];
        dst[i + 2] = v.rgba[i];
        dst[i + 3] = v.rgba[i + 3];
      }
    } else {
      std::memcpy(dst, v.rgba.data(), n);
    }
    VkBufferImageCopy c{};
    c.bufferOffset = at + (VkDeviceSize(y0 - v.y) * VkDeviceSize(v.width) + VkDeviceSize(x0 - v.x)) * 4;
    c.bufferRowLength = std::uint32_t(v.width);
    c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    c.imageOffset = {x0, y0, 0};
    c.imageExtent = {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0), 1};
    copies.push_back(c);
    at += n;
  }
  if (readback) {
    readback->x = std::clamp(readback->x, 0, int(extent_.width) - 1);
    readback->y = std::clamp(readback->y, 0, int(extent_.height) - 1);
    readback->width = std::clamp(readback->width, 1, int(extent_.width) - readback->x);
    readback->height = std::clamp(readback->height, 1, int(extent_.height) - readback->y);
    COIF_TRY(ensure(readback_, VkDeviceSize(readback->width) * VkDeviceSize(readback->height) * 4,
                    VK_BUFFER_USAGE_TRANSFER_DST_BIT));
  }

  std::uint32_t index = 0;
  VkResult r = vkAcquireNextImageKHR(device_, swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    vkDeviceWaitIdle(device_);
    COIF_TRY(create_swapchain());
    return false;
  }
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) return render::vulkan_error("vkAcquireNextImageKHR", r);

  COIF_VK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  COIF_VK(vkBeginCommandBuffer(cmd_, &bi));
  VkImage image = images_[index];
  image_barrier(cmd_, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_ACCESS_TRANSFER_WRITE_BIT);
  const VkClearColorValue clear{{0.10f, 0.10f, 0.11f, 1.0f}};
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
  if (!copies.empty()) {
    // The clear and the copies write the same pixels: order them.
    VkMemoryBarrier mb{};
    mb.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    mb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1,
                         &mb, 0, nullptr, 0, nullptr);
    vkCmdCopyBufferToImage(cmd_, staging_.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           std::uint32_t(copies.size()), copies.data());
  }
  VkRenderPassBeginInfo rbi{};
  rbi.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  rbi.renderPass = render_pass_;
  rbi.framebuffer = framebuffers_[index];
  rbi.renderArea = {{0, 0}, extent_};
  vkCmdBeginRenderPass(cmd_, &rbi, VK_SUBPASS_CONTENTS_INLINE);
  record_ui(cmd_);
  vkCmdEndRenderPass(cmd_);
  if (readback) {
    image_barrier(cmd_, image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy c{};
    c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    c.imageOffset = {readback->x, readback->y, 0};
    c.imageExtent = {std::uint32_t(readback->width), std::uint32_t(readback->height), 1};
    vkCmdCopyImageToBuffer(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &c);
    image_barrier(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
    VkBufferMemoryBarrier host{};
    host.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
    host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    host.srcQueueFamilyIndex = host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    host.buffer = readback_.buffer;
    host.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                         nullptr, 1, &host, 0, nullptr);
  }
  COIF_VK(vkEndCommandBuffer(cmd_));

  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &acquired_;
  si.pWaitDstStageMask = &wait_stage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd_;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &rendered_[index];
  COIF_VK(vkResetFences(device_, 1, &fence_));
  COIF_VK(vkQueueSubmit(queue_, 1, &si, fence_));
  VkPresentInfoKHR pi{};
  pi.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &rendered_[index];
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &index;
  r = vkQueuePresentKHR(queue_, &pi);
  if (readback) {
    COIF_VK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
    const std::size_t n = std::size_t(readback->width) * std::size_t(readback->height) * 4;
    readback->rgba.resize(n);
    const auto* src = static_cast<const std::uint8_t*>(readback_.mapped);
    for (std::size_t i = 0; i < n; i += 4) {
      readback->rgba[i] = src[i + (bgra_ ? 2 : 0)];
      readback->rgba[i + 1] = src[i + 1];
      readback->rgba[i + 2] = src[i + (bgra_ ? 0 : 2)];
      readback->rgba[i + 3] = 255;
    }
  }
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
    vkDeviceWaitIdle(device_);
    COIF_TRY(create_swapchain());
    return true;
  }
  if (r != VK_SUCCESS) return render::vulkan_error("vkQueuePresentKHR", r);
  return true;
}

}  // namespace coif::app
