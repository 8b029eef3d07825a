// Short crop: 5-7 cm on top, brushed forward and lifted off the scalp, tapering to 2-3 cm over
// the ears and at the nape, lying down and back there; stiff, in spiky clumps.
#include <algorithm>
#include <cmath>

#include "style.h"

namespace coif::fidelity::style {

Result<Strands> short_crop(const head::HeadModel& head, const GroomOptions& options) {
  auto plan = [](const Root& root, Draws& draws) {
    DrapePlan p;
    p.root = root.point;
    p.normal = root.normal;
    p.step = 0.25;
    const double side = smoothstep(0.35, 0.8, root.uv.y);
    p.max_length = (6.5 - 4.0 * side) * (0.85 + 0.3 * draws.clump_uniform()) *
                   (0.92 + 0.16 * draws.uniform());
    p.bend_length = 3.0;
    p.clearance_root = 0.1;
    p.clearance_gain = 0.3 - 0.2 * side;
    p.clearance_max = 1.8;
    const glm::dvec3 n = root.normal;
    p.steer = [side, n](const glm::dvec3&, double, const glm::dvec3&) {
      // Top: forward and out; sides and back: down and back, close to the head.
      const glm::dvec3 top = glm::dvec3(0.0, 0.1, 1.0) + 0.7 * n;
      const glm::dvec3 low = glm::dvec3(0.0, -1.0, -0.35) + 0.15 * n;
      return (1.0 - side) * top + side * low;
    };
    p.shield.y_top = 6.0;
    return p;
  };
  ClumpOptions clumps;
  clumps.strands_per_clump = 25;
  clumps.strength = 0.4;
  clumps.exponent = 1.2;
  return build(head, options, 24, plan, clumps);
}

}  // namespace coif::fidelity::style
