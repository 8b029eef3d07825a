// compare_strands on two grooms of 30k strands x 32 points (the size the fidelity suite scores),
// with its parts timed alone: occupancy of one set, the segment index of one set, and the
// 20000 distance queries of one direction.
//   OMP_WAIT_POLICY=passive build/tests/bench/fidelity/coif_bench_fidelity
//       --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "coif/fidelity/cell_occupancy.h"
#include "coif/fidelity/metrics.h"
#include "coif/fidelity/strand_distance.h"

namespace {

using namespace coif;

// Roots on the upper half of a 9 cm sphere; each strand leaves along the normal and bends
// down under a pull toward -y, 25 cm long, with per-strand wobble from the seed.
Strands groom(int count, int points, std::uint64_t seed, double wobble) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g;
  Strands s;
  s.offsets.reserve(std::size_t(count) + 1);
  s.positions.reserve(std::size_t(count) * points);
  s.radius.reserve(std::size_t(count) * points);
  std::vector<glm::vec3> pts(static_cast<std::size_t>(points));
  const std::vector<float> radius(std::size_t(points), 0.004f);
  const double step = 25.0 / (points - 1);
  for (int i = 0; i < count; ++i) {
    const double phi = 2 * std::numbers::pi * u(rng), cy = u(rng);
    const double sy = std::sqrt(1 - cy * cy);
    const glm::dvec3 n(sy * std::cos(phi), cy, sy * std::sin(phi));
    glm::dvec3 p = 9.0 * n, d = n;
    for (int k = 0; k < points; ++k) {
      pts[std::size_t(k)] = glm::vec3(p);
      d = glm::normalize(d + glm::dvec3(0, -0.15, 0) + wobble * glm::dvec3(g(rng), g(rng), g(rng)));
      // Keep out of the head: fall along the sphere instead of into it.
      const glm::dvec3 next = p + d * step;
      p = glm::length(next) < 9.0 ? glm::normalize(next) * 9.0 : next;
    }
    s.add_strand(pts, radius);
  }
  return s;
}

const Strands& truth() {
  static const Strands s = groom(30000, 32, 1, 0.05);
  return s;
}
const Strands& rebuilt() {
  static const Strands s = groom(30000, 32, 2, 0.12);
  return s;
}

// A rebuilt groom twice as far out from the head (the volume of hair issue #12 complains of):
// many of its points lie centimetres from the truth, the distance search's worst case.
const Strands& puffy() {
  static const Strands s = [] {
    Strands p = groom(30000, 32, 3, 0.12);
    for (glm::vec3& v : p.positions) v *= 1.0f + 0.5f * std::max(0.0f, glm::length(v) - 9.0f) / 9.0f;
    return p;
  }();
  return s;
}

// Arg 0: truth against a close rebuilt groom; 1: against the puffy one.
void BM_CompareStrands(benchmark::State& state) {
  fidelity::VolumeCompareParams p;
  const Strands& other = state.range(0) == 0 ? rebuilt() : puffy();
  for (auto _ : state) {
    auto m = fidelity::compare_strands(truth(), other, p);
    if (!m) state.SkipWithError(m.error().message.c_str());
    benchmark::DoNotOptimize(m);
    state.counters["iou"] = m->occupancy_iou;
    state.counters["dir_deg"] = m->direction_error_deg;
    state.counters["t2r_cm"] = m->truth_to_rebuilt_cm;
    state.counters["r2t_cm"] = m->rebuilt_to_truth_cm;
  }
}
BENCHMARK(BM_CompareStrands)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_Occupancy(benchmark::State& state) {
  for (auto _ : state) {
    auto o = fidelity::occupy(truth(), 1.0, "bench");
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_Occupancy)->Unit(benchmark::kMillisecond)->UseRealTime();

// Arg: segments per bucket (SegmentIndex::build's per_bucket).
void BM_BuildIndex(benchmark::State& state) {
  for (auto _ : state) {
    auto ix = fidelity::SegmentIndex::build(rebuilt(), double(state.range(0)));
    benchmark::DoNotOptimize(ix);
  }
}
BENCHMARK(BM_BuildIndex)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMillisecond)->UseRealTime();

// Args: 0 truth points onto the rebuilt strands, 1 the other way, 2 the puffy groom's points
// onto the truth (many far queries); segments per bucket.
void BM_DistanceQueries(benchmark::State& state) {
  const int which = int(state.range(0));
  const Strands& onto = which == 0 ? rebuilt() : truth();
  const Strands& from = which == 0 ? truth() : which == 1 ? rebuilt() : puffy();
  const auto ix = fidelity::SegmentIndex::build(onto, double(state.range(1)));
  const auto pts = fidelity::sample_on_strands(from, 20000, 1);
  for (auto _ : state) {
    double sum = 0;
    for (const auto& q : pts) sum += ix.distance(q);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["bucket_cm"] = ix.bucket_size();
}
BENCHMARK(BM_DistanceQueries)->ArgsProduct({{0, 1, 2}, {6, 12, 24}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
