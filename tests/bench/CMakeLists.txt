# Benchmarks (Google Benchmark), run by hand, never as timed pass/fail tests: one folder each.
file(GLOB _benches LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_bench ${_benches})
  if(IS_DIRECTORY ${_bench} AND EXISTS ${_bench}/CMakeLists.txt)
    add_subdirectory(${_bench})
  endif()
endforeach()
