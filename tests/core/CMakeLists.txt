coif_add_test(core_tests
  SOURCES result_test.cpp log_test.cpp progress_test.cpp parallel_test.cpp
  LIBS coif::core)
