// The field solve's benchmark (issue 4): the bench scene of tests/field/bench_scene.h (analytic
// head, neck and shoulders removed; scalp, skin and four guide surfaces as constraints), solved
// to a relative residual of 1e-6 on all three components.
//   FieldCold/Multigrid/N   cold one-off solve (solve_field), N^3 cells
//   FieldCold/Jacobi/100    the baseline: OpenNL's Jacobi-PCG on OpenNL's SparseMatrix
//   FieldWarm/100/1/-1      FieldSolver re-solve, warm from the last field, after moving one
//                           stroke (the curtain's middle spline pushed out 0.5 cm, flow turned 10 deg)
//   FieldWarm/100/2/-1      the same after perturbing a whole surface (curtain shifted 0.1 cm and
//                           its flow turned 3 degrees)
//   FieldWarm/100/1/M       the one-stroke edit with FieldOptions::local_margin = M (0: no local
//                           box solve before the global CG; -1 above: the default)
// Counters: iters (global CG iterations, all components), start_res (largest relative residual
// the global CG started from), box_cells / box_iters (the warm start's local solve), cpu_s (CPU
// seconds of all threads per solve: compare it when the machine is shared).
// Repetitions come from the command line (--benchmark_repetitions=5
// --benchmark_report_aggregates_only=true: medians; the CPU is shared with other builds, so one
// repetition is noisy). The summary at the end gives the speed-up and warm/cold ratio from the
// medians of this one run (or the single runs without repetitions).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "coif/core/parallel.h"
#include "coif/field/field_solve.h"
#include "field/bench_scene.h"

namespace {

using coif::field::FieldOptions;
using coif::field::FieldSolver;
using coif::field::FieldStats;
using coif::field::Preconditioner;

// 0: the scene; 1: one stroke moved (the curtain's middle spline pushed out 0.5 cm, its flow
// turned 10 degrees, fading over ~2 columns); 2: the whole curtain shifted 0.1 cm and turned 3 deg.
const coif::volume::Volume& scene(int n, int edit = 0) {
  static std::map<std::pair<int, int>, std::unique_ptr<coif::volume::Volume>> cache;
  if (!cache.count({n, edit})) {
    if (edit == 0 && n == 200) cache.clear();  // free the smaller scenes before the big one
    coif::test::SceneEdit e;
    if (edit == 1) e = {0.0, 0.0, 0.5, 10.0};
    if (edit == 2) e = {0.1, 3.0, 0.0, 0.0};
    cache[{n, edit}] = std::make_unique<coif::volume::Volume>(coif::test::bench_volume(n, e));
  }
  return *cache[{n, edit}];
}

// CPU seconds of the whole process (all threads), user + system: less sensitive than wall time
// to other jobs on a shared machine.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double max_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // kB on Linux
}

void report(benchmark::State& state, const FieldStats& st) {
  state.counters["iters"] = st.iterations[0] + st.iterations[1] + st.iterations[2];
  state.counters["max_res"] = std::max({st.residual[0], st.residual[1], st.residual[2]});
  state.counters["setup_s"] = st.setup_seconds;
  state.counters["solve_s"] = st.solve_seconds;
  state.counters["start_res"] = std::max({st.start_residual[0], st.start_residual[1],
                                          st.start_residual[2]});
  for (int c = 0; c < 3; ++c) {
    state.counters["iters_" + std::string(1, "xyz"[c])] = st.iterations[c];
    state.counters["start_" + std::string(1, "xyz"[c])] = st.start_residual[c];
  }
  state.counters["box_cells"] = double(st.local_cells);
  state.counters["box_iters"] = st.local_iterations;
  state.counters["unknowns"] = double(st.unknowns);
  state.counters["solver_MB"] = double(st.solver_bytes) / 1e6;
  state.counters["maxrss_MB"] = max_rss_mb();
  state.counters["threads"] = coif::thread_count();
  if (!st.converged) state.SkipWithError("did not converge");
}

void FieldCold(benchmark::State& state, Preconditioner pc) {
  const int n = int(state.range(0));
  const auto& v = scene(n);
  FieldOptions o;
  o.preconditioner = pc;
  o.max_iterations = 20000;
  FieldStats st;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    auto f = coif::field::solve_field(v, o, &st);
    cpu += cpu_seconds() - c0;
    if (!f) { state.SkipWithError(f.error().message.c_str()); return; }
    benchmark::DoNotOptimize(f->direction.data());
  }
  report(state, st);
  state.counters["cpu_s"] = cpu / double(state.iterations());
}

void FieldWarm(benchmark::State& state) {
  const int n = int(state.range(0));
  const auto& base = scene(n);
  const auto& moved = scene(n, int(state.range(1)));
  FieldOptions o;
  if (state.range(2) >= 0) o.local_margin = int(state.range(2));
  FieldSolver solver(o);
  FieldStats st;
  double cpu = 0;
  for (auto _ : state) {
    state.PauseTiming();
    (void)solver.solve(base);
    state.ResumeTiming();
    const double c0 = cpu_seconds();
    auto f = solver.solve(moved);
    cpu += cpu_seconds() - c0;
    if (!f) { state.SkipWithError(f.error().message.c_str()); return; }
    st = solver.stats();
    benchmark::DoNotOptimize(f->direction.data());
  }
  report(state, st);
  state.counters["cpu_s"] = cpu / double(state.iterations());
  state.counters["reused_setup"] = st.reused_setup;
}

// Order matters for maxrss (a process-wide peak): small grids first, the baseline last.
BENCHMARK_CAPTURE(FieldCold, Multigrid, Preconditioner::Multigrid)
    ->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(FieldWarm)->Args({100, 1, -1})->Args({100, 2, -1})->Args({100, 1, 0})->Args({100, 1, 8})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(FieldCold, Multigrid, Preconditioner::Multigrid)
    ->Arg(128)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(FieldCold, Jacobi, Preconditioner::Jacobi)
    ->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// Collects the medians for the summary.
class Summary : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_ms;
  std::map<std::string, std::map<std::string, double>> counters;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.aggregate_name == "median" || (r.repetitions <= 1 && r.aggregate_name.empty())) {
        median_ms[r.run_name.str()] = r.GetAdjustedRealTime();
        for (const auto& [k, c] : r.counters) counters[r.run_name.str()][k] = c.value;
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Summary summary;
  benchmark::RunSpecifiedBenchmarks(&summary);
  auto get = [&](const std::string& prefix) {
    for (const auto& [name, ms] : summary.median_ms)
      if (name.rfind(prefix, 0) == 0) return ms;
    return 0.0;
  };
  auto counter = [&](const std::string& prefix, const std::string& key) {
    for (const auto& [name, c] : summary.counters)
      if (name.rfind(prefix, 0) == 0 && c.count(key)) return c.at(key);
    return 0.0;
  };
  const double mg = get("FieldCold/Multigrid/100"), jac = get("FieldCold/Jacobi/100"),
               warm = get("FieldWarm/100/1/-1"), warm_all = get("FieldWarm/100/2/-1"),
               warm_plain = get("FieldWarm/100/1/0");
  std::printf("\nsummary (medians of this run, %d threads; targets: cold 100^3 <= 500 ms, warm "
              "after one stroke <= 30%% of cold):\n", coif::thread_count());
  if (mg > 0)
    std::printf("  multigrid cold 100^3: %.0f ms (%.0f ms CPU), %.0f CG iterations\n", mg,
                1e3 * counter("FieldCold/Multigrid/100", "cpu_s"),
                counter("FieldCold/Multigrid/100", "iters"));
  if (mg > 0 && jac > 0) std::printf("  Jacobi baseline: %.0f ms, multigrid %.1fx faster\n", jac, jac / mg);
  if (mg > 0 && warm > 0)
    std::printf("  warm re-solve after moving one stroke: %.0f ms = %.0f%% of cold (%.0f ms CPU); "
                "local box %.0f cells, %.0f box + %.0f global iterations from |r| = %.1e |b|\n",
                warm, 100 * warm / mg, 1e3 * counter("FieldWarm/100/1/-1", "cpu_s"),
                counter("FieldWarm/100/1/-1", "box_cells"),
                counter("FieldWarm/100/1/-1", "box_iters"), counter("FieldWarm/100/1/-1", "iters"),
                counter("FieldWarm/100/1/-1", "start_res"));
  if (mg > 0 && warm_plain > 0)
    std::printf("    without the box: %.0f ms = %.0f%% of cold, %.0f iterations from |r| = %.1e |b|\n",
                warm_plain, 100 * warm_plain / mg, counter("FieldWarm/100/1/0", "iters"),
                counter("FieldWarm/100/1/0", "start_res"));
  if (mg > 0 && warm_all > 0)
    std::printf("  warm re-solve after perturbing a whole surface: %.0f ms = %.0f%% of cold\n",
                warm_all, 100 * warm_all / mg);
  benchmark::Shutdown();
  return 0;
}
