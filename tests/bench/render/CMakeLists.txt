# Frame time of the hair renderer vs strand count at 1280x720, with per-pass GPU timestamps.
# Run by hand: VK_ICD_FILENAMES=... ./coif_bench_render (COIF_VK_DEVICE picks another device).
add_executable(coif_bench_render render_bench.cpp ${PROJECT_SOURCE_DIR}/tests/render/hair_test_scenes.cpp)
target_include_directories(coif_bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_link_libraries(coif_bench_render PRIVATE coif::render benchmark::benchmark fmt::fmt)
coif_target_warnings(coif_bench_render)
# The preview pass (issue 15 item 3): frames per second at 1280x720 with 15k and 30k strands.
add_executable(coif_bench_preview preview_bench.cpp ${PROJECT_SOURCE_DIR}/tests/render/hair_test_scenes.cpp)
target_include_directories(coif_bench_preview PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_link_libraries(coif_bench_preview PRIVATE coif::render benchmark::benchmark)
coif_target_warnings(coif_bench_preview)
