# The render stage: the Vulkan foundation (headless context, buffers, images, one-shot
# submission, compute pipelines, timestamps, device listing for `coif info`) and the offscreen
# hair renderer on top of it. No GLFW here: the windowed swapchain belongs to the app.
coif_add_stage(render
  SOURCES vulkan_context.cpp vulkan_buffer.cpp vulkan_commands.cpp vulkan_compute.cpp
          vulkan_timestamps.cpp vulkan_info.cpp vulkan_image.cpp camera.cpp hair_renderer.cpp
          hair_compute_raster.cpp
          image_io.cpp level_of_detail.cpp preview_renderer.cpp
  PUBLIC_DEPS coif::core coif::project coif_shaders Vulkan::Vulkan glm::glm
  PRIVATE_DEPS OpenImageIO::OpenImageIO fmt::fmt)
