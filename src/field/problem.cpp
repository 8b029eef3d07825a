#include "problem.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "coif/core/parallel.h"

namespace coif::field::detail {

Problem build_problem(const volume::Volume& v, Problem reuse, const SoftTargets* soft) {
  const volume::Grid& g = v.grid;
  Problem p = std::move(reuse);
  p.grid = Padded(g.dims);
  const Padded& P = p.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  const std::int64_t offsets[6] = {1, -1, sy, -sy, sz, -sz};

  // Per padded cell: 0 ghost or removed, 1 free, 2 constrained, then 3 = free and reached. Ghosts
  // make every neighbour lookup a plain offset.
  enum : std::uint8_t { kWall = 0, kFree = 1, kFixed = 2, kReached = 3 };
  std::vector<std::uint8_t> code(size_t(P.count), kWall);
  parallel_for(0, g.dims.z, [&](std::int64_t k) {
    for (int j = 0; j < g.dims.y; ++j) {
      const std::int64_t src = g.index(0, j, int(k)), dst = P.at(0, j, int(k));
      for (int i = 0; i < g.dims.x; ++i)
        code[dst + i] = v.unknown(src + i) ? kFree : v.constrained(src + i) ? kFixed : kWall;
    }
  });
  // Soft targets on unknowns: their padded index and their weight (a repeated cell sums).
  const bool screened = soft != nullptr && !soft->cells.empty();
  p.screen.clear();
  if (screened) p.screen.assign(size_t(P.count), 0.0);
  std::vector<std::int64_t> soft_seeds;
  if (screened) {
    for (size_t q = 0; q < soft->cells.size(); ++q) {
      const std::int64_t idx = soft->cells[q];
      if (idx < 0 || idx >= g.count() || !v.unknown(idx) || !(soft->weight[q] > 0)) continue;
      const glm::ivec3 c = g.coords(idx);
      const std::int64_t pc = P.at(c.x, c.y, c.z);
      if (p.screen[size_t(pc)] == 0) soft_seeds.push_back(pc);
      p.screen[size_t(pc)] += double(soft->weight[q]);
    }
  }

  // Free cells reachable from a constraint through free cells. The rest (pockets sealed off by
  // removed cells) have no data to interpolate: they are left out, and the fill step gives them
  // the nearest direction.
  // Seeds (free cells next to a constraint) found per slab in parallel, then queued in scan
  // order; only kFixed is tested while seeding, and no cell becomes kFixed, so marking the
  // seeds afterwards gives the serial scan's result.
  std::vector<std::vector<std::int64_t>> slab_seeds(size_t(g.dims.z));
  std::vector<std::int64_t> slab_free(size_t(g.dims.z), 0);
  parallel_for(1, g.dims.z + 1, [&](std::int64_t k) {
    std::vector<std::int64_t>& seeds = slab_seeds[size_t(k - 1)];
    std::int64_t nfree = 0;
    for (std::int64_t j = 1; j <= g.dims.y; ++j)
      for (std::int64_t c = k * sz + j * sy + 1, end = c + g.dims.x; c < end; ++c) {
        if (code[c] != kFree) continue;
        ++nfree;
        for (std::int64_t o : offsets)
          if (code[c + o] == kFixed) {
            seeds.push_back(c);
            break;
          }
      }
    slab_free[size_t(k - 1)] = nfree;
  });
  std::vector<std::int64_t> queue;
  std::int64_t free_cells = 0;
  for (std::int64_t f : slab_free) free_cells += f;
  queue.reserve(size_t(free_cells));
  for (auto& seeds : slab_seeds) {
    for (std::int64_t c : seeds) code[c] = kReached;
    queue.insert(queue.end(), seeds.begin(), seeds.end());
    seeds = {};
  }
  // Soft-target cells are data too: pockets they reach are solved, not filled.
  for (std::int64_t c : soft_seeds)
    if (code[c] == kFree) {
      code[c] = kReached;
      queue.push_back(c);
    }
  for (size_t head = 0; head < queue.size(); ++head) {
    const std::int64_t c = queue[head];
    for (std::int64_t o : offsets)
      if (code[c + o] == kFree) {
        code[c + o] = kReached;
        queue.push_back(c + o);
      }
  }
  p.unknowns = std::int64_t(queue.size());
  p.unreached = free_cells - p.unknowns;
  queue = {};

  p.diag.assign(size_t(P.count), 0);
  for (auto& r : p.rhs) r.assign(size_t(P.count), 0.0);
  parallel_for(0, g.dims.z, [&](std::int64_t kk) {
    const int k = int(kk);
    for (int j = 0; j < g.dims.y; ++j) {
      const std::int64_t row = P.at(0, j, k);
      for (int i = 0; i < g.dims.x; ++i) {
        const std::int64_t c = row + i;
        if (code[c] != kReached) continue;
        int d = 0;
        glm::dvec3 b(0.0);
        for (std::int64_t o : offsets) {
          const std::uint8_t n = code[c + o];
          if (n == kReached) {
            ++d;
          } else if (n == kFixed) {
            ++d;
            // Back from padded to volume index: the neighbour's unpadded coordinates.
            const std::int64_t q = c + o;
            const int qk = int(q / sz) - 1, qj = int((q % sz) / sy) - 1, qi = int(q % sy) - 1;
            b += glm::dvec3(v.direction[g.index(qi, qj, qk)]);
          }
        }
        p.diag[c] = std::uint8_t(d);
        for (int comp = 0; comp < 3; ++comp) p.rhs[comp][c] = b[comp];
        if (d == 0 && screened) {
          // An isolated soft cell (no unknown or constrained neighbour): still an unknown, but
          // diag 0 marks non-unknowns everywhere, so it keeps only its target. Rare (a lone
          // free cell between walls); its screen is dropped so the operator stays consistent.
          p.screen[size_t(c)] = 0;
        }
      }
    }
  });
  if (screened) {
    for (size_t q = 0; q < soft->cells.size(); ++q) {
      const std::int64_t idx = soft->cells[q];
      if (idx < 0 || idx >= g.count() || !v.unknown(idx) || !(soft->weight[q] > 0)) continue;
      const glm::ivec3 cc = g.coords(idx);
      const std::int64_t pc = P.at(cc.x, cc.y, cc.z);
      if (p.diag[size_t(pc)] == 0) continue;
      const glm::dvec3 t = glm::dvec3(soft->direction[q]) * double(soft->weight[q]);
      for (int comp = 0; comp < 3; ++comp) p.rhs[comp][size_t(pc)] += t[comp];
    }
  }
  return p;
}

void residual(const Problem& p, const double* b, const double* x, double* r) {
  const Padded& P = p.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  std::fill(r, r + P.count, 0.0);  // ghosts
  parallel_for(1, P.dims.z + 1, [&](std::int64_t k) {
    for (int j = 1; j <= P.dims.y; ++j) {
      const std::int64_t row = j * sy + k * sz;
      const double* xr = x + row;
      const std::uint8_t* dr = p.diag.data() + row;
      for (int i = 1; i <= P.dims.x; ++i) {
        // Branch-free (min(d, 1) is the unknown mask) so that the loop vectorizes.
        const int d = dr[i];
        const double s = xr[i - 1] + xr[i + 1] + xr[i - sy] + xr[i + sy] + xr[i - sz] + xr[i + sz];
        r[row + i] = double(std::min(d, 1)) * (b[row + i] - (double(d) * xr[i] - s));
      }
      if (!p.screen.empty()) {
        const double* wr = p.screen.data() + row;
        for (int i = 1; i <= P.dims.x; ++i) r[row + i] -= wr[i] * xr[i];
      }
    }
  });
}

void residual_norms(const Problem& p, const double* const x[3], double r_norm[3],
                    double b_norm[3]) {
  const Padded& P = p.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  // Per slab: squared residual and rhs norms of the three components.
  std::vector<std::array<double, 6>> partial(size_t(P.dims.z + 2), std::array<double, 6>{});
  parallel_for(1, P.dims.z + 1, [&](std::int64_t k) {
    std::array<double, 6> acc{};
    std::vector<double> rr(size_t(P.dims.x + 2));
    for (int j = 1; j <= P.dims.y; ++j) {
      const std::int64_t row = j * sy + k * sz;
      const std::uint8_t* dr = p.diag.data() + row;
      for (int c = 0; c < 3; ++c) {
        const double* br = p.rhs[c].data() + row;
        double sb = 0, sr = 0;
        for (int i = 1; i <= P.dims.x; ++i) sb += br[i] * br[i];
        if (x[c] != nullptr) {
          const double* xr = x[c] + row;
          // Branch-free like residual() so that it vectorizes; squares summed in a second loop.
          for (int i = 1; i <= P.dims.x; ++i) {
            const int d = dr[i];
            const double s =
                xr[i - 1] + xr[i + 1] + xr[i - sy] + xr[i + sy] + xr[i - sz] + xr[i + sz];
            rr[size_t(i)] = double(std::min(d, 1)) * (br[i] - (double(d) * xr[i] - s));
          }
          if (!p.screen.empty()) {
            const double* wr = p.screen.data() + row;
            for (int i = 1; i <= P.dims.x; ++i) rr[size_t(i)] -= wr[i] * xr[i];
          }
          for (int i = 1; i <= P.dims.x; ++i) sr += rr[size_t(i)] * rr[size_t(i)];
        } else {
          sr = sb;
        }
        acc[size_t(c)] += sr;
        acc[size_t(3 + c)] += sb;
      }
    }
    partial[size_t(k)] = acc;
  });
  std::array<double, 6> total{};
  for (const auto& a : partial)
    for (size_t q = 0; q < 6; ++q) total[q] += a[q];
  for (int c = 0; c < 3; ++c) {
    r_norm[c] = std::sqrt(total[size_t(c)]);
    b_norm[c] = std::sqrt(total[size_t(3 + c)]);
  }
}

}  // namespace coif::field::detail
