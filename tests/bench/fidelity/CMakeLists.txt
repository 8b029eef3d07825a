# coif_bench_fidelity: compare_strands on two 30k x 32 strand sets (target well under 1 s on 2 cores).
#   OMP_WAIT_POLICY=passive build/tests/bench/fidelity/coif_bench_fidelity
add_executable(coif_bench_fidelity fidelity_bench.cpp)
target_link_libraries(coif_bench_fidelity PRIVATE coif::fidelity benchmark::benchmark)
coif_target_warnings(coif_bench_fidelity)
