// Occupancy by dense sampling: every strand's samples are reduced to runs of equal cells in
// parallel, then the runs of all strands are merged per cell, by a counting sort over the box of
// cells when it is small (the usual case: a head at 1 cm is some 10^5 cells) or by one sort when
// it is not, so neither the strands' extent nor the cell size bounds memory.
#include "coif/fidelity/cell_occupancy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <parallel/algorithm>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <omp.h>

#include "coif/core/parallel.h"

namespace coif::fidelity {
namespace {

struct Entry {
  std::uint64_t key;
  std::array<float, 6> t;
};

void add_outer(std::array<float, 6>& t, const glm::dvec3& d, double w) {
  t[0] += float(w * d.x * d.x);
  t[1] += float(w * d.y * d.y);
  t[2] += float(w * d.z * d.z);
  t[3] += float(w * d.x * d.y);
  t[4] += float(w * d.x * d.z);
  t[5] += float(w * d.y * d.z);
}

// std::floor is a library call on baseline x86-64 (no SSE4.1 round): this is the hot loop's
// floor, for values already checked to lie well within the int64 range.
inline std::int64_t floor_int(double v) {
  const auto i = std::int64_t(v);
  return double(i) > v ? i - 1 : i;
}

}  // namespace

std::array<std::int64_t, 3> unpack_cell(std::uint64_t key) {
  const std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
  const auto s = [](std::uint64_t v) { return std::int64_t(v) - kMaxCellIndex - 1; };
  return {s((key >> 42) & mask), s((key >> 21) & mask), s(key & mask)};
}

Result<CellOccupancy> occupy(const Strands& strands, double cell, const std::string& what,
                             std::int64_t max_dense_cells) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    return bad_input(fmt::format("{}: cell size {} cm is not positive: give a cell edge > 0 cm "
                                 "(1 cm is the fidelity suite's)", what, cell));
  // Points beyond the packable range would wrap into other cells: refuse them by name.
  const double limit = double(kMaxCellIndex) * cell;
  for (std::size_t p = 0; p < strands.positions.size(); ++p) {
    const glm::vec3& v = strands.positions[p];
    if (std::abs(v.x) >= limit || std::abs(v.y) >= limit || std::abs(v.z) >= limit)
      return bad_input(fmt::format(
          "{}: point {} ({}, {}, {}) cm is more than {} cells of {} cm from the origin: use a "
          "larger cell or strands in cm near the head",
          what, p, v.x, v.y, v.z, kMaxCellIndex, cell));
  }

  const std::int64_t n = std::int64_t(strands.strand_count());
  const double step = cell / 4.0;
  const double inv = 1.0 / cell;
  // Threads take contiguous blocks of strands (static schedule) and a run never spans two
  // strands, so the entries, concatenated in thread order, are the same list in strand order
  // for any thread count, and so are the float sums made from them below.
  std::vector<std::vector<Entry>> per_thread(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    std::vector<Entry>& out = per_thread[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (std::int64_t s = 0; s < n; ++s) {
      const auto pts = strands.strand_positions(std::size_t(s));
      const std::size_t strand_first = out.size();
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const glm::dvec3 a(pts[i]), b(pts[i + 1]);
        const double len = glm::length(b - a);
        const glm::dvec3 d = len > 0.0 ? (b - a) / len : glm::dvec3(0.0);
        // Both ends in one cell: every sample is in it (a cell is convex), so skip sampling.
        const std::uint64_t ka = pack_cell(floor_int(a.x * inv), floor_int(a.y * inv),
                                           floor_int(a.z * inv));
        if (ka == pack_cell(floor_int(b.x * inv), floor_int(b.y * inv), floor_int(b.z * inv))) {
          if (out.size() == strand_first || out.back().key != ka) out.push_back({ka, {}});
          add_outer(out.back().t, d, len);
          continue;
        }
        const int k = std::max(1, int(std::ceil(len / step)));
        // k+1 samples share the segment's length; consecutive samples in one cell are one entry.
        const double w = len / double(k + 1);
        for (int j = 0; j <= k; ++j) {
          const glm::dvec3 p = a + (b - a) * (double(j) / double(k));
          const std::uint64_t key =
              pack_cell(floor_int(p.x * inv), floor_int(p.y * inv), floor_int(p.z * inv));
          if (out.size() == strand_first || out.back().key != key) out.push_back({key, {}});
          add_outer(out.back().t, d, w);
        }
      }
    }
  }
  // The entries' cells, bounded (one cell of margin for rounding in the samples).
  std::array<std::int64_t, 3> lo{kMaxCellIndex, kMaxCellIndex, kMaxCellIndex};
  std::array<std::int64_t, 3> hi{-kMaxCellIndex, -kMaxCellIndex, -kMaxCellIndex};
  for (const glm::vec3& v : strands.positions)
    for (int a = 0; a < 3; ++a) {
      const std::int64_t c = floor_int(double(v[a]) * inv);
      lo[std::size_t(a)] = std::min(lo[std::size_t(a)], c - 1);
      hi[std::size_t(a)] = std::max(hi[std::size_t(a)], c + 1);
    }
  const std::int64_t nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1, nz = hi[2] - lo[2] + 1;
  const bool dense = double(nx) * double(ny) * double(nz) <= double(max_dense_cells);

  CellOccupancy occ;
  occ.cell = cell;
  if (dense) {
    // A counting sort over the box of cells: slot[c] numbers the occupied cells in key order
    // (x-major, as pack_cell orders them); entries then add into their slots in list order.
    const auto dense_index = [&](std::uint64_t key) {
      const auto c = unpack_cell(key);
      return std::size_t(((c[0] - lo[0]) * ny + (c[1] - lo[1])) * nz + (c[2] - lo[2]));
    };
    constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> slot(std::size_t(nx * ny * nz), kEmpty);
    // The lists in thread order are the entries in strand order: no need to concatenate them.
    for (const auto& list : per_thread)
      for (const Entry& e : list) slot[dense_index(e.key)] = 0;
    for (std::int64_t x = 0; x < nx; ++x)
      for (std::int64_t y = 0; y < ny; ++y)
        for (std::int64_t z = 0; z < nz; ++z) {
          std::uint32_t& sl = slot[std::size_t((x * ny + y) * nz + z)];
          if (sl == kEmpty) continue;
          sl = std::uint32_t(occ.keys.size());
          occ.keys.push_back(pack_cell(x + lo[0], y + lo[1], z + lo[2]));
        }
    occ.tensor.assign(occ.keys.size(), {});
    for (const auto& list : per_thread)
      for (const Entry& e : list) {
        auto& t = occ.tensor[slot[dense_index(e.key)]];
        for (std::size_t c = 0; c < 6; ++c) t[c] += e.t[c];
      }
    return occ;
  }
  // Far-flung cells (a huge extent for the cell size): a stable sort keeps each cell's
  // entries in list order, so the sums are the dense branch's, bit for bit.
  std::size_t total = 0;
  for (const auto& v : per_thread) total += v.size();
  std::vector<Entry> all;
  all.reserve(total);
  for (auto& v : per_thread) {
    all.insert(all.end(), v.begin(), v.end());
    std::vector<Entry>().swap(v);
  }
  __gnu_parallel::stable_sort(all.begin(), all.end(),
                              [](const Entry& x, const Entry& y) { return x.key < y.key; });
  for (const Entry& e : all) {
    if (occ.keys.empty() || occ.keys.back() != e.key) {
      occ.keys.push_back(e.key);
      occ.tensor.push_back({});
    }
    for (std::size_t c = 0; c < 6; ++c) occ.tensor.back()[c] += e.t[c];
  }
  return occ;
}

glm::dvec3 principal_axis(const std::array<float, 6>& t) {
  // Cyclic Jacobi on the 3x3 symmetric matrix: robust when eigenvalues are close (a cell where
  // strands cross), unlike power iteration.
  double a[3][3] = {{t[0], t[3], t[4]}, {t[3], t[1], t[5]}, {t[4], t[5], t[2]}};
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double tt = (theta >= 0 ? 1.0 : -1.0) /
                          (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(tt * tt + 1.0), s = tt * c;
        for (int k = 0; k < 3; ++k) {  // A <- A J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // A <- J^T A (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {  // V <- V J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (a[i][i] > a[best][best]) best = i;
  const glm::dvec3 e(v[0][best], v[1][best], v[2][best]);
  const double l = glm::length(e);
  return l > 0.0 ? e / l : glm::dvec3(1, 0, 0);
}

}  // namespace coif::fidelity
