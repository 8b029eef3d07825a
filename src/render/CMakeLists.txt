# The Vulkan foundation of the render stage: headless context, buffers, one-shot submission,
# compute pipelines, timestamps, and the device listing for `coif info`. No GLFW here: the
# windowed swapchain belongs to the app.
coif_add_stage(render
  SOURCES vulkan_context.cpp vulkan_buffer.cpp vulkan_commands.cpp vulkan_compute.cpp
          vulkan_timestamps.cpp vulkan_info.cpp
  PUBLIC_DEPS coif::core coif_shaders Vulkan::Vulkan)
