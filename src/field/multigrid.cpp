#include "multigrid.h"

#include <algorithm>
#include <cmath>

#include "coif/core/log.h"
#include "coif/core/parallel.h"

namespace coif::field::detail {

struct Multigrid::Level {
  Padded grid;
  // Per padded cell: face weights to the +x, +y, +z neighbour, lumped Dirichlet term, diagonal
  // and its inverse (0 at inactive cells, which keeps them at 0 through every sweep).
  std::vector<float> wx, wy, wz, dir, diag, inv;
  mutable std::vector<float> x, b;
  bool parallel = false;
};

namespace {

// 1/d for the fine level's small integer diagonals; 1/0 := 0 keeps non-unknowns at zero.
constexpr double kInv[8] = {0.0, 1.0, 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 5, 1.0 / 6, 1.0 / 7};

template <class F>
void slabs(bool parallel, std::int64_t k0, std::int64_t k1, F&& f) {
  if (parallel) parallel_for(k0, k1, f);
  else for (std::int64_t k = k0; k < k1; ++k) f(k);
}

// First i in row (j, k) of colour `colour` (padded coordinates).
inline int first_of_colour(std::int64_t j, std::int64_t k, int colour) {
  return 1 + int(((1 + j + k) ^ colour) & 1);
}

// Builds coarse level `c` (dims already set) from a finer level given by accessors for its +x,
// +y, +z face weights and lumped Dirichlet term at a padded index: the Galerkin product with
// piecewise-constant transfer, scaled by `scale`.
template <class WX, class WY, class WZ, class DIR>
void galerkin(const Padded& f, WX&& wx, WY&& wy, WZ&& wz, DIR&& dir, double scale,
              bool parallel, std::vector<float>& cwx, std::vector<float>& cwy,
              std::vector<float>& cwz, std::vector<float>& cdir, std::vector<float>& cdiag,
              std::vector<float>& cinv, const Padded& c) {
  for (auto* v : {&cwx, &cwy, &cwz, &cdir, &cdiag, &cinv}) v->assign(c.count, 0.0f);
  slabs(parallel, 0, c.dims.z, [&](std::int64_t K) {
    for (int J = 0; J < c.dims.y; ++J)
      for (int I = 0; I < c.dims.x; ++I) {
        double sx = 0, sy = 0, sz = 0, sd = 0;
        for (int dz = 0; dz < 2; ++dz)
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int i = 2 * I + dx, j = 2 * J + dy, k = 2 * int(K) + dz;
              if (i >= f.dims.x || j >= f.dims.y || k >= f.dims.z) continue;
              const std::int64_t fi = f.at(i, j, k);
              sd += dir(fi);
              // Only the +face of the upper child crosses into the next coarse cell.
              if (dx == 1) sx += wx(fi);
              if (dy == 1) sy += wy(fi);
              if (dz == 1) sz += wz(fi);
            }
        const std::int64_t ci = c.at(I, J, int(K));
        cwx[ci] = float(scale * sx);
        cwy[ci] = float(scale * sy);
        cwz[ci] = float(scale * sz);
        cdir[ci] = float(scale * sd);
      }
  });
  // Edge case: a fine axis of one cell stays one cell, and the child's +face (to the ghost) is 0.
  slabs(parallel, 1, c.dims.z + 1, [&](std::int64_t k) {
    for (int j = 1; j <= c.dims.y; ++j)
      for (int i = 1; i <= c.dims.x; ++i) {
        const std::int64_t ci = i + c.sy * j + c.sz * k;
        const double d = double(cdir[ci]) + cwx[ci] + cwx[ci - 1] + cwy[ci] + cwy[ci - c.sy] +
                         cwz[ci] + cwz[ci - c.sz];
        cdiag[ci] = float(d);
        cinv[ci] = d > 0 ? float(1.0 / d) : 0.0f;
      }
  });
}

}  // namespace

Multigrid::~Multigrid() = default;

Multigrid::Multigrid(const Problem& problem, const MultigridOptions& options)
    : fine_(problem), options_(options) {
  const Padded& F = problem.grid;
  if (!problem.screen.empty()) {
    // The fine smoother's inverse diagonal 1 / (d + w) (kInv covers only integer d).
    fine_inv_.assign(size_t(F.count), 0.0);
    for (std::int64_t i = 0; i < F.count; ++i)
      if (problem.diag[size_t(i)])
        fine_inv_[size_t(i)] = 1.0 / (double(problem.diag[size_t(i)]) + problem.screen[size_t(i)]);
  }
  const std::uint8_t* d = problem.diag.data();
  const std::int64_t fsy = F.sy, fsz = F.sz;
  glm::ivec3 dims = F.dims;
  auto cells = [](glm::ivec3 v) { return std::int64_t(v.x) * v.y * v.z; };
  while ((cells(dims) > options.coarsest_cells || coarse_.empty()) &&
         (dims.x > 1 || dims.y > 1 || dims.z > 1)) {
    dims = (dims + 1) / 2;
    auto level = std::make_unique<Level>();
    level->grid = Padded(dims);
    level->parallel = cells(dims) >= options.parallel_coarse_cells;
    const bool par_src = coarse_.empty() ? cells(F.dims) >= options.parallel_cells
                                         : coarse_.back()->parallel;
    Level& c = *level;
    if (coarse_.empty()) {
      auto wx = [&](std::int64_t i) { return (d[i] && d[i + 1]) ? 1.0 : 0.0; };
      auto wy = [&](std::int64_t i) { return (d[i] && d[i + fsy]) ? 1.0 : 0.0; };
      auto wz = [&](std::int64_t i) { return (d[i] && d[i + fsz]) ? 1.0 : 0.0; };
      // The screened term (soft targets) is one more diagonal coupling to fixed data, so it
      // is restricted exactly like the lumped Dirichlet term: dropping it would leave coarse
      // levels blind to the targets and cost iterations.
      const double* ws = problem.screen.empty() ? nullptr : problem.screen.data();
      auto dir = [&](std::int64_t i) {
        if (!d[i]) return 0.0;
        const int nb = (d[i - 1] != 0) + (d[i + 1] != 0) + (d[i - fsy] != 0) +
                       (d[i + fsy] != 0) + (d[i - fsz] != 0) + (d[i + fsz] != 0);
        return double(d[i] - nb) + (ws != nullptr ? ws[i] : 0.0);
      };
      galerkin(F, wx, wy, wz, dir, options.coarse_scale, par_src || c.parallel, c.wx, c.wy, c.wz,
               c.dir, c.diag, c.inv, c.grid);
    } else {
      const Level& f = *coarse_.back();
      galerkin(f.grid, [&](std::int64_t i) { return double(f.wx[i]); },
               [&](std::int64_t i) { return double(f.wy[i]); },
               [&](std::int64_t i) { return double(f.wz[i]); },
               [&](std::int64_t i) { return double(f.dir[i]); }, options.coarse_scale,
               f.parallel, c.wx, c.wy, c.wz, c.dir, c.diag, c.inv, c.grid);
    }
    c.x.assign(c.grid.count, 0.0f);
    c.b.assign(c.grid.count, 0.0f);
    coarse_.push_back(std::move(level));
  }
  if (coarse_.empty()) return;
  // The coarsest level is solved exactly: the symmetric V-cycle needs an exact (or symmetric)
  // coarse solve, and a few hundred cells factor in microseconds.
  const Level& L = *coarse_.back();
  const Padded& G = L.grid;
  std::vector<int> active(G.count, -1);
  for (std::int64_t i = 0; i < G.count; ++i)
    if (L.inv[i] > 0) {
      active[i] = int(coarsest_cells_.size());
      coarsest_cells_.push_back(i);
    }
  const size_t n = coarsest_cells_.size();
  std::vector<double> a(n * n, 0.0);
  for (size_t r = 0; r < n; ++r) {
    const std::int64_t i = coarsest_cells_[r];
    a[r * n + r] = L.diag[i];
    const std::int64_t nbs[6] = {i + 1, i - 1, i + G.sy, i - G.sy, i + G.sz, i - G.sz};
    const float ws[6] = {L.wx[i], L.wx[i - 1], L.wy[i], L.wy[i - G.sy], L.wz[i], L.wz[i - G.sz]};
    for (int q = 0; q < 6; ++q)
      if (ws[q] != 0 && active[nbs[q]] >= 0) a[r * n + size_t(active[nbs[q]])] -= ws[q];
  }
  for (size_t j = 0; j < n; ++j) {
    double s = a[j * n + j];
    for (size_t k = 0; k < j; ++k) s -= a[j * n + k] * a[j * n + k];
    if (!(s > 0)) {
      // Cannot happen for a reached problem (every aggregate touches a constraint); keep going
      // with a tiny pivot rather than produce NaNs.
      log::warning("field solve: coarsest multigrid level is singular at row {}", j);
      s = 1e-12;
    }
    const double l = std::sqrt(s);
    a[j * n + j] = l;
    for (size_t i = j + 1; i < n; ++i) {
      double t = a[i * n + j];
      for (size_t k = 0; k < j; ++k) t -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = t / l;
    }
  }
  cholesky_ = std::move(a);
  coarsest_work_.assign(n, 0.0);
}

std::uint64_t Multigrid::memory_bytes() const {
  std::uint64_t bytes = (cholesky_.size() + fine_inv_.size()) * sizeof(double);
  for (const auto& l : coarse_) bytes += std::uint64_t(l->grid.count) * 8 * sizeof(float);
  return bytes;
}

// One colour's Gauss-Seidel update of fine slab k (padded index).
// `inv` is the screened inverse diagonal 1 / (d + w), or null (no soft targets: kInv[d]).
static inline void fine_slab(const Padded& P, const std::uint8_t* d, const double* r, double* z,
                             std::int64_t k, int colour, bool from_zero,
                             const double* inv = nullptr) {
  const std::int64_t sy = P.sy, sz = P.sz;
  for (std::int64_t j = 1; j <= P.dims.y; ++j) {
    const std::int64_t row = j * sy + k * sz;
    const std::int64_t i0 = first_of_colour(j, k, colour);
    if (inv != nullptr) {
      for (std::int64_t i = i0; i <= P.dims.x; i += 2) {
        const std::int64_t c = row + i;
        z[c] = inv[c] * (from_zero ? r[c]
                                   : r[c] + z[c - 1] + z[c + 1] + z[c - sy] + z[c + sy] +
                                         z[c - sz] + z[c + sz]);
      }
      continue;
    }
    if (from_zero) {
      // The other colour is still zero: nothing to gather.
      for (std::int64_t i = i0; i <= P.dims.x; i += 2) z[row + i] = kInv[d[row + i]] * r[row + i];
      continue;
    }
    for (std::int64_t i = i0; i <= P.dims.x; i += 2) {
      const std::int64_t c = row + i;
      z[c] = kInv[d[c]] * (r[c] + z[c - 1] + z[c + 1] + z[c - sy] + z[c + sy] + z[c - sz] +
                           z[c + sz]);
    }
  }
}

void Multigrid::smooth_fine_pair(const double* r, double* z, int first, bool from_zero) const {
  // A half-sweep of colour `first`, then one of the other colour, pipelined over z slabs: slab
  // k - 1 of the second colour needs only slabs k - 2 .. k of the first, so both run in one pass
  // over memory (three slabs stay in cache). Threads take contiguous chunks of >= 2 slabs; a
  // chunk's first and last slabs of the first colour are done before the pipelines start, which
  // is all a neighbouring chunk reads. Results equal two separate half-sweeps exactly.
  const Padded& P = fine_.grid;
  const std::uint8_t* d = fine_.diag.data();
  const double* inv = fine_inv_.empty() ? nullptr : fine_inv_.data();
  const int second = first ^ 1;
  const std::int64_t nz = P.dims.z;
  const bool parallel = P.dims.x * std::int64_t(P.dims.y) * nz >= options_.parallel_cells;
  const std::int64_t chunks = std::max<std::int64_t>(
      1, std::min<std::int64_t>(parallel ? thread_count() : 1, nz / 2));
  if (nz < 2) {
    fine_slab(P, d, r, z, 1, first, from_zero, inv);
    fine_slab(P, d, r, z, 1, second, false, inv);
    return;
  }
  auto bounds = [&](std::int64_t c, std::int64_t& k0, std::int64_t& k1) {
    k0 = 1 + c * nz / chunks;
    k1 = 1 + (c + 1) * nz / chunks;
  };
  auto ends = [&](std::int64_t c) {
    std::int64_t k0, k1;
    bounds(c, k0, k1);
    fine_slab(P, d, r, z, k0, first, from_zero, inv);
    fine_slab(P, d, r, z, k1 - 1, first, from_zero, inv);
  };
  auto pipeline = [&](std::int64_t c) {
    std::int64_t k0, k1;
    bounds(c, k0, k1);
    for (std::int64_t k = k0 + 1; k <= k1 - 2; ++k) {
      fine_slab(P, d, r, z, k, first, from_zero, inv);
      fine_slab(P, d, r, z, k - 1, second, false, inv);
    }
    if (k1 - 2 >= k0) fine_slab(P, d, r, z, k1 - 2, second, false, inv);
    fine_slab(P, d, r, z, k1 - 1, second, false, inv);
  };
  if (chunks == 1) {
    ends(0);
    pipeline(0);
  } else {
    parallel_for(0, chunks, ends);
    parallel_for(0, chunks, pipeline);
  }
}

// Runs three per-slab stages over slabs 1..nz, each reading the previous one's results on slabs
// k - 1 .. k + 1 only, in one pass over memory: on slab k the first, on k - 1 the second, on
// k - 2 the third (their slabs are still in cache). With several chunks, threads take contiguous
// chunks of slabs aligned to pairs (so a coarse slab's right-hand side is written by one thread
// per phase); the stages on a chunk's end slabs depend on the neighbouring chunks and run in
// phases around the pipelines:
//   1. `pre(k0, k1)`, then the first stage on both end slabs;  2. the pipeline (all the second
//   stage, the first and third on the interior);  3. the third stage on both end slabs.
// The results equal the stages run one after the other over the whole grid. `chunks` is capped
// so that every chunk has at least three slabs.
template <class Pre, class S1, class S2, class S3>
void pipelined_slabs(std::int64_t nz, std::int64_t chunks, Pre&& pre, S1&& s1, S2&& s2,
                     S3&& s3) {
  const std::int64_t halves = (nz + 1) / 2;
  chunks = std::max<std::int64_t>(1, std::min<std::int64_t>(chunks, halves / 2));
  if (chunks == 1) {
    pre(std::int64_t(1), nz + 1);
    for (std::int64_t k = 1; k <= nz + 2; ++k) {
      if (k <= nz) s1(k);
      if (k - 1 >= 1 && k - 1 <= nz) s2(k - 1);
      if (k - 2 >= 1) s3(k - 2);
    }
    return;
  }
  auto bounds = [&](std::int64_t c, std::int64_t& k0, std::int64_t& k1) {
    k0 = 1 + 2 * (c * halves / chunks);
    k1 = 1 + std::min(nz, 2 * ((c + 1) * halves / chunks));
  };
  auto phase1 = [&](std::int64_t c) {
    std::int64_t k0, k1;
    bounds(c, k0, k1);
    pre(k0, k1);
    s1(k0);
    s1(k1 - 1);
  };
  auto phase2 = [&](std::int64_t c) {
    std::int64_t k0, k1;
    bounds(c, k0, k1);
    std::int64_t n2 = k0, n3 = k0 + 1;   // next slab of the second and third stage
    for (std::int64_t k = k0 + 1; k <= k1 - 2; ++k) {
      s1(k);
      for (; n2 <= k - 1; ++n2) s2(n2);
      for (; n3 <= n2 - 2 && n3 <= k1 - 2; ++n3) s3(n3);
    }
    for (; n2 <= k1 - 1; ++n2) s2(n2);
    for (; n3 <= k1 - 2; ++n3) s3(n3);
  };
  auto phase3 = [&](std::int64_t c) {
    std::int64_t k0, k1;
    bounds(c, k0, k1);
    s3(k0);
    s3(k1 - 1);
  };
#pragma omp parallel
  {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    for (std::int64_t c = t; c < chunks; c += nt) phase1(c);
#pragma omp barrier
    for (std::int64_t c = t; c < chunks; c += nt) phase2(c);
#pragma omp barrier
    for (std::int64_t c = t; c < chunks; c += nt) phase3(c);
  }
}

// Prolongation of the coarse correction into the cells of `colour` of fine slab k (padded):
// z += e(parent) at unknowns. Only these cells need it when a sweep of the other colour comes
// next: that sweep reads them and overwrites its own cells without reading them.
static inline void prolong_slab(const Padded& F, const Padded& C, const std::uint8_t* d,
                                const float* cx, double* z, std::int64_t k, int colour) {
  for (std::int64_t j = 1; j <= F.dims.y; ++j) {
    const std::int64_t row = j * F.sy + k * F.sz;
    const float* cr = cx + C.at(0, int(j - 1) / 2, int(k - 1) / 2);
    for (std::int64_t i = first_of_colour(j, k, colour); i <= F.dims.x; i += 2)
      z[row + i] += double(std::min<int>(d[row + i], 1)) * double(cr[(i - 1) / 2]);
  }
}

// Adds fine slab k's residuals at cells of `colour` to the coarse right-hand side (the cells of
// the other colour were just solved for: their residual is zero). Each coarse cell gets one sum
// per fine slab; two slabs add onto a zeroed value, which is exact in either order, so the
// result does not depend on which thread adds first.
static inline void restrict_slab(const Padded& F, const Padded& C, const std::uint8_t* d,
                                 const double* r, const double* z, float* cb, std::int64_t k,
                                 int colour, const double* w = nullptr) {
  const std::int64_t sy = F.sy, sz = F.sz;
  const int kk = int(k - 1);
  for (int J = 0; J < C.dims.y; ++J) {
    float* out = cb + C.at(0, J, kk / 2);
    const int j0 = 2 * J, j1 = 2 * J + 1;
    const bool two = j1 < F.dims.y;
    const std::int64_t row0 = F.at(0, j0, kk), row1 = two ? F.at(0, j1, kk) : row0;
    const int c0 = (j0 + 1 + kk + 1 + 1 + colour) & 1, c1 = (j1 + 1 + kk + 1 + 1 + colour) & 1;
    for (int I = 0; I < C.dims.x; ++I) {
      auto res = [&](std::int64_t f) {
        const double dd = double(d[f]) + (w != nullptr ? w[f] : 0.0);
        const double v = r[f] - (dd * z[f] - (z[f - 1] + z[f + 1] + z[f - sy] + z[f + sy] +
                                               z[f - sz] + z[f + sz]));
        return d[f] ? v : 0.0;
      };
      double s = res(row0 + 2 * I + c0);
      if (two) s += res(row1 + 2 * I + c1);
      out[I] += float(s);
    }
  }
}

void Multigrid::pipeline_fine(const double* r, double* z, Stage first, Stage second,
                              Stage third, int colour_a, Level* coarse,
                              const PassExtras& extra) const {
  // The fine level's stages, scheduled by pipelined_slabs.
  const Padded& P = fine_.grid;
  const Padded* C = coarse != nullptr ? &coarse->grid : nullptr;
  const std::uint8_t* d = fine_.diag.data();
  const double* inv = fine_inv_.empty() ? nullptr : fine_inv_.data();
  const double* w = fine_.screen.empty() ? nullptr : fine_.screen.data();
  const int colour_b = colour_a ^ 1;
  const std::int64_t nz = P.dims.z;
  const bool parallel = P.dims.x * std::int64_t(P.dims.y) * nz >= options_.parallel_cells;
  const std::int64_t chunks = parallel ? thread_count() : 1;
  const std::int64_t slab_cells = P.sz;
  auto run = [&](Stage s, std::int64_t k) {
    if (s == first && extra.update_src != nullptr) {
      // The caller's pending r += a u, applied to slab k before any stage reads it there (the
      // first stage is the first to touch a slab; the later ones read r only on their own).
      double* rk = extra.update_r + k * slab_cells;
      const double* uk = extra.update_src + k * slab_cells;
      const double a = extra.update_a;
      for (std::int64_t i = 0; i < slab_cells; ++i) rk[i] += a * uk[i];
    }
    switch (s) {
      case Stage::SweepFromZeroA: fine_slab(P, d, r, z, k, colour_a, true, inv); break;
      case Stage::SweepA: fine_slab(P, d, r, z, k, colour_a, false, inv); break;
      case Stage::SweepB: fine_slab(P, d, r, z, k, colour_b, false, inv); break;
      case Stage::ProlongB: prolong_slab(P, *C, d, coarse->x.data(), z, k, colour_b); break;
      case Stage::RestrictA:
        restrict_slab(P, *C, d, r, z, coarse->b.data(), k, colour_a, w);
        break;
    }
    if (s == third && extra.dot_rz != nullptr) {
      // dot(r, z) and dot(r, r) of slab k while it is in cache (z is final on slab k once the
      // third stage ran there). Non-unknowns and ghosts are 0 in both.
      const double* rk = r + k * slab_cells;
      const double* zk = z + k * slab_cells;
      double rz0 = 0, rz1 = 0, rr0 = 0, rr1 = 0;
      std::int64_t i = 0;
      for (; i + 2 <= slab_cells; i += 2) {
        rz0 += rk[i] * zk[i];
        rz1 += rk[i + 1] * zk[i + 1];
        rr0 += rk[i] * rk[i];
        rr1 += rk[i + 1] * rk[i + 1];
      }
      for (; i < slab_cells; ++i) {
        rz0 += rk[i] * zk[i];
        rr0 += rk[i] * rk[i];
      }
      extra.dot_rz[k] = rz0 + rz1;
      extra.dot_rr[k] = rr0 + rr1;
    }
  };
  auto pre = [&](std::int64_t k0, std::int64_t k1) {
    if (third != Stage::RestrictA) return;
    // This chunk's coarse slabs start from zero (restrict_slab adds).
    const std::int64_t K0 = (k0 - 1) / 2 + 1, K1 = (k1 - 2) / 2 + 2;
    std::fill(coarse->b.begin() + K0 * C->sz, coarse->b.begin() + K1 * C->sz, 0.0f);
  };
  pipelined_slabs(nz, chunks, pre, [&](std::int64_t k) { run(first, k); },
                  [&](std::int64_t k) { run(second, k); }, [&](std::int64_t k) { run(third, k); });
}

void Multigrid::smooth_coarse(const Level& l, int colour) const {
  const Padded& P = l.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  float* x = l.x.data();
  const float* b = l.b.data();
  const float *wx = l.wx.data(), *wy = l.wy.data(), *wz = l.wz.data(), *inv = l.inv.data();
  slabs(l.parallel, 1, P.dims.z + 1, [&](std::int64_t k) {
    for (std::int64_t j = 1; j <= P.dims.y; ++j) {
      const std::int64_t row = j * sy + k * sz;
      for (std::int64_t i = first_of_colour(j, k, colour); i <= P.dims.x; i += 2) {
        const std::int64_t c = row + i;
        x[c] = inv[c] * (b[c] + wx[c] * x[c + 1] + wx[c - 1] * x[c - 1] + wy[c] * x[c + sy] +
                         wy[c - sy] * x[c - sy] + wz[c] * x[c + sz] + wz[c - sz] * x[c - sz]);
      }
    }
  });
}

void Multigrid::restrict_fine(const double* r, const double* z, Level& c) const {
  const Padded& F = fine_.grid;
  const Padded& C = c.grid;
  const std::uint8_t* d = fine_.diag.data();
  const double* w = fine_.screen.empty() ? nullptr : fine_.screen.data();
  const std::int64_t sy = F.sy, sz = F.sz;
  float* cb = c.b.data();
  // Called right after a black sweep, which leaves a zero residual at every black cell (each was
  // just solved for with its red neighbours fixed): only red residuals are summed. Streams whole
  // fine rows (the four under one coarse row); each pair of fine cells, one red and one black,
  // maps to one coarse cell. A red cell past an odd row's end is a ghost (diag 0).
  slabs(c.parallel || F.count >= options_.parallel_cells, 0, C.dims.z, [&](std::int64_t K) {
    for (int J = 0; J < C.dims.y; ++J) {
      float* out = cb + C.at(0, J, int(K));
      bool first = true;
      for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy) {
          const int j = 2 * J + dy, k = 2 * int(K) + dz;
          if (j >= F.dims.y || k >= F.dims.z) continue;
          const std::int64_t row = F.at(0, j, k);
          // Of each pair of fine cells one is red: (i + j + k) even in padded coordinates.
          const int red = int(((1 + j + 1 + k + 1) & 1));
          for (int I = 0; I < C.dims.x; ++I) {
            const std::int64_t f = row + 2 * I + red;
            const double dd = double(d[f]) + (w != nullptr ? w[f] : 0.0);
            const double res = r[f] - (dd * z[f] - (z[f - 1] + z[f + 1] + z[f - sy] +
                                                     z[f + sy] + z[f - sz] + z[f + sz]));
            const float s = d[f] ? float(res) : 0.0f;
            out[I] = first ? s : out[I] + s;
          }
          first = false;
        }
    }
  });
}

void Multigrid::restrict_coarse(const Level& f, Level& c) const {
  const Padded& F = f.grid;
  const Padded& C = c.grid;
  const std::int64_t sy = F.sy, sz = F.sz;
  const float *x = f.x.data(), *b = f.b.data(), *wx = f.wx.data(), *wy = f.wy.data(),
              *wz = f.wz.data(), *diag = f.diag.data();
  float* cb = c.b.data();
  // Row-wise like restrict_fine, but every cell's residual (after a coarse correction the black
  // residuals are not zero). Inactive cells and ghosts have zero weights, values and b.
  slabs(f.parallel, 0, C.dims.z, [&](std::int64_t K) {
    for (int J = 0; J < C.dims.y; ++J) {
      float* out = cb + C.at(0, J, int(K));
      std::fill(out, out + C.dims.x, 0.0f);
      for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy) {
          const int j = 2 * J + dy, k = 2 * int(K) + dz;
          if (j >= F.dims.y || k >= F.dims.z) continue;
          const std::int64_t row = F.at(0, j, k);
          for (int I = 0; I < C.dims.x; ++I) {
            float s = 0;
            for (int dx = 0; dx < 2; ++dx) {
              const std::int64_t q = row + 2 * I + dx;
              s += b[q] - diag[q] * x[q] + wx[q] * x[q + 1] + wx[q - 1] * x[q - 1] +
                   wy[q] * x[q + sy] + wy[q - sy] * x[q - sy] + wz[q] * x[q + sz] +
                   wz[q - sz] * x[q - sz];
            }
            out[I] += s;
          }
        }
    }
  });
}

void Multigrid::prolong_fine(const Level& c, double* z) const {
  const Padded& F = fine_.grid;
  const Padded& C = c.grid;
  const std::uint8_t* d = fine_.diag.data();
  const float* cx = c.x.data();
  slabs(F.count >= options_.parallel_cells, 0, F.dims.z, [&](std::int64_t k) {
    for (int j = 0; j < F.dims.y; ++j) {
      const std::int64_t row = F.at(0, j, int(k));
      const std::int64_t crow = C.at(0, j / 2, int(k) / 2);
      // Pairs of fine cells share a coarse value; min(d, 1) masks non-unknowns without a
      // branch. The second cell of the last pair may be the ghost (d = 0, left at 0).
      double* zr = z + row;
      const std::uint8_t* dr = d + row;
      const float* cr = cx + crow;
      for (int I = 0; I < C.dims.x; ++I) {
        const double e = cr[I];
        zr[2 * I] += double(std::min<int>(dr[2 * I], 1)) * e;
        zr[2 * I + 1] += double(std::min<int>(dr[2 * I + 1], 1)) * e;
      }
    }
  });
}

void Multigrid::prolong_coarse(const Level& c, Level& f) const {
  const Padded& F = f.grid;
  const Padded& C = c.grid;
  const float* cx = c.x.data();
  float* x = f.x.data();
  const float* inv = f.inv.data();
  slabs(f.parallel, 0, F.dims.z, [&](std::int64_t k) {
    for (int j = 0; j < F.dims.y; ++j) {
      const std::int64_t row = F.at(0, j, int(k));
      const std::int64_t crow = C.at(0, j / 2, int(k) / 2);
      for (int i = 0; i < F.dims.x; ++i)
        if (inv[row + i] > 0) x[row + i] += cx[crow + i / 2];
    }
  });
}

void Multigrid::solve_coarsest(Level& l) const {
  const size_t n = coarsest_cells_.size();
  const double* a = cholesky_.data();
  std::vector<double>& y = coarsest_work_;
  std::fill(l.x.begin(), l.x.end(), 0.0f);
  for (size_t i = 0; i < n; ++i) {
    double s = l.b[coarsest_cells_[i]];
    for (size_t k = 0; k < i; ++k) s -= a[i * n + k] * y[k];
    y[i] = s / a[i * n + i];
  }
  for (size_t ii = n; ii-- > 0;) {
    double s = y[ii];
    for (size_t k = ii + 1; k < n; ++k) s -= a[k * n + ii] * y[k];
    y[ii] = s / a[ii * n + ii];
  }
  for (size_t i = 0; i < n; ++i) l.x[coarsest_cells_[i]] = float(y[i]);
}

// Per-slab kernels of a serial coarse level's fused passes (cycle below): slab k of level l.
namespace {

template <class L>
inline void coarse_sweep_slab(const L& l, std::int64_t k, int colour) {
  const Padded& P = l.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  float* x = const_cast<float*>(l.x.data());
  const float* b = l.b.data();
  const float *wx = l.wx.data(), *wy = l.wy.data(), *wz = l.wz.data(), *inv = l.inv.data();
  for (std::int64_t j = 1; j <= P.dims.y; ++j) {
    const std::int64_t row = j * sy + k * sz;
    for (std::int64_t i = first_of_colour(j, k, colour); i <= P.dims.x; i += 2) {
      const std::int64_t c = row + i;
      x[c] = inv[c] * (b[c] + wx[c] * x[c + 1] + wx[c - 1] * x[c - 1] + wy[c] * x[c + sy] +
                       wy[c - sy] * x[c - sy] + wz[c] * x[c + sz] + wz[c - sz] * x[c - sz]);
    }
  }
}

// Adds slab k's residuals to the next level's right-hand side (zeroed before): at every cell
// (colour < 0) or at the cells of `colour` only (the other colour was just solved for).
template <class L>
inline void coarse_restrict_slab(const L& f, L& c, std::int64_t k, int colour) {
  const Padded& F = f.grid;
  const Padded& C = c.grid;
  const std::int64_t sy = F.sy, sz = F.sz;
  const float *x = f.x.data(), *b = f.b.data(), *wx = f.wx.data(), *wy = f.wy.data(),
              *wz = f.wz.data(), *diag = f.diag.data();
  auto res = [&](std::int64_t q) {
    return b[q] - diag[q] * x[q] + wx[q] * x[q + 1] + wx[q - 1] * x[q - 1] + wy[q] * x[q + sy] +
           wy[q - sy] * x[q - sy] + wz[q] * x[q + sz] + wz[q - sz] * x[q - sz];
  };
  // One sum per coarse cell and fine slab, added onto the zeroed value: two slabs' sums add in
  // either order to the same bits, so the result does not depend on the thread chunks.
  const int kk = int(k - 1);
  for (int J = 0; J < C.dims.y; ++J) {
    float* out = c.b.data() + C.at(0, J, kk / 2);
    const int j0 = 2 * J, j1 = 2 * J + 1;
    const bool two = j1 < F.dims.y;
    const std::int64_t row0 = F.at(0, j0, kk), row1 = two ? F.at(0, j1, kk) : row0;
    if (colour < 0) {
      for (int I = 0; I < C.dims.x; ++I) {
        float v = res(row0 + 2 * I) + res(row0 + 2 * I + 1);
        if (two) v += res(row1 + 2 * I) + res(row1 + 2 * I + 1);
        out[I] += v;
      }
    } else {
      const int off0 = (j0 + 1 + kk + 1 + 1 + colour) & 1, off1 = off0 ^ 1;
      for (int I = 0; I < C.dims.x; ++I) {
        float v = res(row0 + 2 * I + off0);
        if (two) v += res(row1 + 2 * I + off1);
        out[I] += v;
      }
    }
  }
}

// x += the next level's correction on slab k, at active cells (of `colour` only, if >= 0).
template <class L>
inline void coarse_prolong_slab(const L& c, L& f, std::int64_t k, int colour) {
  const Padded& F = f.grid;
  const Padded& C = c.grid;
  const float* cx = c.x.data();
  float* x = f.x.data();
  const float* inv = f.inv.data();
  for (std::int64_t j = 1; j <= F.dims.y; ++j) {
    const std::int64_t row = j * F.sy + k * F.sz;
    const float* cr = cx + C.at(0, int(j - 1) / 2, int(k - 1) / 2);
    const std::int64_t i0 = colour < 0 ? 1 : first_of_colour(j, k, colour);
    const std::int64_t step = colour < 0 ? 1 : 2;
    for (std::int64_t i = i0; i <= F.dims.x; i += step)
      if (inv[row + i] > 0) x[row + i] += cr[(i - 1) / 2];
  }
}

}  // namespace

void Multigrid::cycle(int level) const {
  Level& l = *coarse_[size_t(level - 1)];
  if (size_t(level) == coarse_.size()) {
    solve_coarsest(l);
    return;
  }
  std::fill(l.x.begin(), l.x.end(), 0.0f);
  if (options_.fused && options_.smoothing == 1) {
    // The same cycle in fewer passes over the level (one sweep pair): pre-smoothing with the
    // restriction, each further correction's prolongation with the next restriction, the last
    // prolongation with the post-smoothing. After the pre-smoothing's black sweep the black
    // residuals are zero (to rounding), so only red ones are restricted.
    Level& c = *coarse_[size_t(level)];
    const std::int64_t nz = l.grid.dims.z;
    const std::int64_t chunks =
        std::int64_t(l.grid.dims.x) * l.grid.dims.y * nz >= options_.parallel_fused_cells
            ? thread_count() : 1;
    auto none = [](std::int64_t) {};
    auto no_pre = [](std::int64_t, std::int64_t) {};
    std::fill(c.b.begin(), c.b.end(), 0.0f);
    pipelined_slabs(nz, chunks, no_pre, [&](std::int64_t k) { coarse_sweep_slab(l, k, 0); },
                    [&](std::int64_t k) { coarse_sweep_slab(l, k, 1); },
                    [&](std::int64_t k) { coarse_restrict_slab(l, c, k, 0); });
    for (int g = 1; g < options_.gamma; ++g) {
      cycle(level + 1);
      std::fill(c.b.begin(), c.b.end(), 0.0f);
      pipelined_slabs(nz, chunks, no_pre, [&](std::int64_t k) { coarse_prolong_slab(c, l, k, -1); },
                      [&](std::int64_t k) { coarse_restrict_slab(l, c, k, -1); }, none);
    }
    cycle(level + 1);
    // Red cells only: the black sweep reads them and overwrites black ones unread.
    pipelined_slabs(nz, chunks, no_pre, [&](std::int64_t k) { coarse_prolong_slab(c, l, k, 0); },
                    [&](std::int64_t k) { coarse_sweep_slab(l, k, 1); },
                    [&](std::int64_t k) { coarse_sweep_slab(l, k, 0); });
    return;
  }
  for (int s = 0; s < options_.smoothing; ++s) {
    smooth_coarse(l, 0);
    smooth_coarse(l, 1);
  }
  Level& c = *coarse_[size_t(level)];
  // gamma coarse corrections, each from the residual left by the previous one (gamma = 2 is a
  // W-cycle). Each is A-self-adjoint, so their product is too and M stays symmetric.
  for (int g = 0; g < options_.gamma; ++g) {
    restrict_coarse(l, c);
    cycle(level + 1);
    prolong_coarse(c, l);
  }
  for (int s = 0; s < options_.smoothing; ++s) {
    smooth_coarse(l, 1);
    smooth_coarse(l, 0);
  }
}

void Multigrid::apply(const double* r, double* z) const {
  apply_fused(const_cast<double*>(r), nullptr, 0.0, z, nullptr, nullptr);
}

bool Multigrid::apply_fused(double* r, const double* update_src, double update_a, double* z,
                            double* dot_rz, double* dot_rr) const {
  // No fill of z: the first red sweep from zero overwrites every red cell without reading its
  // neighbours, the black sweep then every black cell; ghosts are never written and stay 0.
  const int nu = std::max(1, options_.smoothing);
  const Padded& P = fine_.grid;
  // The fused path needs chunks of at least three slabs (see pipeline_fine).
  const bool fused = options_.fused && !coarse_.empty() && P.dims.z >= 6;
  if (fused) {
    // Pre-smoothing with the restriction (and the caller's update of r) riding along the last
    // pair's pass, post-smoothing with the prolongation (and the caller's dot products) riding
    // along the first pair's: each saves passes over the fine grid per V-cycle.
    PassExtras pre, post;
    pre.update_r = r;
    pre.update_src = update_src;
    pre.update_a = update_a;
    if (update_src != nullptr && nu > 1) {
      apply_update(r, update_src, update_a);
      pre.update_src = nullptr;
    }
    for (int s = 0; s + 1 < nu; ++s) smooth_fine_pair(r, z, 0, s == 0);
    pipeline_fine(r, z, nu == 1 ? Stage::SweepFromZeroA : Stage::SweepA, Stage::SweepB,
                  Stage::RestrictA, 0, coarse_[0].get(), pre);
    cycle(1);
    const bool dots = dot_rz != nullptr && nu == 1;
    if (dots) {
      post.dot_rz = dot_rz;
      post.dot_rr = dot_rr;
      std::fill(dot_rz, dot_rz + P.pdims.z, 0.0);
      std::fill(dot_rr, dot_rr + P.pdims.z, 0.0);
    }
    pipeline_fine(r, z, Stage::ProlongB, Stage::SweepA, Stage::SweepB, 1, coarse_[0].get(),
                  post);
    for (int s = 1; s < nu; ++s) smooth_fine_pair(r, z, 1, false);
    return dots;
  }
  if (update_src != nullptr) apply_update(r, update_src, update_a);
  for (int s = 0; s < nu; ++s) smooth_fine_pair(r, z, 0, s == 0);
  if (!coarse_.empty()) {
    restrict_fine(r, z, *coarse_[0]);
    cycle(1);
    prolong_fine(*coarse_[0], z);
  }
  for (int s = 0; s < nu; ++s) smooth_fine_pair(r, z, 1, false);
  return false;
}

void Multigrid::apply_update(double* r, const double* src, double a) const {
  const std::int64_t n = fine_.grid.count, block = 65536;
  parallel_for(0, (n + block - 1) / block, [&](std::int64_t b) {
    const std::int64_t end = std::min(n, (b + 1) * block);
    for (std::int64_t i = b * block; i < end; ++i) r[i] += a * src[i];
  });
}

}  // namespace coif::field::detail
