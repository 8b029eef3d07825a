#include "problem.h"

#include <algorithm>

#include "coif/core/parallel.h"

namespace coif::field::detail {

Problem build_problem(const volume::Volume& v) {
  const volume::Grid& g = v.grid;
  Problem p;
  p.grid = Padded(g.dims);
  const Padded& P = p.grid;
  p.diag.assign(P.count, 0);
  for (auto& r : p.rhs) r.assign(P.count, 0.0);

  const std::int64_t n = g.count();
  const std::int64_t sy = g.dims.x, sz = std::int64_t(g.dims.x) * g.dims.y;
  // Neighbour offsets in the unpadded grid, with their bounds tests.
  auto for_neighbours = [&](const glm::ivec3& c, auto&& f) {
    const std::int64_t idx = g.index(c);
    if (c.x > 0) f(idx - 1);
    if (c.x + 1 < g.dims.x) f(idx + 1);
    if (c.y > 0) f(idx - sy);
    if (c.y + 1 < g.dims.y) f(idx + sy);
    if (c.z > 0) f(idx - sz);
    if (c.z + 1 < g.dims.z) f(idx + sz);
  };

  // Free cells reachable from a constraint through free cells. The rest (pockets sealed off by
  // removed cells) have no data to interpolate: they are left out, and the fill step gives them
  // the nearest direction.
  std::vector<std::uint8_t> reached(n, 0);
  std::vector<std::int64_t> queue;
  for (std::int64_t i = 0; i < n; ++i) {
    if (!v.unknown(i)) continue;
    bool seed = false;
    for_neighbours(g.coords(i), [&](std::int64_t j) { seed |= v.constrained(j); });
    if (seed) { reached[i] = 1; queue.push_back(i); }
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    for_neighbours(g.coords(queue[head]), [&](std::int64_t j) {
      if (!reached[j] && v.unknown(j)) { reached[j] = 1; queue.push_back(j); }
    });
  }
  p.unknowns = std::int64_t(queue.size());
  std::int64_t free_cells = 0;
  for (std::int64_t i = 0; i < n; ++i) free_cells += v.unknown(i) ? 1 : 0;
  p.unreached = free_cells - p.unknowns;
  queue = {};

  parallel_for(0, g.dims.z, [&](std::int64_t kk) {
    const int k = int(kk);
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        const std::int64_t idx = g.index(i, j, k);
        if (!reached[idx]) continue;
        int d = 0;
        glm::dvec3 b(0.0);
        for_neighbours({i, j, k}, [&](std::int64_t nb) {
          if (reached[nb]) ++d;
          else if (v.constrained(nb)) { ++d; b += glm::dvec3(v.direction[nb]); }
        });
        const std::int64_t pi = P.at(i, j, k);
        p.diag[pi] = std::uint8_t(d);
        for (int c = 0; c < 3; ++c) p.rhs[c][pi] = b[c];
      }
  });
  return p;
}

void residual(const Problem& p, const double* b, const double* x, double* r) {
  const Padded& P = p.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  std::fill(r, r + P.count, 0.0);
  parallel_for(1, P.dims.z + 1, [&](std::int64_t k) {
    for (int j = 1; j <= P.dims.y; ++j) {
      const std::int64_t row = j * sy + k * sz;
      for (int i = 1; i <= P.dims.x; ++i) {
        const std::int64_t c = row + i;
        const int d = p.diag[c];
        if (d == 0) continue;
        r[c] = b[c] - (d * x[c] - (x[c - 1] + x[c + 1] + x[c - sy] + x[c + sy] + x[c - sz] +
                                   x[c + sz]));
      }
    }
  });
}

}  // namespace coif::field::detail
