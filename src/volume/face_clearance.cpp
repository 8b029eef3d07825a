#include "coif/volume/face_clearance.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "face_clearance_seeds.h"

namespace coif::volume {

Status check_face_clearance(const FaceClearanceOptions& o) {
  if (!(std::isfinite(o.reach) && o.reach >= 0 && o.reach <= 50))
    return bad_input(fmt::format("face clearance reach {} cm is outside [0, 50]; use about 3 cm",
                                 o.reach));
  if (!(o.part_degrees >= 0 && o.part_degrees <= 90))
    return bad_input(fmt::format("face clearance part_degrees {} is outside [0, 90]; use about 55",
                                 o.part_degrees));
  if (!(o.min_forward >= -1 && o.min_forward <= 1))
    return bad_input(fmt::format("face clearance min_forward {} is outside [-1, 1]; use about 0.3",
                                 o.min_forward));
  if (!std::isfinite(o.midline_x))
    return bad_input("face clearance midline_x must be a finite x in cm (0 for a centred head)");
  if (o.surface_margin < 0 || o.surface_margin > 8)
    return bad_input(fmt::format("face clearance surface_margin {} is outside 0..8 cells",
                                 o.surface_margin));
  return {};
}

bool in_front_of_face(const BodyPoint& p, const FaceClearanceOptions& o) {
  return p.part == BodyPart::Face && p.normal.z >= o.min_forward && p.normal.y >= -0.5;
}

glm::dvec3 face_clearance_direction(const glm::dvec3& p, const glm::dvec3& gravity,
                                    const FaceClearanceOptions& o) {
  const glm::dvec3 g = glm::normalize(gravity);
  const double side = p.x > o.midline_x ? 1.0 : (p.x < o.midline_x ? -1.0 : 0.0);
  const double a = o.part_degrees * M_PI / 180.0;
  // The side axis is x made perpendicular to gravity, so the angle to g is exactly part_degrees
  // whatever gravity is (x itself for the default -y).
  glm::dvec3 s = glm::dvec3(1, 0, 0) - glm::dot(glm::dvec3(1, 0, 0), g) * g;
  s = glm::length(s) > 1e-9 ? glm::normalize(s) : glm::dvec3(0.0);
  return glm::normalize(std::cos(a) * g + std::sin(a) * side * s);
}

std::int64_t apply_face_clearance_seeded(Volume& v, const BodyQuery& body,
                                         const glm::dvec3& gravity, const FaceClearanceOptions& o,
                                         std::span<const std::int64_t> seeds) {
  if (!o.enabled || seeds.empty() || !(o.reach > 0)) return 0;
  const Grid& grid = v.grid;
  const int reach_cells = std::max(1, int(std::ceil(o.reach / grid.cell)));
  auto eligible = [&](std::int64_t i) {
    const CellKind k = v.kind[i];
    return k != CellKind::Body && k != CellKind::Surface && k != CellKind::Scalp;
  };
  // Candidates: every cell within reach of a first-layer cell in front of the face; the exact
  // distance is checked below, so the box around each seed only has to cover the ball.
  std::vector<std::uint8_t> candidate(std::size_t(grid.count()), 0);
  for (std::int64_t s : seeds) {
    const glm::ivec3 c = grid.coords(s);
    const glm::ivec3 lo = glm::max(c - reach_cells, glm::ivec3(0));
    const glm::ivec3 hi = glm::min(c + reach_cells, grid.dims - 1);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          const std::int64_t i = grid.index(x, y, z);
          if (eligible(i)) candidate[std::size_t(i)] = 1;
        }
  }
  std::vector<std::int64_t> cells;
  for (std::int64_t i = 0; i < grid.count(); ++i)
    if (candidate[std::size_t(i)]) cells.push_back(i);
  const int m = o.surface_margin;
  auto near_surface = [&](const glm::ivec3& c) {
    if (m == 0) return false;
    const glm::ivec3 lo = glm::max(c - m, glm::ivec3(0));
    const glm::ivec3 hi = glm::min(c + m, grid.dims - 1);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x)
          if (v.kind[grid.index(x, y, z)] == CellKind::Surface) return true;
    return false;
  };
  // Decide in parallel (reads only), then write: the margin test reads kinds this pass sets.
  std::vector<glm::vec3> dir(cells.size(), glm::vec3(0.0f));
  parallel_for(0, std::int64_t(cells.size()), [&](std::int64_t k) {
    const std::int64_t i = cells[std::size_t(k)];
    const glm::ivec3 c = grid.coords(i);
    const glm::dvec3 p = grid.center(c);
    const BodyPoint b = body.closest(p);
    if (!in_front_of_face(b, o) || glm::length(p - b.point) > o.reach) return;
    if (near_surface(c)) return;
    dir[std::size_t(k)] = glm::vec3(face_clearance_direction(p, gravity, o));
  });
  std::int64_t set = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (dir[k] == glm::vec3(0.0f)) continue;
    v.kind[std::size_t(cells[k])] = CellKind::Skin;
    v.direction[std::size_t(cells[k])] = dir[k];
    ++set;
  }
  return set;
}

std::int64_t apply_face_clearance(Volume& v, const BodyQuery& body, const glm::dvec3& gravity,
                                  const FaceClearanceOptions& o) {
  if (!o.enabled) return 0;
  const Grid& grid = v.grid;
  // Seeds: first-layer cells (6-adjacent to the body) whose nearest body point is the front
  // of the face.
  std::vector<std::uint8_t> seed(std::size_t(grid.count()), 0);
  const glm::ivec3 offsets[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  parallel_for(0, grid.count(), [&](std::int64_t i) {
    if (v.kind[std::size_t(i)] == CellKind::Body) return;
    const glm::ivec3 c = grid.coords(i);
    bool touches = false;
    for (const glm::ivec3& d : offsets)
      if (grid.contains(c + d) && v.kind[std::size_t(grid.index(c + d))] == CellKind::Body) {
        touches = true;
        break;
      }
    if (touches && in_front_of_face(body.closest(grid.center(c)), o)) seed[std::size_t(i)] = 1;
  });
  std::vector<std::int64_t> seeds;
  for (std::int64_t i = 0; i < grid.count(); ++i)
    if (seed[std::size_t(i)]) seeds.push_back(i);
  return apply_face_clearance_seeded(v, body, gravity, o, seeds);
}

}  // namespace coif::volume
