# coif_bench_styling: every styling tool on 30k strands x 64 points (budgets in the source).
# Run by hand: OMP_WAIT_POLICY=passive build/tests/bench/styling/coif_bench_styling
add_executable(coif_bench_styling styling_bench.cpp)
target_link_libraries(coif_bench_styling PRIVATE coif::styling benchmark::benchmark GTest::gtest)
target_include_directories(coif_bench_styling PRIVATE ${PROJECT_SOURCE_DIR}/tests)
coif_target_warnings(coif_bench_styling)
