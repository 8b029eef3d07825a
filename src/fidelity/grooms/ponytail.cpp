// Ponytail: every strand combed tight over the scalp to a tie at the back of the head, then the
// tail leaves the tie backward, arcs over under its weight and falls down the back, fanning out
// a little and waving gently.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "style.h"

namespace coif::fidelity::style {

namespace {
const glm::dvec3 kTie(0.0, 2.5, -11.9);
}

Result<Strands> ponytail(const head::HeadModel& head, const GroomOptions& options) {
  auto plan = [](const Root& root, Draws&) { return gather_plan(root, kTie, 1.0); };
  auto finish = [](const Root&, Draws& draws, std::vector<glm::dvec3>& line) {
    // The strand's place in the tied bundle (a disc of 1.1 cm radius across the tail's start).
    const double a = 2.0 * std::numbers::pi * draws.uniform();
    const double r = 1.1 * std::sqrt(draws.uniform());
    const glm::dvec3 start = kTie + r * (std::cos(a) * glm::dvec3(1, 0, 0) +
                                         std::sin(a) * glm::dvec3(0, 1, 0.3));
    const glm::dvec3 spread = start - kTie;
    DrapePlan tail;
    tail.max_length = 22.0 + 7.0 * draws.clump_uniform() + 3.0 * draws.uniform();
    tail.bend_length = 3.5;
    tail.clearance_root = 0.4;
    tail.clearance_gain = 0.0;
    tail.clearance_max = 0.4;
    tail.shield.enabled = false;
    const double phase = 2.0 * std::numbers::pi * draws.clump_uniform();
    tail.steer = [spread, phase](const glm::dvec3&, double s, const glm::dvec3&) {
      glm::dvec3 want(0, -1, 0);
      want += 0.35 * spread;  // the bundle fans out below the tie
      want.x += 0.15 * std::sin(2.0 * std::numbers::pi * s / 9.0 + phase);
      return want;
    };
    line.push_back(start);
    // Leaves the tie backward and a little down.
    drape_from(tail, start, glm::normalize(glm::dvec3(0, -0.6, -1.0)), 0.0, line);
  };
  // No clump pull: members of a clump reach the tie after different lengths, so equal arc
  // lengths are not equal places; the tail's clump-shared lengths and waves group it instead.
  ClumpOptions clumps;
  clumps.strength = 0.0;
  return build(head, options, 56, plan, clumps, finish);
}

}  // namespace coif::fidelity::style
