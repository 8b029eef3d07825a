// coif_bench_growth: follicle sampling + growth + resampling (grow_hair) of 30k and 100k strands,
// 25 cm, 32 points each, on the canonical head in a 1 cm volume (the paper's cell size) with
// scalp and skin constraints and a guide-free field; both field sampling rules. The scene
// (head, volume, field solve) is built once, outside the timing. Targets on 2 cores: 30k in
// 0.5 s, 100k in 2 s. Run by hand:
//   OMP_WAIT_POLICY=passive build/tests/bench/growth/coif_bench_growth
#include <benchmark/benchmark.h>

#include <memory>

#include "coif/growth/growth_settings.h"
#include "growth/scene.h"

namespace {

const coif::test::GrowthScene& scene() {
  static const coif::test::GrowthScene& s = coif::test::growth_scene(1.0, 15.0);
  return s;
}

void BM_GrowHair(benchmark::State& state) {
  const auto& sc = scene();
  coif::growth::GrowthSettings settings;
  settings.follicles.count = int(state.range(0));
  settings.grow.sampling = state.range(1) ? coif::growth::FieldSampling::Trilinear
                                          : coif::growth::FieldSampling::Neighbourhood;
  coif::growth::GrowthStats stats;
  for (auto _ : state) {
    auto strands = coif::growth::grow_hair(sc.head, sc.volume, sc.field, settings, &stats);
    if (!strands) {
      state.SkipWithError(strands.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(strands->positions.data());
  }
  state.counters["strands"] = double(stats.grow.strands);
  state.counters["steps"] = double(stats.grow.steps);
  state.counters["body_tests"] = double(stats.grow.body_tests);
  state.counters["mean_len_cm"] = stats.grow.mean_length;
  state.counters["follicle_s"] = stats.follicle_seconds;
  state.counters["grow_s"] = stats.grow_seconds;
}
BENCHMARK(BM_GrowHair)
    ->ArgNames({"strands", "trilinear"})
    ->Args({30000, 0})
    ->Args({100000, 0})
    ->Args({30000, 1})
    ->Args({100000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
