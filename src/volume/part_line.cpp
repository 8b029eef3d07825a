#include "coif/volume/part_line.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"

namespace coif::volume {

namespace {

struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  glm::dvec3 point{0.0}, tangent{0.0};
};

Nearest nearest_on(std::span<const glm::dvec3> line, const glm::dvec3& p) {
  Nearest best;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const glm::dvec3 a = line[k], b = line[k + 1], ab = b - a;
    const double l2 = glm::dot(ab, ab);
    const double t = l2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    const glm::dvec3 q = a + t * ab;
    const double d = glm::length(p - q);
    if (d < best.distance) {
      best.distance = d;
      best.point = q;
      best.tangent = l2 > 0.0 ? ab / std::sqrt(l2) : glm::dvec3(0.0);
    }
  }
  return best;
}

double smoothstep(double e0, double e1, double x) {
  const double u = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

glm::dvec3 part_direction(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& q,
                          const glm::dvec3& t, double cell_size, double lift) {
  glm::dvec3 away = p - q;
  away -= glm::dot(away, n) * n;
  away -= glm::dot(away, t) * t;
  const double len = glm::length(away);
  const double ramp = std::min(1.0, glm::length(p - q) / (0.5 * cell_size));
  if (!(len > 1e-9) || ramp <= 0.0) return n;
  return glm::normalize(ramp * away / len + lift * n);
}

Result<PartLineStats> apply_part_lines(Volume& volume, const BodyQuery& body,
                                       std::span<const std::vector<glm::dvec3>> lines,
                                       const PartLineOptions& options) {
  if (!(options.reach > 0.0) || !std::isfinite(options.reach))
    return bad_input(fmt::format("part lines: reach must be a finite number > 0 cm, found {}", options.reach));
  if (!(options.lift >= 0.0) || !std::isfinite(options.lift))
    return bad_input(fmt::format("part lines: lift must be a finite number >= 0, found {}", options.lift));
  // Each line on the body's surface, so distances are measured along the scalp's layer.
  std::vector<std::vector<glm::dvec3>> on_body;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& line : lines) {
    if (line.size() < 2) continue;
    auto& out = on_body.emplace_back();
    for (const glm::dvec3& p : line) {
      out.push_back(body.closest(p).point);
      lo = glm::min(lo, out.back());
      hi = glm::max(hi, out.back());
    }
  }
  PartLineStats stats;
  if (on_body.empty()) return stats;
  const Grid& g = volume.grid;
  const double reach = options.reach;
  // Only cells within reach (plus a cell) of the lines' bounds can be touched.
  const double pad = reach + 2.0 * g.cell;
  std::atomic<std::int64_t> touched{0};
  const glm::ivec3 dims = g.dims;
  parallel_for(0, std::int64_t(dims.z), [&](std::int64_t z) {
    std::int64_t local = 0;
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const glm::ivec3 c(x, y, int(z));
        const std::int64_t i = g.index(c);
        if (volume.kind[std::size_t(i)] == CellKind::Body || volume.kind[std::size_t(i)] == CellKind::Surface) continue;
        const glm::dvec3 centre = g.center(c);
        if (glm::any(glm::lessThan(centre, lo - pad)) || glm::any(glm::greaterThan(centre, hi + pad))) continue;
        bool next_to_body = false;
        for (int a = 0; a < 3 && !next_to_body; ++a)
          for (int s = -1; s <= 1 && !next_to_body; s += 2) {
            glm::ivec3 nb = c;
            nb[a] += s;
            next_to_body = g.contains(nb) && volume.kind[std::size_t(g.index(nb))] == CellKind::Body;
          }
        if (!next_to_body) continue;
        const BodyPoint bp = body.closest(centre);
        if (bp.part != BodyPart::Scalp) continue;
        Nearest best;
        for (const auto& line : on_body) {
          const Nearest n = nearest_on(line, bp.point);
          if (n.distance < best.distance) best = n;
        }
        if (!(best.distance <= reach)) continue;
        const glm::dvec3 part = part_direction(bp.point, bp.normal, best.point, best.tangent, g.cell, options.lift);
        const double s = smoothstep(0.5 * reach, reach, best.distance);
        const glm::dvec3 own(volume.direction[std::size_t(i)]);
        glm::dvec3 dir;
        if (volume.kind[std::size_t(i)] == CellKind::Scalp && glm::length(own) > 0.0) {
          dir = (1.0 - s) * part + s * own;
          if (!(glm::length(dir) > 1e-6)) dir = part;
        } else {
          if (s > 0.5) continue;  // a free cell stays free where the part has faded
          dir = part;
        }
        volume.kind[std::size_t(i)] = CellKind::Scalp;
        volume.direction[std::size_t(i)] = glm::vec3(glm::normalize(dir));
        ++local;
      }
    touched += local;
  });
  stats.cells = touched;
  return stats;
}

}  // namespace coif::volume
