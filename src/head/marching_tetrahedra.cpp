#include "coif/head/marching_tetrahedra.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"

namespace coif::head {
namespace {

constexpr int kBlock = 4;  // cells per block edge for the narrow-band skip

double det3(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return glm::dot(a, glm::cross(b, c));
}

}  // namespace

IndexedTriangles marching_tetrahedra(std::span<const double> xs, std::span<const double> ys,
                                     std::span<const double> zs,
                                     const std::function<double(const glm::dvec3&)>& f) {
  IndexedTriangles out;
  const std::int64_t nx = static_cast<std::int64_t>(xs.size());
  const std::int64_t ny = static_cast<std::int64_t>(ys.size());
  const std::int64_t nz = static_cast<std::int64_t>(zs.size());
  if (nx < 2 || ny < 2 || nz < 2) return out;
  auto pid = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + nx * (j + ny * k); };
  auto pos = [&](std::int64_t id) {
    const std::int64_t i = id % nx, j = (id / nx) % ny, k = id / (nx * ny);
    return glm::dvec3(xs[i], ys[j], zs[k]);
  };

  // Blocks of kBlock^3 cells: a block whose centre value exceeds its half-diagonal cannot hold
  // the surface (Lipschitz bound), so neither its cells nor (alone) its points are evaluated.
  const std::int64_t bx = (nx - 2) / kBlock + 1, by = (ny - 2) / kBlock + 1,
                     bz = (nz - 2) / kBlock + 1;
  const std::int64_t nblocks = bx * by * bz;
  std::vector<std::uint8_t> active(static_cast<std::size_t>(nblocks), 0);
  auto block_range = [&](std::int64_t b, std::int64_t n) {
    return std::pair<std::int64_t, std::int64_t>(b * kBlock, std::min((b + 1) * kBlock, n - 1));
  };
  parallel_for(0, nblocks, [&](std::int64_t b) {
    const std::int64_t i = b % bx, j = (b / bx) % by, k = b / (bx * by);
    const auto [i0, i1] = block_range(i, nx);
    const auto [j0, j1] = block_range(j, ny);
    const auto [k0, k1] = block_range(k, nz);
    const glm::dvec3 lo(xs[i0], ys[j0], zs[k0]), hi(xs[i1], ys[j1], zs[k1]);
    const double value = f(0.5 * (lo + hi));
    const double half_diagonal = 0.5 * glm::length(hi - lo);
    active[static_cast<std::size_t>(b)] = std::abs(value) <= half_diagonal * 1.001 + 1e-9;
  });

  // Every lattice point of an active block is evaluated exactly (once, in parallel).
  const std::int64_t npoints = nx * ny * nz;
  std::vector<std::uint8_t> needed(static_cast<std::size_t>(npoints), 0);
  std::vector<std::int64_t> active_blocks;
  for (std::int64_t b = 0; b < nblocks; ++b) {
    if (!active[static_cast<std::size_t>(b)]) continue;
    active_blocks.push_back(b);
    const std::int64_t i = b % bx, j = (b / bx) % by, k = b / (bx * by);
    const auto [i0, i1] = block_range(i, nx);
    const auto [j0, j1] = block_range(j, ny);
    const auto [k0, k1] = block_range(k, nz);
    for (std::int64_t kk = k0; kk <= k1; ++kk)
      for (std::int64_t jj = j0; jj <= j1; ++jj)
        for (std::int64_t ii = i0; ii <= i1; ++ii) needed[static_cast<std::size_t>(pid(ii, jj, kk))] = 1;
  }
  std::vector<std::int64_t> needed_ids;
  for (std::int64_t id = 0; id < npoints; ++id)
    if (needed[static_cast<std::size_t>(id)]) needed_ids.push_back(id);
  std::vector<double> value(static_cast<std::size_t>(npoints), 1.0);
  parallel_for(0, static_cast<std::int64_t>(needed_ids.size()), [&](std::int64_t n) {
    const std::int64_t id = needed_ids[static_cast<std::size_t>(n)];
    double v = f(pos(id));
    // A lattice value of exactly zero would put a surface vertex on a lattice point shared by
    // many tetrahedra, which can pinch the surface; nudging it outside keeps every vertex on the
    // interior of a lattice edge and the output a manifold.
    if (!(std::abs(v) >= 1e-12)) v = 1e-12;
    value[static_cast<std::size_t>(id)] = v;
  });

  // One vertex per lattice edge crossing. A Freudenthal edge joins a lattice point to one whose
  // coordinates are all >= it, so (lower point, direction bits) names each edge uniquely.
  std::unordered_map<std::int64_t, int> edge_vertex;
  edge_vertex.reserve(needed_ids.size() / 4 + 16);
  static constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                      {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  std::int64_t corner_id[8];
  glm::dvec3 corner_pos[8];
  double corner_value[8];

  auto crossing = [&](int a, int b) {
    const int lo = (a & b) == a ? a : b;  // local corner with the smaller coordinates
    const int hi = lo == a ? b : a;
    const std::int64_t key = corner_id[lo] * 8 + (hi & ~lo);
    auto [it, inserted] = edge_vertex.try_emplace(key, static_cast<int>(out.points.size()));
    if (inserted) {
      const double va = corner_value[a], vb = corner_value[b];
      const double t = va / (va - vb);
      out.points.push_back(corner_pos[a] + t * (corner_pos[b] - corner_pos[a]));
    }
    return it->second;
  };
  auto emit = [&](int p, int q, int r) { out.triangles.push_back({p, q, r}); };

  for (std::int64_t b : active_blocks) {
    const std::int64_t bi = b % bx, bj = (b / bx) % by, bk = b / (bx * by);
    const auto [i0, i1] = block_range(bi, nx);
    const auto [j0, j1] = block_range(bj, ny);
    const auto [k0, k1] = block_range(bk, nz);
    for (std::int64_t k = k0; k < k1; ++k)
      for (std::int64_t j = j0; j < j1; ++j)
        for (std::int64_t i = i0; i < i1; ++i) {
          int negative = 0;
          for (int c = 0; c < 8; ++c) {
            const std::int64_t ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
            corner_id[c] = pid(ci, cj, ck);
            corner_value[c] = value[static_cast<std::size_t>(corner_id[c])];
            negative += corner_value[c] < 0;
          }
          if (negative == 0 || negative == 8) continue;
          for (int c = 0; c < 8; ++c)
            corner_pos[c] = glm::dvec3(xs[i + (c & 1)], ys[j + ((c >> 1) & 1)], zs[k + ((c >> 2) & 1)]);
          for (const auto& tet : kTets) {
            int in[4], outside[4], nin = 0, nout = 0;
            for (int c : tet) (corner_value[c] < 0 ? in[nin++] : outside[nout++]) = c;
            if (nin == 0 || nout == 0) continue;
            if (nin == 1 || nout == 1) {
              // The lone corner x and the other three y, z, w: the triangle on edges xy, xz, xw
              // faces away from x when det(y-x, z-x, w-x) > 0; it must face the outside.
              const int x = nin == 1 ? in[0] : outside[0];
              const int* o = nin == 1 ? outside : in;
              int y = o[0], z = o[1], w = o[2];
              const glm::dvec3& px = corner_pos[x];
              bool away = det3(corner_pos[y] - px, corner_pos[z] - px, corner_pos[w] - px) > 0;
              if (nout == 1) away = !away;  // lone corner outside: face toward it
              if (!away) std::swap(z, w);
              emit(crossing(x, y), crossing(x, z), crossing(x, w));
            } else {
              // Two inside (a, b), two outside (c, d): a quad on edges ac, ad, bd, bc. Its
              // orientation is fixed by the lattice (the midpoint parallelogram), never by the
              // possibly near-degenerate crossing points.
              const int a = in[0], bb = in[1], c = outside[0], d = outside[1];
              auto mid = [&](int p, int q) { return 0.5 * (corner_pos[p] + corner_pos[q]); };
              const glm::dvec3 n = glm::cross(mid(a, d) - mid(a, c), mid(bb, d) - mid(a, c));
              const glm::dvec3 dir = corner_pos[c] + corner_pos[d] - corner_pos[a] - corner_pos[bb];
              int q[4] = {crossing(a, c), crossing(a, d), crossing(bb, d), crossing(bb, c)};
              if (glm::dot(n, dir) < 0) std::swap(q[1], q[3]);
              const double d02 = glm::length(out.points[q[0]] - out.points[q[2]]);
              const double d13 = glm::length(out.points[q[1]] - out.points[q[3]]);
              if (d02 <= d13) {
                emit(q[0], q[1], q[2]);
                emit(q[0], q[2], q[3]);
              } else {
                emit(q[1], q[2], q[3]);
                emit(q[1], q[3], q[0]);
              }
            }
          }
        }
  }
  return out;
}

}  // namespace coif::head
