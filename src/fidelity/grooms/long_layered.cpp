// Long layered hair with a centre part: the crown's strands (the outer layer) are cut at the
// shoulders, the ones rooted near the hairline (underneath) reach the middle of the back and
// the chest; gentle waves shared by each clump; past the shoulders the hair slides off them in
// front or behind, as the strand's root side leads it.
#include <cmath>
#include <numbers>

#include "style.h"

namespace coif::fidelity::style {

Result<Strands> long_layered(const head::HeadModel& head, const GroomOptions& options) {
  auto plan = [](const Root& root, Draws& draws) {
    DrapePlan p;
    p.root = root.point;
    p.normal = root.normal;
    p.max_length = 62.0;
    const double layer = std::clamp(root.uv.y, 0.0, 1.0);
    p.end_height = -17.0 - 15.0 * layer + 2.0 * (draws.clump_uniform() - 0.5) +
                   1.5 * (draws.uniform() - 0.5);
    p.bend_length = 3.0;
    p.clearance_root = 0.2;
    p.clearance_gain = 0.06;
    p.clearance_max = 1.8;
    const double phase = 2.0 * std::numbers::pi * draws.clump_uniform();
    const double wavelength = 10.0 + 3.0 * draws.clump_uniform();
    const double drape_side = root.point.z > -1.0 ? 1.0 : -1.0;  // front roots fall in front
    const double front_weight = root.point.z > 2.0 ? 1.0 : 0.3;
    p.steer = [=](const glm::dvec3& q, double s, const glm::dvec3&) {
      glm::dvec3 want = parted_comb(q, 0.0, 0.7, 0.8, front_weight);
      // Below the ears: a gentle wave across the fall (around the head, in x-z).
      const double fall = smoothstep(2.0, -6.0, q.y);
      const glm::dvec3 around = glm::dvec3(q.z + 0.75, 0.0, -q.x) /
                                std::max(1e-6, std::hypot(q.x, q.z + 0.75));
      want += fall * 0.22 * std::sin(2.0 * std::numbers::pi * s / wavelength + phase) * around;
      // Near the shoulders, a lean to the front or the back so strands slide off their edge.
      // Only while touching the shoulders (within the hair layer's clearance of them): off
      // their edge the strand falls straight.
      want.z += drape_side * 1.2 * smoothstep(-9.0, -17.0, q.y) * smoothstep(3.3, 2.1, body_distance(q));
      return want;
    };
    return p;
  };
  ClumpOptions clumps;
  clumps.strands_per_clump = 50;
  clumps.strength = 0.45;
  return build(head, options, 56, plan, clumps);
}

}  // namespace coif::fidelity::style
