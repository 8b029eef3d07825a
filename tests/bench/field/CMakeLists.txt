# coif_bench_field: the field solve at 100^3 (multigrid against OpenNL's Jacobi baseline in the
# same run, cold and warm), and at 128^3 and 200^3 with peak memory. Run by hand:
#   OMP_WAIT_POLICY=passive build/tests/bench/field/coif_bench_field \
#     --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(coif_bench_field field_bench.cpp)
target_link_libraries(coif_bench_field PRIVATE coif::field benchmark::benchmark)
target_include_directories(coif_bench_field PRIVATE ${PROJECT_SOURCE_DIR}/tests)
coif_target_warnings(coif_bench_field)

# coif_bench_field_floor: the spectrum of the preconditioned operator and the residual the best
# local repair of a one-stroke edit leaves (what bounds a warm re-solve; see warm_floor.cpp).
add_executable(coif_bench_field_floor warm_floor.cpp)
target_link_libraries(coif_bench_field_floor PRIVATE coif::field)
target_include_directories(coif_bench_field_floor PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
coif_target_warnings(coif_bench_field_floor)

# coif_bench_field_photo: the solve with the photos' soft targets at 100^3 against the
# strokes-only solve of the same carved volume, and the photo constraints themselves:
#   OMP_WAIT_POLICY=passive build/tests/bench/field/coif_bench_field_photo \
#     --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(coif_bench_field_photo photo_bench.cpp)
target_link_libraries(coif_bench_field_photo PRIVATE coif::field benchmark::benchmark)
target_include_directories(coif_bench_field_photo PRIVATE ${PROJECT_SOURCE_DIR}/tests)
coif_target_warnings(coif_bench_field_photo)
