// Styling tools at production size (issue 6): 30k strands of 64 points grown on the canonical
// head (tests/styling/fixtures.h: the growth rule through a synthetic outward-then-down field).
// Budgets on 2 cores: every tool <= 0.5 s, wisps with k = 500 <= 3 s. Each case repeats
// (5 repetitions) and reports the median: the CPU is shared with other builds, so single runs
// are noisy. "Time" is wall time, "CPU" the whole process' CPU time (both threads): on an idle
// 2-core machine wall ~ CPU / 2. The copy of the input strands is outside the timed region.
// Run by hand:
//   OMP_WAIT_POLICY=passive build/tests/bench/styling/coif_bench_styling
#include <benchmark/benchmark.h>

#include <glm/gtc/matrix_transform.hpp>

#include "coif/core/parallel.h"
#include "coif/styling/curl.h"
#include "coif/styling/cut.h"
#include "coif/styling/density.h"
#include "coif/styling/extend.h"
#include "coif/styling/perturb.h"
#include "coif/styling/resample.h"
#include "coif/styling/selection.h"
#include "coif/styling/wisps.h"
#include "styling/fixtures.h"

namespace {

using namespace coif;
using namespace coif::styling;

const Strands& input() {
  static const Strands s = [] {
    Strands h = test::head_strands(30000, 64, 20.0);
    // Every strand 64 points (the grower resamples to points_per_strand).
    return h;
  }();
  return s;
}

ToolContext context() { return test::head_context(); }

template <class F>
void run(benchmark::State& state, F&& tool) {
  const Strands& in = input();
  const Mask all = select_all(in);
  for (auto _ : state) {
    state.PauseTiming();
    Strands s = in;
    state.ResumeTiming();
    tool(s, all);
    benchmark::DoNotOptimize(s.positions.data());
  }
  state.counters["strands"] = double(in.strand_count());
  state.counters["points"] = double(in.point_count());
  state.counters["threads"] = thread_count();
}

void BM_SelectLasso(benchmark::State& state) {
  const Strands& in = input();
  SelectionSpec sel;
  sel.kind = SelectKind::ScreenLasso;
  sel.test = PointTest::AnyPoint;
  sel.view_projection = glm::ortho(-25.0, 25.0, -25.0, 25.0, 0.1, 200.0) *
                        glm::lookAt(glm::dvec3(0, 0, 80), glm::dvec3(0), glm::dvec3(0, 1, 0));
  sel.viewport = {1000, 1000};
  sel.polygon = {{300, 200}, {700, 250}, {650, 700}, {500, 800}, {350, 600}};
  for (auto _ : state) benchmark::DoNotOptimize(select(in, sel)->data());
}
void BM_SelectUv(benchmark::State& state) {
  const Strands& in = input();
  SelectionSpec sel;
  sel.kind = SelectKind::UvCircle;
  sel.circle_center = {0.5, 0.5};
  sel.circle_radius = 0.3;
  for (auto _ : state) benchmark::DoNotOptimize(select(in, sel, &test::canonical_head())->data());
}
void BM_Cut(benchmark::State& state) {
  run(state, [](Strands& s, const Mask& m) { (void)cut(s, m, CutParams{CutMode::Length, 12.0}); });
}
void BM_Extend(benchmark::State& state) {
  run(state, [](Strands& s, const Mask& m) { (void)extend(s, m, ExtendParams{3.0, true, 0.5}, context()); });
}
void BM_DensityRemove(benchmark::State& state) {
  run(state, [](Strands& s, const Mask& m) {
    DensityParams p;
    p.density = 40.0;  // the input has ~63 per cm^2
    (void)adjust_density(s, m, p, context());
  });
}
void BM_DensityAdd(benchmark::State& state) {
  DensityReport rep;
  run(state, [&rep](Strands& s, const Mask& m) {
    DensityParams p;
    p.region.min = {0.3, 0.0};
    p.region.max = {0.7, 1.0};
    p.density = 140.0;  // the input has ~113 per cm^2 there: ~2900 new strands
    rep = *adjust_density(s, m, p, context());
  });
  state.counters["before"] = rep.before;
  state.counters["added"] = rep.added;
  state.counters["target"] = rep.target;
  state.counters["area"] = rep.area_cm2;
}
void BM_Resample(benchmark::State& state) {
  run(state, [](Strands& s, const Mask& m) { (void)resample(s, m, ResampleParams{48}); });
}
void BM_Wisps(benchmark::State& state) {
  const int k = int(state.range(0));
  run(state, [k](Strands& s, const Mask& m) {
    WispParams p;
    p.k = k;
    (void)make_wisps(s, m, p);
  });
}
void BM_PerturbWind(benchmark::State& state) {
  run(state, [](Strands& s, const Mask& m) {
    PerturbParams p;
    p.wind = {2.0, 0.0, -1.0};
    p.stiffness = 500.0;
    (void)perturb(s, m, p, context());
  });
}
void BM_PerturbNoise(benchmark::State& state) {
  run(state, [](Strands& s, const Mask& m) {
    PerturbParams p;
    p.kind = ForceKind::Noise;
    p.amplitude = 2.0;
    p.stiffness = 500.0;
    (void)perturb(s, m, p, context());
  });
}
void BM_Curl(benchmark::State& state) {
  const CurlModel model = CurlModel(state.range(0));
  run(state, [model](Strands& s, const Mask& m) {
    CurlParams p;
    p.model = model;
    (void)curl(s, m, p);
  });
}

#define COIF_STYLING_BENCH(b) \
  BENCHMARK(b)                                                                                     \
      ->Unit(benchmark::kMillisecond)                                                              \
      ->UseRealTime()                                                                              \
      ->MeasureProcessCPUTime()                                                                    \
      ->Repetitions(5)                                                                             \
      ->ReportAggregatesOnly(true)
COIF_STYLING_BENCH(BM_SelectLasso);
COIF_STYLING_BENCH(BM_SelectUv);
COIF_STYLING_BENCH(BM_Cut);
COIF_STYLING_BENCH(BM_Extend);
COIF_STYLING_BENCH(BM_DensityRemove);
COIF_STYLING_BENCH(BM_DensityAdd);
COIF_STYLING_BENCH(BM_Resample);
COIF_STYLING_BENCH(BM_Wisps)->Arg(100)->Arg(500);
COIF_STYLING_BENCH(BM_PerturbWind);
COIF_STYLING_BENCH(BM_PerturbNoise);
COIF_STYLING_BENCH(BM_Curl)->Arg(int(CurlModel::Constant))->Arg(int(CurlModel::Random))->Arg(int(CurlModel::Gravity));

}  // namespace

int main(int argc, char** argv) {
  coif::ensure_passive_omp_wait_policy(argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // Build the input before timing anything (a few seconds: head, field, 30k strands).
  std::fprintf(stderr, "input: %zu strands, %zu points\n", input().strand_count(), input().point_count());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
