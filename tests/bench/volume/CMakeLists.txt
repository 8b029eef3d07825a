# coif_bench_hull: the visual hull's cost (issue 12: at most 0.2 s per build at 1 cm cells).
#   OMP_WAIT_POLICY=passive build/tests/bench/volume/coif_bench_hull
add_executable(coif_bench_hull hull_bench.cpp)
target_link_libraries(coif_bench_hull PRIVATE coif::pipeline coif::imaging coif::volume
  coif::project benchmark::benchmark)
target_include_directories(coif_bench_hull PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(coif_bench_hull PRIVATE COIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
coif_target_warnings(coif_bench_hull)
