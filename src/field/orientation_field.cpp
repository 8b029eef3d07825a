#include "coif/field/orientation_field.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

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

std::int64_t normalise_and_fill(const std::vector<glm::dvec3>& raw, double min_length,
                                OrientationField& f) {
  const volume::Grid& g = f.grid;
  const std::int64_t n = g.count();
  f.direction.assign(n, glm::vec3(0.0f));
  std::vector<std::int64_t> queue;
  queue.reserve(size_t(n));
  for (std::int64_t i = 0; i < n; ++i) {
    const double len = glm::length(raw[i]);
    if (f.own[i] && len > min_length) {
      f.direction[i] = glm::vec3(raw[i] / len);
      queue.push_back(i);
    } else {
      f.own[i] = 0;
    }
  }
  if (queue.empty()) return 0;
  std::vector<std::uint8_t> done(f.own);
  const std::int64_t sy = g.dims.x, sz = std::int64_t(g.dims.x) * g.dims.y;
  std::int64_t filled = 0;
  for (size_t head = 0; head < queue.size(); ++head) {
    const std::int64_t i = queue[head];
    const glm::ivec3 c = g.coords(i);
    auto visit = [&](std::int64_t j) {
      if (done[j]) return;
      done[j] = 1;
      f.direction[j] = f.direction[i];
      queue.push_back(j);
      ++filled;
    };
    if (c.x > 0) visit(i - 1);
    if (c.x + 1 < g.dims.x) visit(i + 1);
    if (c.y > 0) visit(i - sy);
    if (c.y + 1 < g.dims.y) visit(i + sy);
    if (c.z > 0) visit(i - sz);
    if (c.z + 1 < g.dims.z) visit(i + sz);
  }
  return filled;
}

}  // namespace detail
}  // namespace coif::field
