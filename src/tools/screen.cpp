#include "coif/tools/screen.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

namespace coif::tools {

ScreenProjection screen_projection(const render::Camera& camera, glm::dvec2 viewport,
                                   double near_cm, double far_cm) {
  const float n = camera.near_cm ? *camera.near_cm : static_cast<float>(near_cm);
  const float f = camera.far_cm ? *camera.far_cm : static_cast<float>(far_cm);
  const float aspect = viewport.y > 0.0 ? static_cast<float>(viewport.x / viewport.y) : 1.0f;
  glm::mat4 proj = render::projection_matrix(camera, aspect, n, f);
  proj[1][1] = -proj[1][1];  // back to NDC y up (see screen.h)
  ScreenProjection s;
  s.world_to_clip = glm::dmat4(proj) * glm::dmat4(render::view_matrix(camera));
  s.viewport = viewport;
  s.orthographic = camera.projection == render::Projection::Orthographic;
  return s;
}

std::optional<glm::dvec3> to_pixel(const ScreenProjection& s, const glm::dvec3& world) {
  const glm::dvec4 c = s.world_to_clip * glm::dvec4(world, 1.0);
  if (c.w <= 1e-12) return std::nullopt;
  const glm::dvec3 ndc = glm::dvec3(c) / c.w;
  return glm::dvec3((ndc.x * 0.5 + 0.5) * s.viewport.x, (0.5 - ndc.y * 0.5) * s.viewport.y,
                    ndc.z);
}

glm::dvec3 from_pixel(const ScreenProjection& s, glm::dvec2 px, double ndc_z) {
  const glm::dvec4 ndc(px.x / s.viewport.x * 2.0 - 1.0, 1.0 - px.y / s.viewport.y * 2.0, ndc_z,
                       1.0);
  const glm::dvec4 w = glm::inverse(s.world_to_clip) * ndc;
  return glm::dvec3(w) / w.w;
}

Ray pixel_ray(const ScreenProjection& s, glm::dvec2 px) {
  const glm::dvec3 a = from_pixel(s, px, 0.0), b = from_pixel(s, px, 1.0);
  return {a, glm::normalize(b - a)};
}

glm::dvec3 view_direction(const ScreenProjection& s, glm::dvec2 px) {
  return pixel_ray(s, px).direction;
}

double pixels_per_cm(const ScreenProjection& s, const glm::dvec3& world) {
  const auto p = to_pixel(s, world);
  if (!p) return 0.0;
  // The world distance covered by one pixel across the view at that depth.
  const glm::dvec3 q = from_pixel(s, glm::dvec2(p->x + 1.0, p->y), p->z);
  const double cm_per_px = glm::length(q - world);
  return cm_per_px > 0.0 ? 1.0 / cm_per_px : 0.0;
}

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, double* t_out) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = t;
  return glm::length(p - (a + t * ab));
}

}  // namespace coif::tools
