// Hair renderer frame time over the sphere head (issue 5, "Speed"):
//   BM_RenderFrame/STRANDS/HEIGHT/PATH: full quality, 2k..100k wavy strands at 640x360, 1280x720
//     and 1920x1080, PATH 0 the compute rasteriser and 1 the linked list: wall time per frame (strand upload, all passes, read-back, 8-bit encoding) and
//     the GPU time of each pass from timestamps, as counters (ms);
//   (the 3D view's preview pass while the camera moves: tests/bench/render/preview_bench.cpp)
// Pools and pipelines are warm: the first frame of each size is rendered before timing. Run by
// hand: VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json ./coif_bench_render
// (COIF_VK_DEVICE picks another device).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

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

const testing::SphereMesh& head() {
  static const testing::SphereMesh h = testing::make_sphere({0, 0, 0}, 8.0f, 48, 64);
  return h;
}

const Strands& hair(int count) {
  static std::map<int, Strands> cache;
  auto it = cache.find(count);
  if (it == cache.end())
    it = cache.emplace(count, testing::make_hair(testing::HairStyle::Wavy, count, 8.0f, 42, 0.02f)).first;
  return it->second;
}

Camera orbit_camera(float aspect, float degrees) {
  Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -15, -10}, {10, 9.5f, 10}, aspect);
  const float a = degrees * 3.14159265f / 180.0f;
  const glm::vec3 d = cam.eye - cam.target;
  cam.eye = cam.target + glm::vec3(d.x * std::cos(a) + d.z * std::sin(a), d.y,
                                   -d.x * std::sin(a) + d.z * std::cos(a));
  return cam;
}

void BM_RenderFrame(benchmark::State& state) {
  HairRenderer* r = renderer();
  if (!r) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  const Strands& h = hair(static_cast<int>(state.range(0)));
  RenderSettings s;
  s.raster = state.range(2) == 0 ? RasterMode::Compute : RasterMode::LinkedList;
  s.height = static_cast<std::uint32_t>(state.range(1));
  s.width = s.height * 16 / 9;
  const Camera cam = orbit_camera(float(s.width) / float(s.height), 0.0f);
  const Scene scene = testing::make_scene(&h, &head());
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
  state.counters["points"] = double(h.point_count());
  state.counters["fragments"] = double(last.fragments);
  state.counters["bands"] = double(last.bands);
  state.counters["dropped"] = double(last.dropped_fragments);
  state.counters["gpu_shadow_ms"] = last.shadow_ms;
  state.counters["gpu_head_ms"] = last.head_ms;
  state.counters["gpu_fill_ms"] = last.hair_fill_ms;
  state.counters["gpu_resolve_ms"] = last.resolve_ms;
  state.counters["gpu_total_ms"] = last.total_ms;
  state.counters["view_pairs"] = double(last.view_pairs);
  state.counters["light_pairs"] = double(last.light_pairs);
  state.SetLabel(fmt::format("{} {}", to_string(s.raster), r->context().device_name()));
}
// The last argument: 0 the compute rasteriser (the default), 1 the linked list (the reference),
// in the same run. Medians of 3 frames; 100k strands one frame (tens of seconds on the linked
// list on lavapipe).
BENCHMARK(BM_RenderFrame)
    ->ArgsProduct({{2000, 10000, 30000}, {360, 720, 1080}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_RenderFrame)
    ->ArgsProduct({{100000}, {360, 720, 1080}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace coif::render

BENCHMARK_MAIN();
