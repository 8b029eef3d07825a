add_executable(coif_bench_imaging orientation_field_bench.cpp)
target_link_libraries(coif_bench_imaging PRIVATE coif::imaging ${OpenCV_LIBS} benchmark::benchmark)
coif_target_warnings(coif_bench_imaging)
