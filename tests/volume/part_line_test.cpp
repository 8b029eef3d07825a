#include "coif/volume/part_line.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "coif/volume/constraints.h"
#include "volume/analytic_body.h"

namespace coif::volume {
namespace {

// A head of radius 5 with the scalp above y = -1, the body constraints applied, and a part line
// along the top from front to back at x = 0 (a centre part), or at x = `x0` (a side part).
struct Parted {
  test::AnalyticBody body;
  Volume before, after;
  PartLineStats stats;
};

Parted parted(double x0, double reach = 3.0) {
  Parted r;
  r.body.head_radius = 5.0;
  r.body.scalp_y = -1.0;
  auto made = make_volume({{-8, -8, -8}, {8, 8, 8}, 0.5}, &r.body);
  EXPECT_TRUE(made.has_value());
  r.before = std::move(*made);
  BodyConstraintOptions options;
  options.face.enabled = false;
  EXPECT_TRUE(apply_body_constraints(r.before, r.body, options).has_value());
  std::vector<glm::dvec3> line;
  for (int k = 0; k <= 40; ++k) {
    const double a = -1.3 + 2.6 * k / 40.0;  // from the forehead over the crown to the back
    const double y = std::sqrt(std::max(0.0, 25.0 - x0 * x0));
    line.push_back({x0, y * std::cos(a), y * std::sin(a)});
  }
  r.after = r.before;
  PartLineOptions po;
  po.reach = reach;
  auto s = apply_part_lines(r.after, r.body, std::vector<std::vector<glm::dvec3>>{line}, po);
  EXPECT_TRUE(s.has_value()) << s.error().message;
  r.stats = *s;
  return r;
}

TEST(PartLine, CellsOnEitherSideOfTheLinePointAwayFromIt) {
  const Parted p = parted(0.0);
  EXPECT_GT(p.stats.cells, 50);
  std::int64_t left = 0, right = 0;
  for (std::int64_t i = 0; i < p.after.grid.count(); ++i) {
    if (p.after.kind[i] != CellKind::Scalp) continue;
    const glm::dvec3 c = p.after.grid.center(p.after.grid.coords(i));
    const glm::dvec3 n = glm::normalize(c);
    const glm::dvec3 bp = 5.0 * n;
    // Within the full-weight half of the reach (1.5 cm) and clear of the line's own cells.
    const double dist = std::abs(bp.x);  // the line is the great circle x = 0 on top
    if (bp.y < 1.0 || bp.z < -4.0 || bp.z > 4.0) continue;  // along the line, not past its ends
    if (dist < 0.4 || dist > 1.5) continue;
    const glm::dvec3 d(p.after.direction[i]);
    EXPECT_NEAR(glm::length(d), 1.0, 1e-5);
    // Away from the line: the tangential part points toward the cell's own side...
    const glm::dvec3 t = d - glm::dot(d, n) * n;
    EXPECT_GT(t.x * bp.x, 0.0) << "cell at x = " << bp.x << " points toward the part";
    // ... and across the line, not along it.
    EXPECT_GT(std::abs(t.x), 2.0 * std::abs(t.z)) << "cell at " << bp.x << ", " << bp.z;
    // Lifted off the scalp by the scalp rule's lift.
    EXPECT_GT(glm::dot(d, n), 0.0);
    (bp.x > 0 ? left : right)++;
  }
  EXPECT_GT(left, 10);
  EXPECT_GT(right, 10);
}

TEST(PartLine, BeyondItsReachTheScalpKeepsItsOwnFlow) {
  const Parted p = parted(2.0, 2.0);
  std::int64_t far = 0;
  for (std::int64_t i = 0; i < p.after.grid.count(); ++i) {
    const glm::dvec3 bp = 5.0 * glm::normalize(p.after.grid.center(p.after.grid.coords(i)));
    if (std::abs(bp.x - 2.0) < 2.0 + 1.0) continue;  // within reach plus a cell of the line
    EXPECT_EQ(p.after.kind[i], p.before.kind[i]) << i;
    EXPECT_EQ(p.after.direction[i], p.before.direction[i]) << i;
    ++far;
  }
  EXPECT_GT(far, 1000);
  // A side part still parts: cells just right of it (smaller x) point to -x, just left to +x.
  int toward = 0;
  for (std::int64_t i = 0; i < p.after.grid.count(); ++i) {
    if (p.after.kind[i] != CellKind::Scalp) continue;
    const glm::dvec3 n = glm::normalize(p.after.grid.center(p.after.grid.coords(i)));
    const glm::dvec3 bp = 5.0 * n;
    const double side = bp.x - 2.0;
    if (bp.y < 2.0 || std::abs(side) < 0.4 || std::abs(side) > 0.9) continue;
    const glm::dvec3 d(p.after.direction[i]);
    if ((d - glm::dot(d, n) * n).x * side <= 0.0) ++toward;
  }
  EXPECT_EQ(toward, 0);
}

TEST(PartLine, BadOptionsAreRefused) {
  test::AnalyticBody body;
  Volume v;
  PartLineOptions o;
  o.reach = 0.0;
  auto r = apply_part_lines(v, body, {}, o);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("reach"), std::string::npos);
}

}  // namespace
}  // namespace coif::volume
