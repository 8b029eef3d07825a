#pragma once
// Parallel loops through OpenMP (no hand-made thread pool). Header templates so the loop body
// inlines; OpenMP's flags reach every target that links coif::core.
#include <cstdint>

#include <omp.h>

namespace coif {

/// Number of threads a parallel loop uses.
int thread_count();

/// Calls body(i) for every i in [begin, end) across threads, statically scheduled: best for
/// uniform work such as voxel sweeps. body must be safe to run concurrently for distinct i.
template <class Body>
void parallel_for(std::int64_t begin, std::int64_t end, Body&& body) {
#pragma omp parallel for schedule(static)
  for (std::int64_t i = begin; i < end; ++i) body(i);
}

/// As parallel_for, but hands out chunks dynamically: for uneven work such as growing strands
/// of different lengths.
template <class Body>
void parallel_for_dynamic(std::int64_t begin, std::int64_t end, Body&& body,
                          int chunk = 64) {
#pragma omp parallel for schedule(dynamic, chunk)
  for (std::int64_t i = begin; i < end; ++i) body(i);
}

/// OpenMP reads OMP_WAIT_POLICY once, when libgomp loads, before main() runs. Its default
/// busy-wait makes loops up to 10x slower on small shared-core machines, so main() calls this
/// first: if the variable is unset it sets "passive" and re-executes the program with the same
/// arguments (returning only if that fails). A user's own setting is left alone.
void ensure_passive_omp_wait_policy(char** argv);

}  // namespace coif
