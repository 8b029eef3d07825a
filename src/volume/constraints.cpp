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
  if (auto s = check_face_clearance(options.face); !s) {
    s.error().prepend("body constraints");
    return s.error();
  }
  ProgressStage stage(progress, "volume: scalp and skin constraints");
  const Grid& grid = volume.grid;
  std::atomic<std::int64_t> scalp{0}, skin{0}, fallback{0};
  std::mutex seeds_mutex;
  std::vector<std::int64_t> face_seeds;
  const glm::ivec3 offsets[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  parallel_for_dynamic(0, grid.dims.z, [&](std::int64_t kk) {
    const int k = int(kk);
    std::int64_t n_scalp = 0, n_skin = 0, n_fallback = 0;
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
          volume.kind[idx] = CellKind::Scalp;
          volume.direction[idx] = glm::vec3(glm::normalize(p.normal));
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
    if (!seeds.empty()) {
      std::lock_guard lock(seeds_mutex);
      face_seeds.insert(face_seeds.end(), seeds.begin(), seeds.end());
    }
  }, 1);
  BodyConstraintStats st{scalp.load(), skin.load(), fallback.load(), 0};
  // Every first-layer cell is set above, so the face rule sees the final scalp layer (which it
  // leaves alone). Seed order does not change the result: each cell's outcome depends only on it.
  st.face = apply_face_clearance_seeded(volume, body, g, options.face, face_seeds);
  return st;
}

}  // namespace coif::volume
