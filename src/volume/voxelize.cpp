#include "coif/volume/voxelize.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <glm/geometric.hpp>

#include "coif/volume/triangle_box.h"

namespace coif::volume {
namespace {

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

struct Contribution {
  std::int64_t cell;
  glm::dvec3 weighted_flow;
  double weight;
};

Status validate(const SurfaceView& s, size_t si) {
  if (s.flow.size() != s.vertices.size())
    return bad_input(fmt::format("guide surface {}: {} flow vectors for {} vertices; the flow "
                                 "array needs one vector per vertex", si, s.flow.size(),
                                 s.vertices.size()));
  for (size_t v = 0; v < s.vertices.size(); ++v) {
    if (!finite(s.vertices[v]))
      return bad_input(fmt::format("guide surface {}: vertex {} is not a finite position; fix "
                                   "the strokes this surface was made from", si, v));
    if (!finite(s.flow[v]))
      return bad_input(fmt::format("guide surface {}: the flow at vertex {} is not finite; fix "
                                   "the strokes this surface was made from", si, v));
  }
  const int nv = int(s.vertices.size());
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const glm::ivec3 tri = s.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (tri[k] < 0 || tri[k] >= nv)
        return bad_input(fmt::format("guide surface {}: triangle {} names vertex {}, but the "
                                     "surface has {} vertices", si, t, tri[k], nv));
  }
  return {};
}

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : glm::dvec3(0.0);
}

// Flow at p on triangle (a, b, c) by barycentric interpolation of the (unit) vertex flows.
glm::dvec3 interpolate(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                       const glm::dvec3& c, const glm::dvec3& fa, const glm::dvec3& fb,
                       const glm::dvec3& fc) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double nn = glm::dot(n, n);
  if (!(nn > 0)) return (fa + fb + fc) / 3.0;
  const double wa = glm::dot(glm::cross(c - b, p - b), n) / nn;
  const double wb = glm::dot(glm::cross(a - c, p - c), n) / nn;
  return wa * fa + wb * fb + (1.0 - wa - wb) * fc;
}

}  // namespace

Result<VoxelizeStats> voxelize_surfaces(Volume& volume, std::span<const SurfaceView> surfaces,
                                        Progress& progress) {
  for (size_t si = 0; si < surfaces.size(); ++si) COIF_TRY(validate(surfaces[si], si));
  ProgressStage stage(progress, "volume: voxelizing guide surfaces");
  const Grid& g = volume.grid;
  const double h = g.cell;
  const glm::dvec3 half(0.5 * h);
  // A triangle that only touches a cell (clipped area 0) still marks it, with a weight small
  // enough that any triangle crossing the cell decides its flow.
  const double touch_weight = 1e-9 * h * h;
  std::vector<Contribution> contributions;
  std::int64_t total_triangles = 0, done = 0;
  for (const SurfaceView& s : surfaces) total_triangles += std::int64_t(s.triangles.size());

  for (const SurfaceView& s : surfaces) {
    for (const glm::ivec3& tri : s.triangles) {
      const glm::dvec3 a = s.vertices[tri.x], b = s.vertices[tri.y], c = s.vertices[tri.z];
      const glm::dvec3 fa = unit_or_zero(s.flow[tri.x]), fb = unit_or_zero(s.flow[tri.y]),
                       fc = unit_or_zero(s.flow[tri.z]);
      const glm::dvec3 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
      // Cells whose closed box can touch the triangle's bounding box.
      glm::ivec3 c0 = glm::ivec3(glm::floor((lo - g.origin) / h)) - 1;
      glm::ivec3 c1 = glm::ivec3(glm::floor((hi - g.origin) / h)) + 1;
      c0 = glm::max(c0, glm::ivec3(0));
      c1 = glm::min(c1, g.dims - 1);
      for (int k = c0.z; k <= c1.z; ++k)
        for (int j = c0.y; j <= c1.y; ++j)
          for (int i = c0.x; i <= c1.x; ++i) {
            const glm::dvec3 center = g.center({i, j, k});
            if (!triangle_box_overlap(center, half, a, b, c)) continue;
            glm::dvec3 centroid = (a + b + c) / 3.0;
            const double area = clipped_triangle_area(center - half, center + half, a, b, c,
                                                      &centroid);
            const double w = area + touch_weight;
            contributions.push_back(
                {g.index(i, j, k), w * interpolate(centroid, a, b, c, fa, fb, fc), w});
          }
      if ((++done & 255) == 0) stage.update(double(done) / double(total_triangles));
    }
  }
  // Reduce per cell; sorting keeps the sums in one fixed order, so the result is reproducible.
  std::stable_sort(contributions.begin(), contributions.end(),
                   [](const Contribution& x, const Contribution& y) { return x.cell < y.cell; });
  VoxelizeStats stats;
  for (size_t i = 0; i < contributions.size();) {
    const std::int64_t cell = contributions[i].cell;
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (; i < contributions.size() && contributions[i].cell == cell; ++i) {
      sum += contributions[i].weighted_flow;
      weight += contributions[i].weight;
    }
    if (volume.kind[cell] == CellKind::Body) { ++stats.skipped_removed; continue; }
    // A deleted cell takes the flow under its mark, so a Reset or Undo brings it back.
    if (volume.marks[cell] & kDeleted) ++stats.skipped_removed;
    const double len = glm::length(sum);
    if (!(len > 1e-6 * weight)) { ++stats.cancelled; continue; }
    volume.kind[cell] = CellKind::Surface;
    volume.direction[cell] = glm::vec3(sum / len);
    ++stats.cells;
  }
  return stats;
}

}  // namespace coif::volume
