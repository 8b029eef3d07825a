// coif_bench_hull: what the visual hull costs on the bundled example (three 640 px photos,
// 1 cm cells, the automatic box).
//   BM_SegmentHair/N/I   one photo's grabCut mask (imaging::segment_hair) at N px long side
//                        and I iterations (the default: 384, 3):
//                        the cost of a cache miss (a new photo, alignment or strokes).
//   BM_VolumeStage/H     the pipeline's volume stage alone (mark it dirty, update) with the
//                        hull off (H = 0, the baseline) or on (H = 1) and the masks cached, as
//                        every build after the first and every edit in the app sees it. The
//                        strand count is cut to 200 so growth and styling add little; their
//                        share is the same in both rows, and the difference of the two rows
//                        is the hull's cost per build.
// Run by hand (medians of 5 repetitions):
//   OMP_WAIT_POLICY=passive build/tests/bench/volume/coif_bench_hull --benchmark_repetitions=5 \
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "coif/imaging/hair_mask.h"
#include "coif/pipeline/pipeline.h"
#include "coif/project/project_io.h"

namespace {

const char* kExample = COIF_SOURCE_DIR "/assets/examples/long_straight/long_straight.coif";

void BM_SegmentHair(benchmark::State& state) {
  auto photo = coif::imaging::load_image(COIF_SOURCE_DIR "/assets/examples/long_straight/front.png");
  if (!photo) {
    state.SkipWithError(photo.error().message.c_str());
    return;
  }
  coif::imaging::SegmentParams params;
  params.max_size = int(state.range(0));
  params.iterations = int(state.range(1));
  coif::imaging::SegmentSeeds seeds;
  seeds.strokes = {{{300, 80}, {250, 200}, {230, 350}}};
  for (auto _ : state) {
    auto m = coif::imaging::segment_hair(*photo, seeds, params);
    if (!m) {
      state.SkipWithError(m.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(m->pixels.data());
  }
}
BENCHMARK(BM_SegmentHair)->ArgsProduct({{256, 384, 512}, {3}})->Unit(benchmark::kMillisecond);

// The parts of BM_SegmentHair at 512 px: the orientation field, the texture region.
void BM_SegmentParts(benchmark::State& state) {
  auto photo = coif::imaging::load_image(COIF_SOURCE_DIR "/assets/examples/long_straight/front.png");
  if (!photo) return;
  const coif::imaging::Image small = coif::imaging::resize_image(*photo, 512, 512);
  coif::imaging::SegmentParams params;
  for (auto _ : state) {
    auto f = coif::imaging::compute_orientation_field(small, params.orientation);
    if (state.range(0) == 1) {
      auto t = coif::imaging::texture_hair_region(small, *f, params.texture);
      benchmark::DoNotOptimize(t->pixels.data());
    }
    benchmark::DoNotOptimize(f->angle.data());
  }
}
BENCHMARK(BM_SegmentParts)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_VolumeStage(benchmark::State& state) {
  auto doc = coif::project::load_project(kExample);
  if (!doc) {
    state.SkipWithError(doc.error().message.c_str());
    return;
  }
  doc->volume.hull.enabled = state.range(0) != 0;
  coif::pipeline::PipelineOptions options;
  options.strand_count = 200;
  coif::pipeline::Pipeline p(*doc, options);
  if (auto s = p.update(); !s) {  // the first build computes the masks
    state.SkipWithError(s.error().message.c_str());
    return;
  }
  // COIF_MASK_DUMP=DIR: write each view's mask, to look at it.
  if (const char* dir = std::getenv("COIF_MASK_DUMP"))
    for (std::size_t i = 0; i < doc->views.size(); ++i)
      if (const auto* m = p.photo_masks().mask(i))
        (void)coif::imaging::write_image(coif::imaging::mask_image(*m),
                                         std::string(dir) + "/mask" + std::to_string(i) + ".png");
  double volume_seconds = 0;
  for (auto _ : state) {
    p.mark_dirty(coif::project::stage_bit(coif::project::Stage::Volume));
    if (auto s = p.update(); !s) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
    volume_seconds += p.report(coif::pipeline::PipelineStage::Volume).seconds;
  }
  const auto& r = p.report(coif::pipeline::PipelineStage::Volume);
  for (const auto& [k, v] : r.sizes)
    if (k == "carved" || k == "cells" || k == "masks_computed") state.counters[k] = v;
  state.counters["volume_s"] = benchmark::Counter(volume_seconds, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_VolumeStage)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
