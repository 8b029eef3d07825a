// coif_bench_growth: follicle sampling + growth + resampling (grow_hair) of 30k and 100k strands,
// 25 cm, 32 points each, on the canonical head in a 1 cm volume (the paper's cell size) with
// scalp and skin constraints and a guide-free field; both field sampling rules, and both
// obstacle rules: `deflect` 0 is the paper's (a strand ends at the first wall or body contact,
// no length jitter: the growth of before the drape work), 1 Coif's default (slide on, jitter
// 0.12). BM_GrowLongHair grows 30k strands of 38 cm (48 points) through the long_straight
// template, where most strands meet the shoulders and slide. The scenes (head, volume, field
// solve) are built once, outside the timing. Targets on 2 cores: 30k in 0.5 s, 100k in 2 s.
// Run by hand:
//   OMP_WAIT_POLICY=passive build/tests/bench/growth/coif_bench_growth
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "coif/field/field_solve.h"
#include "coif/growth/growth_settings.h"
#include "coif/pipeline/pipeline.h"
#include "coif/surfaces/templates.h"
#include "coif/volume/voxelize.h"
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
  settings.grow.deflect = state.range(2) != 0;
  if (!settings.grow.deflect) settings.grow.length_jitter = 0;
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
  state.counters["slid"] = double(stats.grow.slid_body + stats.grow.slid_wall);
  state.counters["follicle_s"] = stats.follicle_seconds;
  state.counters["grow_s"] = stats.grow_seconds;
}
BENCHMARK(BM_GrowHair)
    ->ArgNames({"strands", "trilinear", "deflect"})
    ->Args({30000, 0, 0})
    ->Args({30000, 0, 1})
    ->Args({100000, 0, 0})
    ->Args({100000, 0, 1})
    ->Args({30000, 1, 0})
    ->Args({30000, 1, 1})
    ->Args({100000, 1, 0})
    ->Args({100000, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The long_straight template voxelized into the pipeline's volume (auto box with a 3 cm margin,
// 1 cm cells), body constraints, field solved: long hair that lands on the shoulders.
struct LongHairScene {
  coif::volume::Volume volume;
  coif::field::OrientationField field;
};
const LongHairScene& long_hair_scene() {
  static const LongHairScene s = [] {
    const auto& h = scene().head;
    auto def = coif::surfaces::default_template_library().find("long_straight");
    auto surf = def ? coif::surfaces::generate_template(*def)
                    : coif::Result<coif::surfaces::GuideSurface>(def.error());
    if (!surf) throw std::runtime_error(surf.error().message);
    std::vector<glm::dvec3> points = surf->vertices;
    points.push_back(h.bounds_min());
    points.push_back(h.bounds_max());
    auto spec = coif::volume::auto_box(points, 3.0, 1.0);
    coif::volume::HeadBody body(h);
    auto v = coif::volume::make_volume(*spec, &body);
    const coif::volume::SurfaceView view{surf->vertices, surf->triangles, surf->flow};
    (void)coif::volume::voxelize_surfaces(*v, std::span(&view, 1));
    (void)coif::volume::apply_body_constraints(*v, body);
    auto f = coif::field::solve_field(*v);
    if (!f) throw std::runtime_error(f.error().message);
    return LongHairScene{std::move(*v), std::move(*f)};
  }();
  return s;
}

void BM_GrowLongHair(benchmark::State& state) {
  const auto& sc = scene();
  const auto& lh = long_hair_scene();
  coif::growth::GrowthSettings settings;
  settings.follicles.count = 30000;
  settings.grow.length = 38.0;
  settings.grow.points_per_strand = 48;
  settings.grow.deflect = state.range(0) != 0;
  if (!settings.grow.deflect) settings.grow.length_jitter = 0;
  coif::growth::GrowthStats stats;
  for (auto _ : state) {
    auto strands = coif::growth::grow_hair(sc.head, lh.volume, lh.field, settings, &stats);
    if (!strands) {
      state.SkipWithError(strands.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(strands->positions.data());
  }
  state.counters["steps"] = double(stats.grow.steps);
  state.counters["body_tests"] = double(stats.grow.body_tests);
  state.counters["mean_len_cm"] = stats.grow.mean_length;
  state.counters["slid_body"] = double(stats.grow.slid_body);
  state.counters["stopped_body"] = double(stats.grow.stopped_body);
  state.counters["grow_s"] = stats.grow_seconds;
}
BENCHMARK(BM_GrowLongHair)
    ->ArgName("deflect")
    ->Arg(0)
    ->Arg(1)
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
