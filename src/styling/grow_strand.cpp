#include "coif/styling/grow_strand.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "coif/field/orientation_field.h"
#include "coif/head/head_model.h"

namespace coif::styling {

std::optional<StrandPatch> grow_strand(const field::OrientationField& field,
                                       const head::HeadModel* head, const glm::dvec3& root,
                                       const glm::dvec3& normal, const GrowStrandParams& params) {
  const volume::Grid& g = field.grid;
  const double step = params.step > 0.0 ? params.step : 0.5 * g.cell;
  const glm::dvec3 lo = g.box_min(), hi = g.box_max();
  auto in_box = [&](const glm::dvec3& p) {
    return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
  };
  std::vector<glm::vec3> path{glm::vec3(root)};
  glm::dvec3 p = root;
  glm::dvec3 dir = glm::length(normal) > 0.0 ? glm::normalize(normal) : glm::dvec3(0.0, 1.0, 0.0);
  double grown = 0.0;
  for (int k = 0; k < params.max_steps && grown < params.length; ++k) {
    if (k > 0) {
      glm::dvec3 f = field::sample(field, p);
      if (glm::dot(f, dir) < 0.0) f = -f;
      if (glm::length(f) > 0.5) dir = glm::normalize(f);
    }
    const double h = std::min(step, params.length - grown);
    const glm::dvec3 q = p + h * dir;
    if (!in_box(q)) break;
    if (head && head->inside(q)) break;
    p = q;
    grown += h;
    path.push_back(glm::vec3(p));
  }
  if (path.size() < 2) return std::nullopt;
  StrandPatch out;
  const int n = std::max(2, params.points);
  resample_polyline(path, n, out.positions);
  out.radius.resize(std::size_t(n));
  for (int k = 0; k < n; ++k) {
    const double t = double(k) / double(n - 1);
    out.radius[std::size_t(k)] = float(params.root_radius + (params.tip_radius - params.root_radius) * t);
  }
  return out;
}

}  // namespace coif::styling
