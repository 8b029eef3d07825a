// Hair renderer frame time at 1280x720 for 2k, 10k and 30k strands over the sphere head:
// wall time per frame (upload, all passes, read-back) plus the GPU time of each pass from
// timestamps, as counters (ms). Pools and pipelines are warm: the first frame of each size is
// rendered before timing.
#include <cstdio>
#include <memory>

#include <benchmark/benchmark.h>

#include "coif/render/hair_renderer.h"
#include "hair_test_scenes.h"

namespace coif::render {
namespace {

HairRenderer* renderer() {
  static std::unique_ptr<HairRenderer> r = [] {
    auto created = HairRenderer::create();
    if (!created) {
      std::fprintf(stderr, "coif_bench_render: %s\n", created.error().message.c_str());
      return std::unique_ptr<HairRenderer>();
    }
    return std::make_unique<HairRenderer>(std::move(*created));
  }();
  return r.get();
}

void BM_RenderFrame(benchmark::State& state) {
  HairRenderer* r = renderer();
  if (!r) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  const auto head = testing::make_sphere({0, 0, 0}, 8.0f, 48, 64);
  const Strands hair = testing::make_hair(testing::HairStyle::Wavy,
                                          static_cast<int>(state.range(0)), 8.0f, 42, 0.02f);
  RenderSettings s;
  s.width = 1280;
  s.height = 720;
  const Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -15, -10}, {10, 9.5f, 10},
                                  1280.0f / 720.0f);
  const Scene scene = testing::make_scene(&hair, &head);
  auto warm = r->render(scene, cam, s);
  if (!warm) {
    state.SkipWithError(warm.error().message.c_str());
    return;
  }
  RenderStats last;
  for (auto _ : state) {
    auto img = r->render(scene, cam, s);
    if (!img) {
      state.SkipWithError(img.error().message.c_str());
      return;
    }
    last = img->stats;
    benchmark::DoNotOptimize(img->rgba.data());
  }
  state.counters["points"] = double(hair.point_count());
  state.counters["fragments"] = double(last.fragments);
  state.counters["gpu_shadow_ms"] = last.shadow_ms;
  state.counters["gpu_head_ms"] = last.head_ms;
  state.counters["gpu_fill_ms"] = last.hair_fill_ms;
  state.counters["gpu_resolve_ms"] = last.resolve_ms;
  state.counters["gpu_total_ms"] = last.total_ms;
  state.SetLabel(std::string(r->context().device_name()));
}
BENCHMARK(BM_RenderFrame)->Arg(2000)->Arg(10000)->Arg(30000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace coif::render

BENCHMARK_MAIN();
