// Shoulder-length curly hair: parted just right of centre, close to the scalp on top, then from
// the ears down each clump winds into a spiral curl (about 1 cm radius, 3 cm pitch, its own phase
// and size), so the hair is much fuller below than on top; ends around the shoulders.
#include <cmath>
#include <numbers>

#include "style.h"

namespace coif::fidelity::style {

Result<Strands> shoulder_curly(const head::HeadModel& head, const GroomOptions& options) {
  auto plan = [](const Root& root, Draws& draws) {
    DrapePlan p;
    p.root = root.point;
    p.normal = root.normal;
    p.step = 0.35;
    p.max_length = 75.0;
    // Ends at the shoulders (not on them: curls that land on the shoulders would pile up there).
    p.end_height = -16.5 + 4.0 * (draws.clump_uniform() - 0.5) + 1.5 * (draws.uniform() - 0.5);
    p.bend_length = 0.6;
    p.clearance_root = 0.25;
    p.clearance_gain = 0.1;
    p.clearance_max = 3.0;
    // The clump's phase with a little of the strand's own, so a clump curls together but not
    // as one wire; each clump starts curling at its own height.
    const double phase = 2.0 * std::numbers::pi * draws.clump_uniform() + 0.5 * (draws.uniform() - 0.5);
    const double onset = 2.0 + 5.0 * draws.clump_uniform();
    const double wavelength = 5.0 + 4.0 * draws.clump_uniform();  // arc length per turn, cm
    const double size = 1.5 + 0.9 * draws.clump_uniform();  // lateral pull: the curl's radius
    const double drape_side = root.point.z > -1.0 ? 1.0 : -1.0;
    const double spin = draws.clump_uniform() < 0.5 ? 1.0 : -1.0;
    const double front_weight = root.point.z > 2.0 ? 1.0 : 0.3;
    p.steer = [=](const glm::dvec3& q, double s, const glm::dvec3&) {
      glm::dvec3 want = parted_comb(q, -1.0, 0.8, 0.9, front_weight);
      const double curl = size * smoothstep(onset, onset - 6.0, q.y);
      want.z += drape_side * 1.2 * smoothstep(-12.0, -17.0, q.y) * smoothstep(4.5, 3.3, body_distance(q));
      const double a = spin * 2.0 * std::numbers::pi * s / wavelength + phase;
      want.x += curl * std::cos(a);
      want.z += curl * std::sin(a);
      return want;
    };
    return p;
  };
  ClumpOptions clumps;
  clumps.strands_per_clump = 35;
  clumps.strength = 0.6;
  clumps.exponent = 1.0;
  return build(head, options, 64, plan, clumps);
}

}  // namespace coif::fidelity::style
