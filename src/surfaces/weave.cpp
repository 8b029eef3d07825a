#include "coif/surfaces/weave.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"

namespace coif::surfaces {
namespace {

using glm::dvec3;

// Centripetal Catmull-Rom segment p1 -> p2 at t in [0, 1]; a missing or coincident neighbour is
// replaced by the mirror image of the far end, so touching splines never divide by zero.
dvec3 cr_point(const dvec3* p0, const dvec3& p1, const dvec3& p2, const dvec3* p3, double t,
               double eps) {
  const double l12 = glm::length(p2 - p1);
  if (l12 <= eps) return p1;
  const dvec3 q0 = (p0 && glm::length(p1 - *p0) > eps) ? *p0 : 2.0 * p1 - p2;
  const dvec3 q3 = (p3 && glm::length(*p3 - p2) > eps) ? *p3 : 2.0 * p2 - p1;
  const double d0 = std::sqrt(glm::length(p1 - q0));
  const double d1 = std::sqrt(l12);
  const double d2 = std::sqrt(glm::length(q3 - p2));
  const dvec3 m1 = ((p1 - q0) / d0 - (p2 - q0) / (d0 + d1) + (p2 - p1) / d1) * d1;
  const dvec3 m2 = ((p2 - p1) / d1 - (q3 - p1) / (d1 + d2) + (q3 - p2) / d2) * d1;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * p1 + (t3 - 2 * t2 + t) * m1 + (-2 * t3 + 3 * t2) * p2 +
         (t3 - t2) * m2;
}

}  // namespace

Result<GuideSurface> weave_surface(std::span<const sketch::Spline3> splines,
                                   const WeaveOptions& o, std::string_view where,
                                   std::span<const std::string> names) {
  const std::size_t K = splines.size();
  auto name = [&](std::size_t k) {
    return k < names.size() ? names[k] : fmt::format("spline {}", k);
  };
  if (K < 2)
    return bad_input(fmt::format("{}: a guide surface needs at least 2 strokes, found {}; add a "
                                 "neighbouring stroke to the surface's \"strokes\"",
                                 where, K));
  if (o.samples < 2 || o.samples > 1000)
    return bad_input(fmt::format("{}.samples: expected 2 to 1000 points per spline, found {}",
                                 where, o.samples));
  const int N = o.samples;
  std::vector<sketch::ArcSamples<dvec3>> rows(K);
  double scale = 0, mean_length = 0;
  for (std::size_t k = 0; k < K; ++k) {
    if (splines[k].points.size() < 2 || !sketch::is_finite(splines[k]))
      return bad_input(fmt::format("{}: {} has non-finite or too few points", where, name(k)));
    rows[k] = sketch::sample_by_arc_length(splines[k], N);
    for (const auto& p : rows[k].points) scale = std::max(scale, glm::length(p));
    mean_length += rows[k].length / double(K);
  }
  const double eps = 1e-9 * std::max(scale, 1.0);
  for (std::size_t k = 0; k < K; ++k)
    if (!(rows[k].length > 1e-6))
      return bad_input(fmt::format("{}: {} has zero length; move its control points apart or "
                                   "remove it from the surface",
                                   where, name(k)));
  // Direction repair: make each spline run the same way as its predecessor.
  for (std::size_t k = 1; k < K; ++k) {
    const auto& a = rows[k - 1].points;
    const auto& b = rows[k].points;
    const double same = glm::length(b.front() - a.front()) + glm::length(b.back() - a.back());
    const double rev = glm::length(b.front() - a.back()) + glm::length(b.back() - a.front());
    if (rev < same) {
      std::reverse(rows[k].points.begin(), rows[k].points.end());
      std::reverse(rows[k].tangents.begin(), rows[k].tangents.end());
      for (auto& t : rows[k].tangents) t = -t;
      log::warning("{}: {} runs the opposite way to {}; reversed it so the flow agrees",
                   where, name(k), name(k - 1));
    }
  }
  // Coincidence and crossing of neighbours.
  for (std::size_t k = 0; k + 1 < K; ++k) {
    double widest = 0;
    dvec3 prev_n(0.0);
    for (int j = 0; j < N; ++j) {
      const dvec3 a = rows[k + 1].points[j] - rows[k].points[j];
      widest = std::max(widest, glm::length(a));
      const dvec3 n = glm::cross(rows[k].tangents[j] + rows[k + 1].tangents[j], a);
      if (glm::length(n) <= 1e-6 * std::max(glm::length(a), eps)) continue;
      if (glm::length(prev_n) > 0 && glm::dot(glm::normalize(n), prev_n) < -0.5)
        return bad_input(fmt::format(
            "{}: {} and {} cross near {:.0f}% of their length, at ({:.1f}, {:.1f}, {:.1f}) cm, "
            "so the surface would fold over itself; redraw one of them so they do not cross "
            "there, set a depth on one of their points so the lifted curves stay side by side, "
            "or make two surfaces",
            where, name(k), name(k + 1), 100.0 * j / (N - 1), rows[k].points[j].x,
            rows[k].points[j].y, rows[k].points[j].z));
      prev_n = glm::normalize(n);
    }
    if (widest <= 1e-6)
      return bad_input(fmt::format("{}: {} and {} coincide; remove one of them from the surface",
                                   where, name(k), name(k + 1)));
  }
  // Cross subdivisions per gap, as dense as along the splines.
  const double along = mean_length / double(N - 1);
  std::vector<int> cross(K - 1, std::max(o.cross, 1));
  if (o.cross <= 0) {
    for (std::size_t k = 0; k + 1 < K; ++k) {
      double widest = 0;
      for (int j = 0; j < N; ++j)
        widest = std::max(widest, glm::length(rows[k + 1].points[j] - rows[k].points[j]));
      cross[k] = std::clamp(static_cast<int>(std::ceil(widest / std::max(along, 1e-9))), 1,
                            std::max(o.max_cross, 1));
    }
  }
  int C = 1;
  for (int m : cross) C += m;
  GuideSurface s;
  s.name = std::string(where);
  s.rows = N;
  s.columns = C;
  s.vertices.resize(static_cast<std::size_t>(N) * C);
  s.flow.resize(s.vertices.size());
  for (int j = 0; j < N; ++j) {
    int c = 0;
    for (std::size_t k = 0; k + 1 < K; ++k) {
      const dvec3* p0 = k > 0 ? &rows[k - 1].points[j] : nullptr;
      const dvec3* p3 = k + 2 < K ? &rows[k + 2].points[j] : nullptr;
      const int last = (k + 2 == K) ? cross[k] : cross[k] - 1;
      for (int m = 0; m <= last; ++m, ++c) {
        const double t = double(m) / cross[k];
        const std::size_t vi = static_cast<std::size_t>(j) * C + c;
        s.vertices[vi] = cr_point(p0, rows[k].points[j], rows[k + 1].points[j], p3, t, eps);
        const dvec3 f = (1 - t) * rows[k].tangents[j] + t * rows[k + 1].tangents[j];
        const double len = glm::length(f);
        if (!(len > 1e-6))
          return bad_input(fmt::format(
              "{}: {} and {} run in opposite directions at {:.0f}% of their length, so the flow "
              "between them is undefined; redraw one of them",
              where, name(k), name(k + 1), 100.0 * j / (N - 1)));
        s.flow[vi] = f / len;
      }
    }
  }
  auto area2 = [&](int a, int b, int c) {
    return glm::length(glm::cross(s.vertices[b] - s.vertices[a], s.vertices[c] - s.vertices[a]));
  };
  const double min_area2 = 1e-12 * std::max(along * along, 1e-12);
  for (int j = 0; j + 1 < N; ++j)
    for (int c = 0; c + 1 < C; ++c) {
      const int v00 = j * C + c, v01 = j * C + c + 1, v10 = (j + 1) * C + c, v11 = v10 + 1;
      const bool diag = glm::length(s.vertices[v11] - s.vertices[v00]) <=
                        glm::length(s.vertices[v10] - s.vertices[v01]);
      glm::ivec3 tris[2];
      if (diag) {
        tris[0] = {v00, v10, v11};
        tris[1] = {v00, v11, v01};
      } else {
        tris[0] = {v00, v10, v01};
        tris[1] = {v01, v10, v11};
      }
      for (const auto& t : tris)
        if (area2(t.x, t.y, t.z) > min_area2) s.triangles.push_back(t);
    }
  for (const auto& p : s.vertices)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return internal_error(fmt::format("{}: weaving produced a non-finite vertex", where));
  return s;
}

}  // namespace coif::surfaces
