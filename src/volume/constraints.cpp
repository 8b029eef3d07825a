#include "coif/volume/constraints.h"

#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "face_clearance_seeds.h"

namespace coif::volume {

glm::dvec3 skin_direction(const glm::dvec3& n_in, const BodyConstraintOptions& o,
                          bool* r_fallback, const glm::dvec3& p) {
  const glm::dvec3 n = glm::normalize(n_in);
  const glm::dvec3 g = glm::normalize(o.gravity);
  // Downhill: gravity less its component into (or out of) the skin. |t| = sin(angle(g, n)).
  const glm::dvec3 t = g - glm::dot(g, n) * n;
  const double len = glm::length(t);
  const double min_len = std::sin(o.parallel_degrees * M_PI / 180.0);
  if (r_fallback != nullptr) *r_fallback = false;
  if (len > min_len && len > 0) return t / len;
  if (r_fallback != nullptr) *r_fallback = true;
  if (o.fallback == SkinFallback::Free) return glm::dvec3(0.0);
  // Outward: away from the vertical axis through axis_point, in the plane perpendicular to
  // gravity, then made tangent (n is within parallel_degrees of g, so little is lost).
  glm::dvec3 r = p - o.axis_point;
  r -= glm::dot(r, g) * g;
  if (glm::length(r) < 1e-9) {
    // On the axis itself: any level direction; the world axis least aligned with g.
    const glm::dvec3 ag = glm::abs(g);
    r = ag.x <= ag.y && ag.x <= ag.z ? glm::dvec3(1, 0, 0)
        : ag.y <= ag.z               ? glm::dvec3(0, 1, 0)
                                     : glm::dvec3(0, 0, 1);
    r -= glm::dot(r, g) * g;
  }
  r -= glm::dot(r, n) * n;
  return glm::normalize(r);
}

glm::dvec3 scalp_direction(const glm::dvec3& n_in, const BodyConstraintOptions& o) {
  const glm::dvec3 n = glm::normalize(n_in);
  if (o.scalp.paper_normal) return n;
  const glm::dvec3 g = glm::normalize(o.gravity);
  // At the top, downhill is undefined (and radial around the highest point, a whorl): free.
  if (-glm::dot(g, n) > std::cos(o.scalp.top_degrees * M_PI / 180.0)) return glm::dvec3(0.0);
  const glm::dvec3 t = g - glm::dot(g, n) * n;
  const double len = glm::length(t);
  if (!(len > 1e-9)) return glm::dvec3(0.0);   // the underside (not scalp on a head)
  return glm::normalize(t / len + o.scalp.lift * n);
}

namespace {

// 1 where a Surface cell lies within `reach` cells on every axis (a separable max filter).
std::vector<std::uint8_t> near_surface_cells(const Volume& v, int reach) {
  const Grid& g = v.grid;
  std::vector<std::uint8_t> a(std::size_t(g.count()), 0), b(a.size(), 0);
  for (std::int64_t i = 0; i < g.count(); ++i)
    a[std::size_t(i)] = v.kind[std::size_t(i)] == CellKind::Surface ? 1 : 0;
  if (reach <= 0) return a;
  for (int axis = 0; axis < 3; ++axis) {
    for (std::int64_t i = 0; i < g.count(); ++i) {
      if (!a[std::size_t(i)]) continue;
      const glm::ivec3 c = g.coords(i);
      for (int d = -reach; d <= reach; ++d) {
        glm::ivec3 q = c;
        q[axis] += d;
        if (g.contains(q)) b[std::size_t(g.index(q))] = 1;
      }
    }
    std::swap(a, b);
    std::fill(b.begin(), b.end(), 0);
  }
  return a;
}

}  // namespace

Result<BodyConstraintStats> apply_body_constraints(Volume& volume, const BodyQuery& body,
                                                   const BodyConstraintOptions& options,
                                                   Progress& progress) {
  const glm::dvec3 g = options.gravity;
  if (!(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z)) || glm::length(g) == 0)
    return bad_input(fmt::format("body constraints: gravity ({}, {}, {}) is not a finite non-zero "
                                 "direction; use (0, -1, 0) for +y up", g.x, g.y, g.z));
  if (!(options.parallel_degrees >= 0 && options.parallel_degrees < 90))
    return bad_input(fmt::format("body constraints: parallel_degrees {} is outside [0, 90); use "
                                 "a small angle such as 5", options.parallel_degrees));
  const ScalpFlowOptions& so = options.scalp;
  if (!(std::isfinite(so.lift) && so.lift >= 0))
    return bad_input(fmt::format("body constraints: scalp lift {} must be a finite number >= 0 "
                                 "(0.6 lifts hair 31 degrees off the scalp)", so.lift));
  if (!(so.top_degrees >= 0 && so.top_degrees < 90))
    return bad_input(fmt::format("body constraints: scalp top_degrees {} is outside [0, 90); use "
                                 "about 25", so.top_degrees));
  if (so.surface_reach < 0 || so.surface_reach > 16)
    return bad_input(fmt::format("body constraints: scalp surface_reach {} is outside [0, 16] "
                                 "cells; use 2", so.surface_reach));
  if (auto s = check_face_clearance(options.face); !s) {
    s.error().prepend("body constraints");
    return s.error();
  }
  ProgressStage stage(progress, "volume: scalp and skin constraints");
  const Grid& grid = volume.grid;
  std::atomic<std::int64_t> scalp{0}, skin{0}, fallback{0}, scalp_top{0}, scalp_near{0};
  const std::vector<std::uint8_t> near_surface =
      so.paper_normal || so.surface_reach == 0 ? std::vector<std::uint8_t>()
                                               : near_surface_cells(volume, so.surface_reach);
  std::mutex seeds_mutex;
  std::vector<std::int64_t> face_seeds;
  const glm::ivec3 offsets[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  parallel_for_dynamic(0, grid.dims.z, [&](std::int64_t kk) {
    const int k = int(kk);
    std::int64_t n_scalp = 0, n_skin = 0, n_fallback = 0, n_top = 0, n_near = 0;
    std::vector<std::int64_t> seeds;
    for (int j = 0; j < grid.dims.y; ++j)
      for (int i = 0; i < grid.dims.x; ++i) {
        const std::int64_t idx = grid.index(i, j, k);
        const CellKind kind = volume.kind[idx];
        if (kind == CellKind::Body || kind == CellKind::Surface) continue;
        bool touches = false;
        for (const glm::ivec3& o : offsets) {
          const glm::ivec3 c(i + o.x, j + o.y, k + o.z);
          if (grid.contains(c) && volume.kind[grid.index(c)] == CellKind::Body) {
            touches = true;
            break;
          }
        }
        if (!touches) continue;
        const glm::dvec3 centre = grid.center({i, j, k});
        const BodyPoint p = body.closest(centre);
        if (p.part == BodyPart::Scalp) {
          const glm::dvec3 d = scalp_direction(p.normal, options);
          const bool near = !near_surface.empty() && near_surface[std::size_t(idx)];
          if (near || glm::length(d) == 0) {
            volume.kind[idx] = CellKind::Free;
            volume.direction[idx] = glm::vec3(0.0f);
            ++(near ? n_near : n_top);
            continue;
          }
          volume.kind[idx] = CellKind::Scalp;
          volume.direction[idx] = glm::vec3(d);
          ++n_scalp;
          continue;
        }
        if (options.face.enabled && in_front_of_face(p, options.face)) seeds.push_back(idx);
        bool fell_back = false;
        const glm::dvec3 t = skin_direction(p.normal, options, &fell_back, centre);
        if (fell_back) ++n_fallback;
        if (glm::length(t) == 0) {
          volume.kind[idx] = CellKind::Free;
          volume.direction[idx] = glm::vec3(0.0f);
          continue;
        }
        volume.kind[idx] = CellKind::Skin;
        volume.direction[idx] = glm::vec3(t);
        ++n_skin;
      }
    scalp += n_scalp;
    skin += n_skin;
    fallback += n_fallback;
    scalp_top += n_top;
    scalp_near += n_near;
    if (!seeds.empty()) {
      std::lock_guard lock(seeds_mutex);
      face_seeds.insert(face_seeds.end(), seeds.begin(), seeds.end());
    }
  }, 1);
  BodyConstraintStats st;
  st.scalp = scalp.load();
  st.skin = skin.load();
  st.fallback = fallback.load();
  st.scalp_top = scalp_top.load();
  st.scalp_near_surface = scalp_near.load();
  // Every first-layer cell is set above, so the face rule sees the final scalp layer (which it
  // leaves alone). Seed order does not change the result: each cell's outcome depends only on it.
  st.face = apply_face_clearance_seeded(volume, body, g, options.face, face_seeds);
  return st;
}

}  // namespace coif::volume
