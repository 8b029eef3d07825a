// Speed of the orientation field (issue 3: at most 30 ms per megapixel, single scale, 2 cores).
// Run: coif_bench_imaging --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
// and read the median's ms_per_MP. OpenCV's filters use OpenCV's threads, the per-pixel
// eigen-analysis OpenMP's; both counts are printed in the context.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include <filesystem>
#include <map>
#include <string>

#include "coif/core/parallel.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"
#include "coif/imaging/synthetic_hair.h"

namespace coif::imaging {
namespace {

const SyntheticHair& hair(int size) {
  static std::map<int, SyntheticHair> cache;
  auto it = cache.find(size);
  if (it == cache.end()) {
    SyntheticHairParams p;
    p.width = p.height = size;
    p.flow = HairFlow::Wavy;
    p.jpeg_quality = 0;
    it = cache.emplace(size, std::move(generate_synthetic_hair(p).value())).first;
  }
  return it->second;
}

void set_ms_per_megapixel(benchmark::State& state, int size) {
  // Rate counter inverted: seconds per (MP / 1000) = milliseconds per megapixel.
  state.counters["ms_per_MP"] = benchmark::Counter(
      static_cast<double>(size) * size / 1e9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_OrientationFieldSingleScale(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const Image gray = luminance(hair(size).image);
  const OrientationParams params;
  for (auto _ : state) {
    auto field = compute_orientation_field(gray, params);
    benchmark::DoNotOptimize(field);
  }
  set_ms_per_megapixel(state, size);
}
BENCHMARK(BM_OrientationFieldSingleScale)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
// The same with the CPU column summing every thread of the process: on a machine shared with
// other work, CPU / threads estimates what the wall time would be on idle cores.
BENCHMARK(BM_OrientationFieldSingleScale)
    ->Arg(2048)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_OrientationFieldFromRgb(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const Image& rgb = hair(size).image;
  for (auto _ : state) {
    auto field = compute_orientation_field(rgb);
    benchmark::DoNotOptimize(field);
  }
  set_ms_per_megapixel(state, size);
}
BENCHMARK(BM_OrientationFieldFromRgb)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OrientationFieldThreeScales(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const Image gray = luminance(hair(size).image);
  OrientationParams params;
  params.scales = {1.0f, 2.0f, 3.0f};
  for (auto _ : state) {
    auto field = compute_orientation_field(gray, params);
    benchmark::DoNotOptimize(field);
  }
  set_ms_per_megapixel(state, size);
}
BENCHMARK(BM_OrientationFieldThreeScales)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SobelBaseline(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const Image gray = luminance(hair(size).image);
  for (auto _ : state) {
    auto field = compute_sobel_orientation(gray);
    benchmark::DoNotOptimize(field);
  }
  set_ms_per_megapixel(state, size);
}
BENCHMARK(BM_SobelBaseline)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadJpeg(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const auto path = std::filesystem::temp_directory_path() / "coif-bench-imaging.jpg";
  if (!write_image(hair(size).image, path)) {
    state.SkipWithError("cannot write the temporary JPEG");
    return;
  }
  for (auto _ : state) {
    auto image = load_image(path);
    benchmark::DoNotOptimize(image);
  }
  std::filesystem::remove(path);
  set_ms_per_megapixel(state, size);
}
BENCHMARK(BM_LoadJpeg)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace coif::imaging

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("opencv_threads", std::to_string(cv::getNumThreads()));
  benchmark::AddCustomContext("openmp_threads", std::to_string(coif::thread_count()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
