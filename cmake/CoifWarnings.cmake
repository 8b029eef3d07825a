# Warnings for Coif's own targets (not for third-party headers, which come in as SYSTEM).
function(coif_target_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter>)
endfunction()

# A library of one stage: src/<stage>/*.cpp, public headers in include/coif/<stage>/.
function(coif_add_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(coif_${name} STATIC ${ARG_SOURCES})
  add_library(coif::${name} ALIAS coif_${name})
  target_include_directories(coif_${name} PUBLIC
    ${PROJECT_SOURCE_DIR}/include ${COIF_GENERATED_DIR})
  target_link_libraries(coif_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  coif_target_warnings(coif_${name})
endfunction()
