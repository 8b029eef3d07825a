cmake_minimum_required(VERSION 3.25)
project(coif VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Modeling realistic 3D hairstyles from photos")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COIF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(COIF_BUILD_BENCH "Build the benchmarks under tests/bench" ON)
# libFuzzer harnesses for the readers (tests/fuzz), clang only, in their own build folder
# (scripts/fuzz.sh): every target is compiled with fuzzer coverage, ASan and UBSan.
option(COIF_FUZZ "Build the libFuzzer harnesses under tests/fuzz (clang; use scripts/fuzz.sh)" OFF)
if(COIF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COIF_FUZZ needs clang (CXX=clang++); scripts/fuzz.sh configures it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (gcc or clang), in its own
# build folder (scripts/sanitize.sh makes build-asan). UB aborts (no recover) so ctest sees it.
option(COIF_SANITIZE "Build everything with -fsanitize=address,undefined (use scripts/sanitize.sh)" OFF)
if(COIF_SANITIZE)
  if(COIF_FUZZ)
    message(FATAL_ERROR "COIF_SANITIZE and COIF_FUZZ are separate builds; turn one off")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CoifWarnings)
include(CoifShaders)

# Every dependency is a Debian 12 package (scripts/install-deps.sh).
# OpenMesh first: CGAL ships a FindOpenMesh.cmake that would shadow OpenMesh's own config.
find_package(OpenMesh CONFIG REQUIRED)
find_package(CGAL CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(OpenImageIO CONFIG REQUIRED)
# OpenEXR's C core library vets EXR headers before OpenImageIO's reader sees them (imaging/image.cpp).
find_package(OpenEXR CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

find_program(GLSLC glslc REQUIRED)

set(COIF_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(cmake/version.h.in ${COIF_GENERATED_DIR}/coif/version.h @ONLY)

add_subdirectory(shaders)
add_subdirectory(src)

if(COIF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(COIF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  if(COIF_BUILD_BENCH)
    find_package(benchmark CONFIG REQUIRED)
  endif()
  add_subdirectory(tests)
endif()
