#pragma once
// An analytic head and body for tests and benchmarks: a sphere head whose cap above `scalp_y`
// is scalp (the rest face), an optional vertical cylinder neck and a sphere torso. Closest
// points are exact per primitive; the union takes the nearest primitive surface.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "coif/volume/volume.h"

namespace coif::test {

class AnalyticBody final : public volume::BodyQuery {
 public:
  glm::dvec3 head_center{0.0};
  double head_radius = 9.0;
  double scalp_y = -1.0;          ///< head points with y > head_center.y + scalp_y are scalp
  bool with_neck = false;
  double neck_radius = 5.0, neck_y0 = -24.0, neck_y1 = -5.0;
  bool with_torso = false;
  glm::dvec3 torso_center{0.0, -38.0, 0.0};
  double torso_radius = 17.0;

  bool inside(const glm::dvec3& p) const override {
    if (glm::length(p - head_center) <= head_radius) return true;
    if (with_neck) {
      const double r = std::hypot(p.x - head_center.x, p.z - head_center.z);
      if (r <= neck_radius && p.y >= neck_y0 && p.y <= neck_y1) return true;
    }
    if (with_torso && glm::length(p - torso_center) <= torso_radius) return true;
    return false;
  }

  volume::BodyPoint closest(const glm::dvec3& p) const override {
    volume::BodyPoint best;
    double best_d = INFINITY;
    auto consider = [&](const glm::dvec3& q, const glm::dvec3& n, volume::BodyPart part) {
      const double d = glm::length(p - q);
      if (d < best_d) { best_d = d; best = {q, n, part}; }
    };
    {
      glm::dvec3 n = p - head_center;
      n = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 1, 0);
      const glm::dvec3 q = head_center + head_radius * n;
      consider(q, n, q.y > head_center.y + scalp_y ? volume::BodyPart::Scalp
                                                   : volume::BodyPart::Face);
    }
    if (with_neck) {
      glm::dvec3 radial(p.x - head_center.x, 0, p.z - head_center.z);
      radial = glm::length(radial) > 0 ? glm::normalize(radial) : glm::dvec3(0, 0, 1);
      const double y = std::clamp(p.y, neck_y0, neck_y1);
      consider(glm::dvec3(head_center.x, y, head_center.z) + neck_radius * radial, radial,
               volume::BodyPart::Neck);
    }
    if (with_torso) {
      glm::dvec3 n = p - torso_center;
      n = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 1, 0);
      consider(torso_center + torso_radius * n, n, volume::BodyPart::Torso);
    }
    return best;
  }
};

}  // namespace coif::test
