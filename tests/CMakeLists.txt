# GoogleTest suites under ctest, mirroring src/. Every test runs with Mesa lavapipe as the only
# Vulkan driver (see ARCHITECTURE.md).
include(GoogleTest)

# gtest_discover_tests (CMake 3.25) keeps only the first ENVIRONMENT entry of discovered tests,
# so the tests get one variable from here; paths come in as compile definitions instead, and
# scripts/env.sh exports OMP_WAIT_POLICY=passive for the whole run.
set(COIF_TEST_ENV "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")

# coif_add_test(NAME SOURCES... LIBS...): one GoogleTest executable, its tests discovered by ctest.
function(coif_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE COIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  coif_target_warnings(${name})
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "${COIF_TEST_ENV}")
endfunction()

foreach(stage ${COIF_STAGES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
if(COIF_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
# The Blender add-on (src/blender/coif_hair), tested with Blender itself in batch mode.
add_subdirectory(blender)
# Cross-stage hardening (issue #16): the bad-input corpus and saves under SIGKILL.
add_subdirectory(hardening)

# The design forbids Eigen (the sparse solve is CGAL's OpenNL). Debian installs Eigen as a
# dependency of OpenCV's headers, so guard against a target picking it up (CGAL::Eigen3_support,
# an include path): no compile command may mention it.
add_test(NAME build.no_eigen
  COMMAND sh -c "! grep -qi 'eigen3' '${CMAKE_BINARY_DIR}/compile_commands.json'")
