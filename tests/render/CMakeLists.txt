coif_add_test(render_tests
  SOURCES vulkan_test_env.cpp vulkan_context_test.cpp vulkan_compute_test.cpp vulkan_info_test.cpp
  LIBS coif::render LABELS gpu)
coif_add_test(render_camera_tests
  SOURCES camera_test.cpp
  LIBS coif::render)
coif_add_test(render_image_io_tests
  SOURCES image_io_test.cpp
  LIBS coif::render OpenImageIO::OpenImageIO)
coif_add_test(render_hair_tests
  SOURCES vulkan_test_env.cpp hair_test_scenes.cpp hair_renderer_test.cpp
  LIBS coif::render LABELS gpu)
coif_add_test(render_regression_tests
  SOURCES vulkan_test_env.cpp hair_test_scenes.cpp render_regression_test.cpp
  LIBS coif::render fmt::fmt LABELS gpu)
target_compile_definitions(render_regression_tests PRIVATE
  COIF_RENDER_REGRESSION_OUT="${CMAKE_CURRENT_BINARY_DIR}/render_regression_out")
coif_add_test(render_preview_tests
  SOURCES vulkan_test_env.cpp hair_test_scenes.cpp preview_renderer_test.cpp
  LIBS coif::render
  LABELS gpu)
coif_add_test(render_lod_tests
  SOURCES vulkan_test_env.cpp hair_test_scenes.cpp level_of_detail_test.cpp
  LIBS coif::render LABELS gpu)
