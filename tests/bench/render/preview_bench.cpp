// The preview pass's frame time (issue 15 item 3, target: at least 10 frames per second at
// 1280x720 with at least half of 30k strands on lavapipe):
//   BM_PreviewFrame/STRANDS/HEIGHT: the wavy groom of tests/render/hair_test_scenes.cpp over
//     the sphere head, uploaded once (set_scene), then one frame per iteration with the camera
//     orbiting 2 degrees a frame: wall time of PreviewRenderer::render (all passes, read-back
//     of the 8-bit image), and as counters the GPU time of its passes and the process's CPU time
//     per frame (ms; on 2 idle cores a frame takes about half of it);
//   BM_PreviewUpload/STRANDS: set_scene alone (packing and upload), paid once per new hair.
// Run by hand: source scripts/env.sh; build/tests/bench/render/coif_bench_preview
//   --benchmark_repetitions=5 --benchmark_report_aggregates_only=true (medians)
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "coif/render/preview_renderer.h"
#include "hair_test_scenes.h"

namespace coif::render {
namespace {

struct Device {
  VulkanContext ctx;
  std::unique_ptr<PreviewRenderer> preview;
};

Device* device() {
  static std::unique_ptr<Device> d = [] {
    auto ctx = create_vulkan_context();
    if (!ctx) {
      std::fprintf(stderr, "coif_bench_preview: %s\n", ctx.error().message.c_str());
      return std::unique_ptr<Device>();
    }
    auto dev = std::make_unique<Device>();
    dev->ctx = std::move(*ctx);
    auto p = PreviewRenderer::create(dev->ctx);
    if (!p) {
      std::fprintf(stderr, "coif_bench_preview: %s\n", p.error().message.c_str());
      return std::unique_ptr<Device>();
    }
    dev->preview = std::make_unique<PreviewRenderer>(std::move(*p));
    return dev;
  }();
  return d.get();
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

// CPU seconds of the whole process (lavapipe's worker threads included): on a machine shared
// with other work, wall time says how much CPU the process got, this how much it needed.
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

Camera orbit_camera(float aspect, float degrees) {
  Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -15, -10}, {10, 9.5f, 10}, aspect);
  const float a = degrees * 3.14159265f / 180.0f;
  const glm::vec3 d = cam.eye - cam.target;
  cam.eye = cam.target + glm::vec3(d.x * std::cos(a) + d.z * std::sin(a), d.y,
                                   -d.x * std::sin(a) + d.z * std::cos(a));
  return cam;
}

void BM_PreviewFrame(benchmark::State& state) {
  Device* dev = device();
  if (!dev) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  const Strands& h = hair(static_cast<int>(state.range(0)));
  RenderSettings s;
  s.height = static_cast<std::uint32_t>(state.range(1));
  s.width = s.height * 16 / 9;
  const Scene scene = testing::make_scene(&h, &head());
  if (auto st = dev->preview->set_scene(scene); !st) {
    state.SkipWithError(st.error().message.c_str());
    return;
  }
  float angle = 0.0f;
  if (auto warm = dev->preview->render(orbit_camera(float(s.width) / float(s.height), angle), s); !warm) {
    state.SkipWithError(warm.error().message.c_str());
    return;
  }
  double shadow = 0, shade = 0, raster = 0, resolve = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    angle += 2.0f;
    auto img = dev->preview->render(orbit_camera(float(s.width) / float(s.height), angle), s);
    benchmark::DoNotOptimize(img);
    const PreviewStats& st = dev->preview->stats();
    shadow += st.shadow_ms, shade += st.shade_ms, raster += st.raster_ms, resolve += st.resolve_ms;
  }
  const double n = double(state.iterations());
  state.counters["cpu_ms"] = (process_cpu_s() - cpu0) * 1e3 / n;
  state.counters["shadow_ms"] = shadow / n;
  state.counters["shade_ms"] = shade / n;
  state.counters["raster_ms"] = raster / n;
  state.counters["resolve_ms"] = resolve / n;
  state.counters["points"] = dev->preview->stats().points;
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PreviewFrame)
    ->ArgsProduct({{15000, 30000}, {720}})
    ->Args({100000, 720})
    ->Args({30000, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PreviewUpload(benchmark::State& state) {
  Device* dev = device();
  if (!dev) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  const Strands& h = hair(static_cast<int>(state.range(0)));
  const Scene scene = testing::make_scene(&h, &head());
  for (auto _ : state) {
    auto st = dev->preview->set_scene(scene);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_PreviewUpload)->Arg(30000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace coif::render

BENCHMARK_MAIN();
