# The four-view desktop app (issue 7): GLFW window, Vulkan swapchain, Dear ImGui panel; the
# session (document, undo, autosave, background pipeline) and tools (window-free state machines)
# stages do the work, the hair renderer draws the 3D view on its own thread.
coif_add_stage(app
  SOURCES
    app.cpp panel.cpp photo_views.cpp photo_hair.cpp view3d.cpp render_service.cpp frame_choice.cpp
    ui_backend.cpp panel_sketch.cpp
    window_context.cpp selection_overlay.cpp styling_panel.cpp param_widgets.cpp view_feedback.cpp
  PUBLIC_DEPS coif::core
  PRIVATE_DEPS coif::session coif::tools coif::render coif::sketch coif::imaging coif::pipeline coif::project
               coif::head coif::styling glfw PkgConfig::IMGUI Vulkan::Vulkan ${OpenCV_LIBS} fmt::fmt glm::glm)
target_include_directories(coif_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
