coif_add_test(field_tests
  SOURCES field_solve_test.cpp orientation_field_test.cpp
  LIBS coif::field)
target_include_directories(field_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
