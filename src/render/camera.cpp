#include "coif/render/camera.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace coif::render {

std::string_view to_string(ViewPreset preset) {
  switch (preset) {
    case ViewPreset::Front: return "front";
    case ViewPreset::Back: return "back";
    case ViewPreset::Left: return "left";
    case ViewPreset::Right: return "right";
    case ViewPreset::ThreeQuarter: return "three-quarter";
  }
  return "front";
}

Result<ViewPreset> parse_view_preset(std::string_view text) {
  if (text == "front") return ViewPreset::Front;
  if (text == "back") return ViewPreset::Back;
  if (text == "left") return ViewPreset::Left;
  if (text == "right") return ViewPreset::Right;
  if (text == "three-quarter" || text == "three_quarter" || text == "34")
    return ViewPreset::ThreeQuarter;
  return bad_input(fmt::format(
      "unknown view \"{}\": use one of front, back, left, right, three-quarter", text));
}

Camera frame_bounds(ViewPreset preset, const glm::vec3& lo, const glm::vec3& hi, float aspect,
                    Projection projection, float fov_y_degrees, float margin) {
  glm::vec3 dir{0.0f, 0.0f, 1.0f};
  switch (preset) {
    case ViewPreset::Front: dir = {0.0f, 0.0f, 1.0f}; break;
    case ViewPreset::Back: dir = {0.0f, 0.0f, -1.0f}; break;
    case ViewPreset::Left: dir = {1.0f, 0.0f, 0.0f}; break;
    case ViewPreset::Right: dir = {-1.0f, 0.0f, 0.0f}; break;
    case ViewPreset::ThreeQuarter: dir = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f)); break;
  }
  const glm::vec3 centre = 0.5f * (lo + hi);
  aspect = aspect > 0.0f ? aspect : 1.0f;
  Camera cam;
  cam.target = centre;
  cam.up = {0.0f, 1.0f, 0.0f};
  cam.projection = projection;
  cam.fov_y_degrees = fov_y_degrees;
  // Camera frame: z toward the eye, x to the image's right, y up.
  const glm::vec3 z = dir;
  const glm::vec3 x = glm::normalize(glm::cross(cam.up, z));
  const glm::vec3 y = glm::cross(z, x);
  const float tan_v = std::tan(glm::radians(fov_y_degrees) * 0.5f);
  const float tan_h = tan_v * aspect;
  float distance = 0.0f, half_height = 0.0f, depth = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    const glm::vec3 q = p - centre;
    const float cx = std::abs(glm::dot(q, x)) * margin, cy = std::abs(glm::dot(q, y)) * margin;
    const float cz = glm::dot(q, z);
    // The corner is inside the view when its lateral offset fits the frustum at its depth.
    distance = std::max({distance, cz + cx / tan_h, cz + cy / tan_v});
    half_height = std::max({half_height, cy, cx / aspect});
    depth = std::max(depth, std::abs(cz));
  }
  if (projection == Projection::Perspective) {
    cam.eye = centre + dir * std::max(distance, 1e-3f);
  } else {
    cam.ortho_half_height = std::max(half_height, 1e-3f);
    cam.eye = centre + dir * (2.0f * depth + 1.0f);
  }
  return cam;
}

namespace {
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

Status validate(const Camera& c) {
  if (!finite(c.eye) || !finite(c.target) || !finite(c.up))
    return bad_input("camera: eye, target and up must be finite numbers");
  const glm::vec3 d = c.target - c.eye;
  if (glm::length(d) < 1e-6f)
    return bad_input("camera: eye and target are the same point: move the eye away from the target");
  if (glm::length(glm::cross(glm::normalize(d), c.up)) < 1e-6f)
    return bad_input("camera: up is zero or parallel to the view direction: choose another up vector");
  if (c.projection == Projection::Perspective) {
    if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
      return bad_input(fmt::format("camera: fov_y_degrees = {} must be in (0, 180)", c.fov_y_degrees));
  } else if (!(c.ortho_half_height > 0.0f) || !std::isfinite(c.ortho_half_height)) {
    return bad_input(fmt::format("camera: ortho_half_height = {} must be a positive number of cm",
                                 c.ortho_half_height));
  }
  if (c.near_cm || c.far_cm) {
    if (!c.near_cm || !c.far_cm)
      return bad_input("camera: set both near_cm and far_cm, or neither");
    const bool ok = *c.near_cm < *c.far_cm &&
                    (c.projection == Projection::Orthographic || *c.near_cm > 0.0f);
    if (!ok)
      return bad_input(fmt::format(
          "camera: clip planes near_cm = {}, far_cm = {} must satisfy {}near < far", *c.near_cm,
          *c.far_cm, c.projection == Projection::Perspective ? "0 < " : ""));
  }
  return {};
}

glm::mat4 view_matrix(const Camera& c) { return glm::lookAtRH(c.eye, c.target, c.up); }

glm::vec3 forward(const Camera& c) { return glm::normalize(c.target - c.eye); }

glm::mat4 projection_matrix(const Camera& c, float aspect, float near_cm, float far_cm) {
  glm::mat4 p;
  if (c.projection == Projection::Perspective) {
    p = glm::perspectiveRH_ZO(glm::radians(c.fov_y_degrees), aspect, near_cm, far_cm);
  } else {
    const float h = c.ortho_half_height;
    p = glm::orthoRH_ZO(-h * aspect, h * aspect, -h, h, near_cm, far_cm);
  }
  p[1][1] = -p[1][1];  // Vulkan's clip-space y points down
  return p;
}

}  // namespace coif::render
