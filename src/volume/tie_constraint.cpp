#include "coif/volume/tie_constraint.h"

#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace coif::volume {

Result<TieRing> make_tie_ring(const glm::dvec3& center, const glm::dvec3& normal, double radius,
                              std::string_view where) {
  const double n = glm::length(normal);
  if (!(n > 1e-9) || !std::isfinite(n))
    return bad_input(fmt::format("{}.normal: expected the direction the hair passes through the tie, found "
                                 "[{}, {}, {}]",
                                 where, normal.x, normal.y, normal.z));
  if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z))
    return bad_input(fmt::format("{}.center: expected finite coordinates in cm", where));
  if (!(radius > 0.0) || !std::isfinite(radius))
    return bad_input(fmt::format("{}.radius: expected a radius > 0 cm, found {}", where, radius));
  return TieRing{center, normal / n, radius};
}

Result<TieConstraintStats> apply_tie_constraints(Volume& volume, std::span<const TieRing> ties) {
  TieConstraintStats stats;
  const Grid& g = volume.grid;
  for (const TieRing& t : ties) {
    if (!(glm::length(t.normal) > 0.5) || !(t.radius > 0.0))
      return internal_error("apply_tie_constraints: a tie ring without a unit normal or radius (make_tie_ring)");
    auto take = [&](const glm::ivec3& c) {
      if (!g.contains(c)) return;
      const std::int64_t i = g.index(c);
      if (volume.kind[std::size_t(i)] == CellKind::Body || volume.wall(i)) return;
      volume.kind[std::size_t(i)] = CellKind::Surface;
      volume.direction[std::size_t(i)] = glm::vec3(t.normal);
      ++stats.cells;
    };
    // The cells the slab can touch: the ring's bounding box grown by a cell.
    const double r = t.radius + 1.5 * g.cell;
    const glm::ivec3 lo = g.cell_of(t.center - glm::dvec3(r)), hi = g.cell_of(t.center + glm::dvec3(r));
    bool centre_taken = false;
    const glm::ivec3 centre_cell = g.cell_of(t.center);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          const glm::ivec3 c(x, y, z);
          if (!g.contains(c)) continue;
          const glm::dvec3 d = g.center(c) - t.center;
          const double axial = glm::dot(d, t.normal);
          const double radial = glm::length(d - axial * t.normal);
          if (std::abs(axial) <= g.cell && radial <= t.radius) {
            take(c);
            centre_taken = centre_taken || c == centre_cell;
          }
        }
    if (!centre_taken) take(centre_cell);
  }
  return stats;
}

}  // namespace coif::volume
