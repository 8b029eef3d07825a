# coif_bench_growth: grow_hair at 30k and 100k strands (targets 0.5 s and 2 s on 2 cores).
#   OMP_WAIT_POLICY=passive build/tests/bench/growth/coif_bench_growth
add_executable(coif_bench_growth growth_bench.cpp)
target_link_libraries(coif_bench_growth PRIVATE coif::growth coif::pipeline coif::imaging coif::surfaces
  benchmark::benchmark
  GTest::gtest)
target_include_directories(coif_bench_growth PRIVATE ${PROJECT_SOURCE_DIR}/tests)
coif_target_warnings(coif_bench_growth)
