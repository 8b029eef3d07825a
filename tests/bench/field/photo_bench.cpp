// The field solve with the photos' soft targets (issue 13: at most 0.5 s cold at 100^3 on 2
// cores), against the strokes-only solve of the same volume in the same run.
//   FieldPhoto/N/0   the bench scene (tests/field/bench_scene.h) carved to an ellipsoidal hull
//                    (cells outside it marked kCarved, as the photo hull does), strokes, scalp
//                    and body only: solve_field cold
//   FieldPhoto/N/1   the same volume with a soft target on every free cell of the hull's outer
//                    layer (a free cell with a carved face neighbour: what the photos see),
//                    weight 0.8 (confidence 0.8 times the default photo weight 1), the target
//                    a swirl about a tilted axis in the layer's tangent plane
//   FieldPhoto/N/2   no carve (all 875k cells of the bench scene are unknowns), the same targets:
//   FieldPhoto/N/3   the strokes-only solve of that uncarved volume (the field benchmark's
//                    FieldCold/Multigrid/100)
//   PhotoTargets/N   field::photo_constraints itself: three 640 px views (front, left, back) of
//                    that hull with a synthetic orientation field, sampled at one cell
// Counters: iters (CG iterations, all components), soft (cells with a target), cpu_s.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true for medians.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>

#include "coif/field/field_solve.h"
#include "coif/field/photo_constraints.h"
#include "field/bench_scene.h"

namespace {

using coif::field::SoftTargets;

const glm::dvec3 kCentre(0.0, -4.0, 0.0), kAxes(15.0, 17.0, 15.5);

bool inside_hull(const glm::dvec3& p) {
  const glm::dvec3 q = (p - kCentre) / kAxes;
  return glm::dot(q, q) <= 1.0;
}

glm::dvec3 swirl(const glm::dvec3& p, const glm::dvec3& n) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
  glm::dvec3 d = glm::cross(axis, p - kCentre) + glm::dvec3(0, -8, 0);
  d -= glm::dot(d, n) * n;
  const double l = glm::length(d);
  return l > 1e-9 ? d / l : glm::dvec3(0, -1, 0);
}

struct Scene {
  coif::volume::Volume volume;
  SoftTargets targets;
};

const Scene& scene(int n, bool carve = true) {
  static std::map<std::pair<int, bool>, std::unique_ptr<Scene>> cache;
  if (!cache.count({n, carve})) {
    auto s = std::make_unique<Scene>();
    s->volume = coif::test::bench_volume(n);
    coif::volume::Volume& v = s->volume;
    if (carve)
      for (std::int64_t i = 0; i < v.grid.count(); ++i)
        if (!inside_hull(v.grid.center(v.grid.coords(i))) &&
            v.kind[i] != coif::volume::CellKind::Surface)
          v.marks[i] |= coif::volume::kCarved;
    const glm::ivec3 o[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::int64_t i = 0; i < v.grid.count(); ++i) {
      if (!v.unknown(i)) continue;
      const glm::ivec3 c = v.grid.coords(i);
      const glm::dvec3 p = v.grid.center(c);
      if (!inside_hull(p)) continue;
      bool layer = false;
      for (const glm::ivec3& d : o)
        layer = layer || !inside_hull(v.grid.center(c + d));
      if (!layer) continue;
      const glm::dvec3 normal = glm::normalize((p - kCentre) / (kAxes * kAxes));
      s->targets.cells.push_back(i);
      s->targets.direction.push_back(glm::vec3(swirl(p, normal)));
      s->targets.weight.push_back(0.8f);
    }
    cache[{n, carve}] = std::move(s);
  }
  return *cache[{n, carve}];
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void FieldPhoto(benchmark::State& state) {
  const Scene& s = scene(int(state.range(0)), state.range(1) < 2);
  const bool photo = state.range(1) == 1 || state.range(1) == 2;
  coif::field::FieldStats st;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    auto f = coif::field::solve_field(s.volume, photo ? &s.targets : nullptr, {}, &st);
    cpu += cpu_seconds() - c0;
    if (!f) { state.SkipWithError(f.error().message.c_str()); return; }
    benchmark::DoNotOptimize(f->direction.data());
  }
  if (!st.converged) state.SkipWithError("did not converge");
  state.counters["iters"] = st.iterations[0] + st.iterations[1] + st.iterations[2];
  state.counters["soft"] = double(st.soft_cells);
  state.counters["unknowns"] = double(st.unknowns);
  state.counters["cpu_s"] = cpu / double(state.iterations());
}

// A synthetic photo of the hull: hair inside its silhouette, the swirl's projection as angle.
struct Photo {
  coif::field::PhotoView view;
  std::vector<float> angle, confidence;
  std::vector<std::uint8_t> mask;
};

Photo photo(const glm::dvec3& right, const glm::dvec3& up) {
  constexpr int kSize = 640;
  constexpr double kPx = kSize / 48.0;   // the examples' 48 cm framing
  Photo ph;
  auto& pv = ph.view;
  pv.to_x = kPx * right;
  pv.to_y = -kPx * up;
  pv.toward = glm::cross(right, up);
  pv.offset = glm::dvec2(kSize / 2.0, kSize / 2.0 - 4.0 * kPx);
  pv.width = pv.height = kSize;
  const size_t n = size_t(kSize) * kSize;
  ph.angle.assign(n, 0.0f);
  ph.confidence.assign(n, 0.0f);
  ph.mask.assign(n, 0);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double u = (x + 0.5 - pv.offset.x) / kPx, vv = -(y + 0.5 - pv.offset.y) / kPx;
      const glm::dvec3 base = u * right + vv * up;
      // Front-most point of the ellipsoid on this ray, by bisection on the ray parameter.
      if (!inside_hull(base + glm::dot(kCentre - base, pv.toward) * pv.toward)) continue;
      double lo = glm::dot(kCentre - base, pv.toward), hi = lo + 20.0;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        (inside_hull(base + mid * pv.toward) ? lo : hi) = mid;
      }
      const glm::dvec3 p = base + lo * pv.toward;
      const glm::dvec3 d = swirl(p, glm::normalize((p - kCentre) / (kAxes * kAxes)));
      double a = std::atan2(glm::dot(pv.to_y, d), glm::dot(pv.to_x, d));
      if (a < 0) a += std::numbers::pi;
      const size_t i = size_t(y) * kSize + size_t(x);
      ph.angle[i] = float(std::fmod(a, std::numbers::pi));
      ph.confidence[i] = 0.8f;
      ph.mask[i] = 1;
    }
  pv.angle = ph.angle;
  pv.confidence = ph.confidence;
  pv.mask = ph.mask;
  return ph;
}

void PhotoTargets(benchmark::State& state) {
  const Scene& s = scene(int(state.range(0)));
  static const Photo photos[3] = {photo({1, 0, 0}, {0, 1, 0}), photo({0, 0, -1}, {0, 1, 0}),
                                  photo({-1, 0, 0}, {0, 1, 0})};
  const coif::field::PhotoView views[3] = {photos[0].view, photos[1].view, photos[2].view};
  coif::field::PhotoConstraintStats st;
  for (auto _ : state) {
    auto t = coif::field::photo_constraints(s.volume, views, nullptr, {}, &st);
    if (!t) { state.SkipWithError(t.error().message.c_str()); return; }
    benchmark::DoNotOptimize(t->cells.data());
  }
  state.counters["cells"] = double(st.cells);
  state.counters["shared"] = double(st.shared);
  state.counters["samples"] = double(st.samples);
}

BENCHMARK(FieldPhoto)->Args({100, 0})->Args({100, 1})->Args({100, 3})->Args({100, 2})->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(1);
BENCHMARK(PhotoTargets)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
