// Chin bob with a side part: the part at x = +2.5 cm (the subject's left), hair combed away from
// it over the scalp, falling straight from the widest point of the head and cut at the chin,
// a little longer in front (an A-line), the ends tucked under toward the neck.
#include <cmath>

#include <glm/geometric.hpp>

#include "style.h"

namespace coif::fidelity::style {

Result<Strands> chin_bob(const head::HeadModel& head, const GroomOptions& options) {
  const glm::dvec3 centre = head.scalp_center();
  auto plan = [centre](const Root& root, Draws& draws) {
    DrapePlan p;
    p.root = root.point;
    p.normal = root.normal;
    p.max_length = 40.0;
    // The cut: chin height at the front, 1.5 cm higher at the back, with jitter per clump (the
    // scissors' line) and per strand (no strand ends exactly on it).
    const double front = 0.5 * (1.0 + std::cos(root.azimuth));
    const double end = -10.0 - 1.8 * front + 0.7 * (draws.clump_uniform() - 0.5) +
                       0.8 * (draws.uniform() - 0.5);
    p.end_height = end;
    p.bend_length = 2.5;
    p.clearance_root = 0.2;
    p.clearance_gain = 0.07;
    p.clearance_max = 1.6;
    const double front_weight = root.point.z > 2.0 ? 1.0 : 0.3;
    p.steer = [centre, end, front_weight](const glm::dvec3& q, double, const glm::dvec3&) {
      glm::dvec3 want = parted_comb(q, 2.5, 0.9, 0.7, front_weight);
      // The last 3 cm curve under, toward the neck.
      const double tuck = smoothstep(end + 3.5, end, q.y);
      glm::dvec3 radial(q.x - centre.x, 0.0, q.z - centre.z);
      if (glm::length(radial) > 1e-6) want -= 0.45 * tuck * glm::normalize(radial);
      return want;
    };
    p.shield.y_top = 8.0;
    return p;
  };
  ClumpOptions clumps;
  clumps.strands_per_clump = 45;
  clumps.strength = 0.35;
  return build(head, options, 40, plan, clumps);
}

}  // namespace coif::fidelity::style
