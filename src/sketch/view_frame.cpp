#include "coif/sketch/view_frame.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace coif::sketch {

ViewFrame view_frame(project::ViewSide side, double yaw_deg) {
  using project::ViewSide;
  switch (side) {
    case ViewSide::Front: return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    case ViewSide::Back: return {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
    case ViewSide::Left: return {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}};
    case ViewSide::Right: return {{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}};
    case ViewSide::Other: break;
  }
  const double a = yaw_deg * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  // R_y(yaw) applied to the front frame's right (+x) and toward (+z).
  return {{c, 0, -s}, {0, 1, 0}, {s, 0, c}};
}

glm::dvec3 to_world(const ViewFrame& f, glm::dvec2 uv, double depth) {
  return uv.x * f.right + uv.y * f.up + depth * f.toward;
}

glm::dvec3 to_view(const ViewFrame& f, const glm::dvec3& p) {
  return {glm::dot(p, f.right), glm::dot(p, f.up), glm::dot(p, f.toward)};
}

glm::dvec2 project_direction(const ViewFrame& f, const glm::dvec3& dir) {
  return {glm::dot(dir, f.right), glm::dot(dir, f.up)};
}

}  // namespace coif::sketch
