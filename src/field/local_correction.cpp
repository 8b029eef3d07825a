#include "local_correction.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include "coif/core/parallel.h"

namespace coif::field::detail {

constexpr double kChangeFloor = 1e-3;

LocalCorrection correct_locally(const Problem& p, const Problem& previous, std::vector<double> x[3],
                                const MultigridOptions& mg_options, int margin,
                                double max_fraction, double tolerance, const IterationHook& hook) {
  LocalCorrection out;
  const Padded& P = p.grid;
  if (previous.grid.dims != P.dims || previous.diag.size() != p.diag.size()) return out;
  // The size of each cell's change: any change of kind counts fully, a change of Dirichlet data
  // by the largest component difference of its rhs.
  const int nz = P.dims.z;
  auto data_change = [&](std::int64_t c) {
    return std::max({std::abs(p.rhs[0][c] - previous.rhs[0][c]),
                     std::abs(p.rhs[1][c] - previous.rhs[1][c]),
                     std::abs(p.rhs[2][c] - previous.rhs[2][c])});
  };
  // One pass over both systems records each cell's change (a change of kind as infinity) and
  // the largest per slab; the bounding box then reads only these 4 bytes a cell.
  std::vector<float> change(size_t(P.count), 0.0f);
  std::vector<double> largest(size_t(nz), 0.0);
  std::vector<char> kind_changed(size_t(nz), 0);
  parallel_for(0, nz, [&](std::int64_t kk) {
    for (int j = 0; j < P.dims.y; ++j) {
      const std::int64_t row = P.at(0, j, int(kk));
      double m = 0;
      for (int i = 0; i < P.dims.x; ++i) {
        const double dc = data_change(row + i);
        const bool kind = p.diag[row + i] != previous.diag[row + i];
        change[size_t(row + i)] = kind ? std::numeric_limits<float>::infinity() : float(dc);
        m = std::max(m, dc);
        kind_changed[size_t(kk)] |= char(kind);
      }
      largest[size_t(kk)] = std::max(largest[size_t(kk)], m);
    }
  });
  const double top = *std::max_element(largest.begin(), largest.end());
  const bool any_kind = std::find(kind_changed.begin(), kind_changed.end(), 1) != kind_changed.end();
  if (top == 0 && !any_kind) return out;  // nothing changed: x0 already solves the system
  // An edit's influence fades smoothly (a stroke moved with a falloff touches every cell of its
  // surface by a rounding error): changes below this fraction of the largest one are left to
  // the global CG, so the box covers the edit rather than the whole surface.
  const float floor = float(kChangeFloor * top);
  std::vector<glm::ivec3> lo(size_t(nz), glm::ivec3(INT_MAX)), hi(size_t(nz), glm::ivec3(-1));
  parallel_for(0, nz, [&](std::int64_t kk) {
    const int k = int(kk);
    for (int j = 0; j < P.dims.y; ++j) {
      const float* row = change.data() + P.at(0, j, k);
      for (int i = 0; i < P.dims.x; ++i) {
        if (!(row[i] > floor)) continue;
        lo[kk] = glm::min(lo[kk], glm::ivec3(i, j, k));
        hi[kk] = glm::max(hi[kk], glm::ivec3(i, j, k));
      }
    }
  });
  change = {};
  glm::ivec3 b0(INT_MAX), b1(-1);
  for (int k = 0; k < nz; ++k) {
    b0 = glm::min(b0, lo[size_t(k)]);
    b1 = glm::max(b1, hi[size_t(k)]);
  }
  b0 = glm::max(b0 - margin, glm::ivec3(0));
  b1 = glm::min(b1 + margin, P.dims - 1);
  const glm::ivec3 bd = b1 - b0 + 1;
  const std::int64_t cells = std::int64_t(bd.x) * bd.y * bd.z;
  if (double(cells) > max_fraction * double(P.dims.x) * P.dims.y * P.dims.z) return out;

  // The box system: the same diagonals (a neighbour outside the box is now a Dirichlet value, so
  // the count is unchanged), the residual of the full system as right-hand side.
  Problem box;
  box.grid = Padded(bd);
  const Padded& B = box.grid;
  box.diag.assign(size_t(B.count), 0);
  for (auto& r : box.rhs) r.assign(size_t(B.count), 0.0);
  std::vector<std::int64_t> unknowns_per_slab(size_t(bd.z), 0);
  const std::int64_t sy = P.sy, sz = P.sz;
  parallel_for(0, bd.z, [&](std::int64_t kk) {
    const int k = int(kk);
    for (int j = 0; j < bd.y; ++j)
      for (int i = 0; i < bd.x; ++i) {
        const std::int64_t c = P.at(b0.x + i, b0.y + j, b0.z + k);
        const std::uint8_t d = p.diag[c];
        if (!d) continue;
        const std::int64_t q = B.at(i, j, k);
        box.diag[q] = d;
        ++unknowns_per_slab[size_t(kk)];
        for (int comp = 0; comp < 3; ++comp) {
          const double* xv = x[comp].data();
          const double s = xv[c - 1] + xv[c + 1] + xv[c - sy] + xv[c + sy] + xv[c - sz] + xv[c + sz];
          box.rhs[comp][q] = p.rhs[comp][c] - (double(d) * xv[c] - s);
        }
      }
  });
  for (std::int64_t u : unknowns_per_slab) box.unknowns += u;
  out.box_cells = cells;
  if (box.unknowns == 0) return out;

  Multigrid mg(box, mg_options);
  std::vector<double> e;
  for (int comp = 0; comp < 3; ++comp) {
    double rn = 0;
    for (double v : box.rhs[comp]) rn += v * v;
    if (rn == 0) continue;
    e.assign(size_t(B.count), 0.0);
    const CgResult r = solve_multigrid_cg(box, mg, box.rhs[comp], e, tolerance, 200, hook);
    out.iterations += r.iterations;
    double* xv = x[comp].data();
    parallel_for(0, bd.z, [&](std::int64_t kk) {
      const int k = int(kk);
      for (int j = 0; j < bd.y; ++j) {
        const std::int64_t c = P.at(b0.x, b0.y + j, b0.z + k), q = B.at(0, j, k);
        for (int i = 0; i < bd.x; ++i) xv[c + i] += e[size_t(q + i)];
      }
    });
  }
  out.applied = true;
  return out;
}

}  // namespace coif::field::detail
