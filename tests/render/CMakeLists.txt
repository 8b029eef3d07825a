coif_add_test(render_tests
  SOURCES vulkan_test_env.cpp vulkan_context_test.cpp vulkan_compute_test.cpp vulkan_info_test.cpp
  LIBS coif::render)
