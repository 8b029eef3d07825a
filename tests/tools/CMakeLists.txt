coif_add_test(tools_tests
  SOURCES
    align_tool_test.cpp
    depth_drag_test.cpp
    mask_brush_test.cpp
    navigation_test.cpp
    orbit_camera_test.cpp
    selection_tool_test.cpp
    stroke_tool_test.cpp
    template_tool_test.cpp
    tie_tool_test.cpp
    view2d_test.cpp
    volume_tool_test.cpp
  LIBS coif::tools coif::sketch coif::project coif::styling)
