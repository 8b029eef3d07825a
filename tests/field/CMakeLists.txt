coif_add_test(field_tests
  SOURCES field_solve_test.cpp multigrid_test.cpp orientation_field_test.cpp soft_targets_test.cpp
          photo_constraints_test.cpp
  LIBS coif::field)
# multigrid_test.cpp checks internal kernels (src/field/multigrid.h, problem.h) directly.
target_include_directories(field_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests
                                               ${PROJECT_SOURCE_DIR}/src/field)
