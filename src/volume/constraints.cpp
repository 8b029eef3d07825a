#include "coif/volume/constraints.h"

#include <atomic>
#include <cmath>
#include <fmt/format.h>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"

namespace coif::volume {

glm::dvec3 skin_direction(const glm::dvec3& n_in, const BodyConstraintOptions& o,
                          bool* r_fallback) {
  const glm::dvec3 n = glm::normalize(n_in);
  const glm::dvec3 g = glm::normalize(o.gravity);
  const glm::dvec3 t = glm::cross(g, n);
  const double len = glm::length(t);
  const double min_len = std::sin(o.parallel_degrees * M_PI / 180.0);
  if (r_fallback != nullptr) *r_fallback = false;
  if (len > min_len && len > 0) return t / len;
  if (r_fallback != nullptr) *r_fallback = true;
  if (o.fallback == SkinFallback::Free) return glm::dvec3(0.0);
  // The world axis least aligned with n gives the best-conditioned cross product.
  const glm::dvec3 an = glm::abs(n);
  glm::dvec3 e(0.0);
  if (an.x <= an.y && an.x <= an.z) e.x = 1;
  else if (an.y <= an.z) e.y = 1;
  else e.z = 1;
  return glm::normalize(glm::cross(e, n));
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
  ProgressStage stage(progress, "volume: scalp and skin constraints");
  const Grid& grid = volume.grid;
  std::atomic<std::int64_t> scalp{0}, skin{0}, fallback{0};
  const glm::ivec3 offsets[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  parallel_for_dynamic(0, grid.dims.z, [&](std::int64_t kk) {
    const int k = int(kk);
    std::int64_t n_scalp = 0, n_skin = 0, n_fallback = 0;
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
        const BodyPoint p = body.closest(grid.center({i, j, k}));
        if (p.part == BodyPart::Scalp) {
          volume.kind[idx] = CellKind::Scalp;
          volume.direction[idx] = glm::vec3(glm::normalize(p.normal));
          ++n_scalp;
          continue;
        }
        bool fell_back = false;
        const glm::dvec3 t = skin_direction(p.normal, options, &fell_back);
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
  }, 1);
  return BodyConstraintStats{scalp.load(), skin.load(), fallback.load()};
}

}  // namespace coif::volume
