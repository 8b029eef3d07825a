// coif_bench_growth: follicle sampling + growth + resampling (grow_hair) of 30k and 100k strands,
// 25 cm, 32 points each, on the canonical head in a 1 cm volume (the paper's cell size) with
// scalp and skin constraints and a guide-free field; both field sampling rules. The scene
// (head, volume, field solve) is built once, outside the timing. Targets on 2 cores: 30k in
// 0.5 s, 100k in 2 s. Run by hand:
//   OMP_WAIT_POLICY=passive build/tests/bench/growth/coif_bench_growth
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "coif/growth/growth_settings.h"
#include "coif/pipeline/pipeline.h"
#include "growth/scene.h"
#include "pipeline/test_project.h"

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
    ->MeasureProcessCPUTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The whole pipeline on the pipeline tests' project (one 64 px photo with two strokes, the
// long_straight template) at the paper's 1 cm cells and 30k strands of 32 points: a cold update,
// then a stroke edit (sketch onwards, warm field). Counters: each stage's seconds and sizes.
void BM_PipelineBuild(benchmark::State& state) {
  coif::test::TempDir dir("bench_pipeline");
  auto doc = coif::test::small_project(dir.path);
  doc.volume.cell_size = 1.0;
  doc.parameters.growth.strand_count = 30000;
  doc.parameters.growth.points_per_strand = 32;
  doc.parameters.growth.length = 25.0;
  doc.parameters.field.tolerance = 1e-6;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    coif::pipeline::Pipeline p(doc);
    if (auto s = p.update(); !s) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
    const bool edit = state.range(0) != 0;
    if (edit) {
      coif::project::SetStrokePoints move;
      move.points = p.document().views[0].strokes[0].points;
      move.points[1].x -= 2.0;
      move.edit = coif::project::PointEdit::Move;
      move.point = 1;
      if (!p.apply(move)) return;
      t0 = std::chrono::steady_clock::now();  // time only the edit's update
      if (auto s = p.update(); !s) {
        state.SkipWithError(s.error().message.c_str());
        return;
      }
    }
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (const auto& r : p.reports()) {
      const std::string name(coif::pipeline::to_string(r.stage));
      state.counters[name + "_s"] = r.ran_last_update ? r.seconds : 0.0;
      for (const auto& [k, v] : r.sizes) state.counters[name + "." + k] = v;
    }
  }
}
BENCHMARK(BM_PipelineBuild)->ArgName("stroke_edit")->Arg(0)->Arg(1)->Iterations(1)
    ->Unit(benchmark::kMillisecond)->UseManualTime();

}  // namespace

BENCHMARK_MAIN();
