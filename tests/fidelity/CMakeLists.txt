coif_add_test(fidelity_tests
  SOURCES metrics_test.cpp
  LIBS coif::fidelity)
# The suite itself: grooms, tracing and the runner end to end (lavapipe, validation layer).
coif_add_test(fidelity_suite_tests
  SOURCES drape_test.cpp groom_test.cpp trace_test.cpp suite_test.cpp examples_test.cpp
          ../render/vulkan_test_env.cpp
  LIBS coif::fidelity coif::sketch coif::pipeline OpenImageIO::OpenImageIO LABELS gpu slow)
