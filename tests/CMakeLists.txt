# GoogleTest suites under ctest, mirroring src/. Every test runs with Mesa lavapipe as the only
# Vulkan driver (see ARCHITECTURE.md).
include(GoogleTest)

# gtest_discover_tests (CMake 3.25) keeps only the first ENVIRONMENT entry of discovered tests,
# so the tests get one variable from here; paths come in as compile definitions instead, and
# scripts/env.sh exports OMP_WAIT_POLICY=passive for the whole run.
set(COIF_TEST_ENV "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")

# ctest labels (every test has at least one; `ctest -L unit` is scripts/test.sh --quick):
#   unit     in-process, CPU only, seconds at most
#   gpu      creates a Vulkan device (lavapipe, validation layer)
#   e2e      runs the `coif` binary, the app under Xvfb or an external validator
#   slow     a test (or executable) whose tests take several seconds each
#   blender  drives Blender (tests/blender)
# coif_add_test(NAME SOURCES... LIBS... [LABELS...]): one GoogleTest executable, its tests
# discovered by ctest with LABELS (default: unit).
function(coif_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  list(GET ARG_LABELS 0 first_label)
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE COIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  coif_target_warnings(${name})
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "${COIF_TEST_ENV}" LABELS ${first_label})
  # Like ENVIRONMENT, PROPERTIES passes only a list's first entry on, so a second label is set
  # by a script ctest includes after the discovered tests (they are listed in ${name}_TESTS).
  list(LENGTH ARG_LABELS label_count)
  if(label_count GREATER 1)
    set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${label_file} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
  endif()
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
set_tests_properties(build.no_eigen PROPERTIES LABELS unit)
