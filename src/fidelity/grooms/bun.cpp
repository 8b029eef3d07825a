// Bun: every strand combed tight over the scalp to a tie high at the back of the head, then
// wound around it: each strand's tail coils about the bun's axis (the scalp normal at the tie)
// at its own radius and height, which together make a rounded knot about 6.5 cm across.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "style.h"

namespace coif::fidelity::style {

Result<Strands> bun(const head::HeadModel& head, const GroomOptions& options) {
  const glm::dvec3 centre = head.scalp_center();
  const glm::dvec3 tie(0.0, 7.6, -9.9);
  const glm::dvec3 axis = glm::normalize(tie - centre);
  const glm::dvec3 e1 = any_perpendicular(axis);
  const glm::dvec3 e2 = glm::cross(axis, e1);
  const glm::dvec3 knot = tie + 2.6 * axis;
  auto plan = [tie](const Root& root, Draws&) { return gather_plan(root, tie, 1.2); };
  auto finish = [=](const Root&, Draws& draws, std::vector<glm::dvec3>& line) {
    const double length = 16.0 + 8.0 * draws.uniform();
    const double radius = 0.6 + 2.6 * std::sqrt(draws.uniform());
    // Rounded: wider coils sit at the knot's middle, narrow ones reach higher and lower.
    const double height_room = 2.4 * std::sqrt(std::max(0.0, 1.0 - (radius / 3.4) * (radius / 3.4)));
    const double h0 = height_room * (2.0 * draws.uniform() - 1.0);
    const double a0 = 2.0 * std::numbers::pi * draws.uniform();
    const double step = 0.3;
    for (double s = 0.0; s <= length; s += step) {
      const double a = a0 + s / radius;
      const double r = radius * (1.0 + 0.08 * std::sin(3.0 * a));
      const double h = h0 + 0.25 * std::sin(a * 0.5);
      line.push_back(push_out(knot + r * (std::cos(a) * e1 + std::sin(a) * e2) + h * axis, 0.3));
    }
  };
  ClumpOptions clumps;
  clumps.strength = 0.0;  // gathered: see ponytail.cpp
  return build(head, options, 64, plan, clumps, finish);
}

}  // namespace coif::fidelity::style
