#include "coif/styling/extend.h"

#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/field/orientation_field.h"
#include "coif/head/head_model.h"
#include "coif/styling/strand_ops.h"

namespace coif::styling {

Status check(const ExtendParams& p) {
  if (!(p.length > 0.0) || !std::isfinite(p.length))
    return bad_input(fmt::format("extend: length must be a finite number > 0 cm, found {}", p.length));
  if (!(p.max_step > 0.0) || !std::isfinite(p.max_step))
    return bad_input(fmt::format("extend: max_step must be a finite number > 0 cm, found {}", p.max_step));
  return {};
}

namespace {

bool in_box(const volume::Grid& g, const glm::dvec3& p) {
  const glm::dvec3 lo = g.box_min(), hi = g.box_max();
  return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
}

}  // namespace

Status extend(Strands& strands, const Mask& mask, const ExtendParams& params,
              const ToolContext& ctx) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "extend"));
  const std::size_t n = strands.strand_count();
  const field::OrientationField* field = params.follow_field ? ctx.field : nullptr;
  std::vector<StrandPatch> patches(n);
  parallel_for_dynamic(0, std::int64_t(n), [&](std::int64_t i) {
    if (!mask[std::size_t(i)]) return;
    const auto pts = strands.strand_positions(std::size_t(i));
    const std::size_t m = pts.size();
    std::vector<double> s;
    arc_lengths(pts, s);
    const double old_length = s.back();
    const double spacing = std::min(params.max_step, old_length > 0.0 ? old_length / double(m - 1)
                                                                      : params.max_step);
    const int steps = std::max(1, int(std::ceil(params.length / spacing - 1e-9)));
    const double h = params.length / double(steps);
    // Tip tangent: the last segment with a length (a zero-length strand grows along +y's
    // opposite, gravity, for lack of anything better).
    glm::dvec3 dir(0.0, -1.0, 0.0);
    for (std::size_t k = m - 1; k > 0; --k) {
      const glm::dvec3 d = glm::dvec3(pts[k]) - glm::dvec3(pts[k - 1]);
      if (glm::length(d) > 1e-9) {
        dir = glm::normalize(d);
        break;
      }
    }
    StrandPatch& patch = patches[std::size_t(i)];
    patch.positions.assign(pts.begin(), pts.end());
    std::vector<double> t(s);
    glm::dvec3 p(pts[m - 1]);
    double along = old_length;
    for (int k = 0; k < steps; ++k) {
      if (field && in_box(field->grid, p)) {
        glm::dvec3 f = field::sample(*field, p);
        if (glm::dot(f, dir) < 0.0) f = -f;
        if (glm::length(f) > 0.5) dir = glm::normalize(f);
      }
      glm::dvec3 q = p + h * dir;
      if (ctx.head && ctx.head->inside(q)) {
        const head::SurfacePoint sp = ctx.head->closest(q);
        q = sp.point + kSurfaceOffset * sp.normal;
        // Slide along the skin: drop the direction's component into the surface.
        const glm::dvec3 tangential = dir - glm::dot(dir, sp.normal) * sp.normal;
        if (glm::length(tangential) > 1e-6) dir = glm::normalize(tangential);
      }
      along += glm::length(q - p);
      p = q;
      patch.positions.push_back(glm::vec3(p));
      t.push_back(along);
    }
    // Radius profile over the longer strand by normalised arc length.
    for (double& v : t) v = along > 0.0 ? v / along : 0.0;
    t.back() = 1.0;
    retaper(strands, std::size_t(i), t, patch);
  });
  strands = assemble(strands, patches);
  return {};
}

}  // namespace coif::styling
