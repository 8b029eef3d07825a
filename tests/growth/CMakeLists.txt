coif_add_test(growth_tests
  SOURCES follicles_test.cpp grow_test.cpp
  LIBS coif::growth coif::imaging)
target_include_directories(growth_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
