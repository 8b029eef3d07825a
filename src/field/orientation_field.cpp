#include "coif/field/orientation_field.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "fill.h"

namespace coif::field {

glm::dvec3 sample(const OrientationField& f, const glm::dvec3& p) {
  const volume::Grid& g = f.grid;
  // Continuous cell coordinates with cell centres at integers, clamped to the centres.
  glm::dvec3 t = (p - g.origin) / g.cell - 0.5;
  t = glm::clamp(t, glm::dvec3(0.0), glm::dvec3(g.dims - 1));
  const glm::ivec3 c0 = glm::min(glm::ivec3(glm::floor(t)), glm::max(g.dims - 2, glm::ivec3(0)));
  const glm::dvec3 w = t - glm::dvec3(c0);
  glm::dvec3 sum(0.0);
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const glm::ivec3 c = glm::min(c0 + glm::ivec3(dx, dy, dz), g.dims - 1);
        const double wt = (dx ? w.x : 1 - w.x) * (dy ? w.y : 1 - w.y) * (dz ? w.z : 1 - w.z);
        sum += wt * glm::dvec3(f.direction[g.index(c)]);
      }
  const double len = glm::length(sum);
  if (len > 1e-9) return sum / len;
  const glm::ivec3 c = glm::clamp(g.cell_of(p), glm::ivec3(0), g.dims - 1);
  return glm::dvec3(f.direction[g.index(c)]);
}

glm::dvec3 sample_neighbourhood(const OrientationField& f, const glm::dvec3& p) {
  const volume::Grid& g = f.grid;
  const glm::ivec3 centre = glm::clamp(g.cell_of(p), glm::ivec3(0), g.dims - 1);
  const double inv_h2 = 1.0 / (g.cell * g.cell);
  glm::dvec3 sum(0.0);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const glm::ivec3 c = centre + glm::ivec3(dx, dy, dz);
        if (!g.contains(c)) continue;
        const std::int64_t i = g.index(c);
        if (!f.own[i]) continue;
        const glm::dvec3 d = p - g.center(c);
        sum += std::exp(-glm::dot(d, d) * inv_h2) * glm::dvec3(f.direction[i]);
      }
  const double len = glm::length(sum);
  if (len > 1e-9) return sum / len;
  return sample(f, p);
}

namespace detail {

std::int64_t fill_from_nearest(OrientationField& f) {
  const volume::Grid& g = f.grid;
  const std::int64_t sy = g.dims.x, sz = std::int64_t(g.dims.x) * g.dims.y;
  std::vector<std::uint8_t> done(f.own);
  std::vector<std::int64_t> queue;
  auto for_neighbours = [&](std::int64_t i, const glm::ivec3& c, auto&& visit) {
    if (c.x > 0) visit(i - 1);
    if (c.x + 1 < g.dims.x) visit(i + 1);
    if (c.y > 0) visit(i - sy);
    if (c.y + 1 < g.dims.y) visit(i + sy);
    if (c.z > 0) visit(i - sz);
    if (c.z + 1 < g.dims.z) visit(i + sz);
  };
  // Sources next to a hole, found per slab in parallel and queued in index order (the order
  // of the serial scan, which decides ties).
  std::vector<std::vector<std::int64_t>> slab_sources(size_t(g.dims.z));
  parallel_for(0, g.dims.z, [&](std::int64_t kk) {
    const int k = int(kk);
    std::int64_t i = kk * sz;
    for (int j = 0; j < g.dims.y; ++j)
      for (int x = 0; x < g.dims.x; ++x, ++i) {
        if (!f.own[i]) continue;
        bool borders_hole = false;
        for_neighbours(i, {x, j, k}, [&](std::int64_t n) { borders_hole |= !f.own[n]; });
        if (borders_hole) slab_sources[size_t(kk)].push_back(i);
      }
  });
  for (auto& s : slab_sources) {
    queue.insert(queue.end(), s.begin(), s.end());
    s = {};
  }
  std::int64_t filled = 0;
  for (size_t head = 0; head < queue.size(); ++head) {
    const std::int64_t c = queue[head];
    for_neighbours(c, g.coords(c), [&](std::int64_t n) {
      if (done[n]) return;
      done[n] = 1;
      f.direction[n] = f.direction[c];
      queue.push_back(n);
      ++filled;
    });
  }
  return filled;
}

}  // namespace detail
}  // namespace coif::field
