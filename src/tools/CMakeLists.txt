# The tools stage: window-free state machines of the desktop app's views (issue 7): cameras and
# navigation, photo-view pan/zoom, sketching, alignment, volume selection and template handles.
# Input arrives as plain structs (tools/input.h) and edits leave as project::Command values, so
# everything here is tested without a window; no GLFW, ImGui or session here.
coif_add_stage(tools
  SOURCES screen.cpp orbit_camera.cpp navigation.cpp view2d.cpp stroke_tool.cpp depth_drag.cpp
          align_tool.cpp volume_tool.cpp template_tool.cpp mask_brush.cpp tie_tool.cpp
          selection_set.cpp selection_tool.cpp
  PUBLIC_DEPS coif::core coif::project coif::render coif::styling glm::glm
  PRIVATE_DEPS coif::sketch fmt::fmt)
