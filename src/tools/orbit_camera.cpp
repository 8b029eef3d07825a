#include "coif/tools/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace coif::tools {

glm::dvec3 toward_eye(const OrbitCamera& c) {
  const double y = glm::radians(c.yaw), p = glm::radians(c.pitch);
  return {std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)};
}

glm::dvec3 eye_position(const OrbitCamera& c) { return c.target + c.distance * toward_eye(c); }

glm::dvec3 camera_up(const OrbitCamera& c) {
  const double y = glm::radians(c.yaw), p = glm::radians(c.pitch);
  return {-std::sin(p) * std::sin(y), std::cos(p), -std::sin(p) * std::cos(y)};
}

glm::dvec3 camera_right(const OrbitCamera& c) {
  return glm::normalize(glm::cross(camera_up(c), toward_eye(c)));
}

double half_height_at_target(const OrbitCamera& c) {
  return c.distance * std::tan(glm::radians(c.fov_y) * 0.5);
}

render::Camera to_render_camera(const OrbitCamera& c) {
  render::Camera cam;
  cam.target = glm::vec3(c.target);
  cam.eye = glm::vec3(eye_position(c));
  cam.up = glm::vec3(camera_up(c));
  cam.projection = c.projection;
  cam.fov_y_degrees = static_cast<float>(c.fov_y);
  cam.ortho_half_height = static_cast<float>(half_height_at_target(c));
  if (c.projection == render::Projection::Orthographic) {
    // The eye of an orthographic camera is only a reference point: pull it well back so
    // nothing in front of the target is clipped when zoomed in (small distance).
    const double back = std::max(c.distance, 500.0);
    cam.eye = glm::vec3(c.target + back * toward_eye(c));
  }
  return cam;
}

ScreenProjection screen_projection(const OrbitCamera& c, glm::dvec2 viewport, double near_cm,
                                   double far_cm) {
  render::Camera cam = to_render_camera(c);
  if (c.projection == render::Projection::Orthographic) near_cm = 0.0;
  return screen_projection(cam, viewport, near_cm, far_cm);
}

Ray pixel_ray(const OrbitCamera& c, glm::dvec2 px, glm::dvec2 viewport) {
  return pixel_ray(screen_projection(c, viewport), px);
}

void orbit(OrbitCamera& c, glm::dvec2 delta_px, double degrees_per_px) {
  c.yaw = std::remainder(c.yaw - delta_px.x * degrees_per_px, 360.0);
  c.pitch = std::clamp(c.pitch + delta_px.y * degrees_per_px, kMinPitch, kMaxPitch);
}

void pan(OrbitCamera& c, glm::dvec2 delta_px, double viewport_height_px) {
  if (!(viewport_height_px > 0.0)) return;
  const double cm_per_px = 2.0 * half_height_at_target(c) / viewport_height_px;
  // The scene follows the cursor, so the target moves the other way.
  c.target += cm_per_px * (-delta_px.x * camera_right(c) + delta_px.y * camera_up(c));
}

void dolly(OrbitCamera& c, double steps, double factor) {
  c.distance = std::clamp(c.distance * std::pow(factor, -steps), kMinDistance, kMaxDistance);
}

void frame(OrbitCamera& c, const glm::dvec3& lo, const glm::dvec3& hi, double aspect,
           double margin) {
  const glm::dvec3 centre = 0.5 * (lo + hi);
  aspect = aspect > 0.0 ? aspect : 1.0;
  const glm::dvec3 z = toward_eye(c), x = camera_right(c), y = camera_up(c);
  const double tan_v = std::tan(glm::radians(c.fov_y) * 0.5), tan_h = tan_v * aspect;
  double distance = 0.0;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    const glm::dvec3 q = p - centre;
    const double cx = std::abs(glm::dot(q, x)) * margin, cy = std::abs(glm::dot(q, y)) * margin;
    const double cz = glm::dot(q, z);
    if (c.projection == render::Projection::Perspective)
      distance = std::max({distance, cz + cx / tan_h, cz + cy / tan_v});
    else  // the half-height at the target must hold every corner's lateral offset
      distance = std::max({distance, cx / tan_h, cy / tan_v});
  }
  c.target = centre;
  c.distance = std::clamp(distance, kMinDistance, kMaxDistance);
}

void set_view(OrbitCamera& c, StandardView v) {
  switch (v) {
    case StandardView::Front: c.yaw = 0.0; c.pitch = 0.0; break;
    case StandardView::Back: c.yaw = 180.0; c.pitch = 0.0; break;
    case StandardView::Left: c.yaw = 90.0; c.pitch = 0.0; break;
    case StandardView::Right: c.yaw = -90.0; c.pitch = 0.0; break;
    case StandardView::Top: c.yaw = 0.0; c.pitch = 90.0; break;
    case StandardView::Bottom: c.yaw = 0.0; c.pitch = -90.0; break;
  }
}

void toggle_projection(OrbitCamera& c) {
  c.projection = c.projection == render::Projection::Perspective
                     ? render::Projection::Orthographic
                     : render::Projection::Perspective;
}

}  // namespace coif::tools
