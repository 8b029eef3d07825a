// Side-swept bang: a deep side part at x = +4.5 cm (the subject's left); the fringe rooted at the
// front hairline sweeps across the forehead, above the brow, to the subject's right and falls
// beside the face there; the rest falls to just past the shoulders.
#include <cmath>
#include <numbers>

#include "style.h"

namespace coif::fidelity::style {

Result<Strands> side_swept(const head::HeadModel& head, const GroomOptions& options) {
  auto plan = [](const Root& root, Draws& draws) {
    DrapePlan p;
    p.root = root.point;
    p.normal = root.normal;
    p.max_length = 55.0;
    p.end_height = -21.0 + 3.0 * (draws.clump_uniform() - 0.5) + 1.5 * (draws.uniform() - 0.5);
    p.bend_length = 2.5;
    p.clearance_root = 0.2;
    p.clearance_gain = 0.07;
    p.clearance_max = 1.7;
    const bool fringe = std::abs(root.azimuth) < 50.0 * std::numbers::pi / 180.0 &&
                        root.uv.y > 0.5 && root.point.x < 4.5;
    const double front_weight = root.point.z > 2.0 ? 1.0 : 0.3;
    const double drape_side = root.point.z > -1.0 ? 1.0 : -1.0;
    if (fringe) {
      // The fringe may cover the forehead (the shield starts at the brow).
      p.shield.y_top = 3.0;
      p.bend_length = 4.0;
      p.steer = [](const glm::dvec3& q, double, const glm::dvec3&) {
        // Across the forehead until past the temple, then down beside the face.
        const double across = smoothstep(-6.5, -3.5, q.x);
        return glm::dvec3(-1.0 * across, -0.35 - 0.8 * (1.0 - across), 0.1 * across);
      };
    } else {
      p.steer = [=](const glm::dvec3& q, double, const glm::dvec3&) {
        glm::dvec3 want = parted_comb(q, 4.5, 0.6, 0.8, front_weight);
        // Only while touching the shoulders (within the hair layer's clearance of them): off
        // their edge the strand falls straight.
        want.z += drape_side * 1.2 * smoothstep(-9.0, -17.0, q.y) * smoothstep(3.2, 2.0, body_distance(q));
        return want;
      };
    }
    return p;
  };
  ClumpOptions clumps;
  clumps.strands_per_clump = 45;
  clumps.strength = 0.4;
  return build(head, options, 48, plan, clumps);
}

}  // namespace coif::fidelity::style
