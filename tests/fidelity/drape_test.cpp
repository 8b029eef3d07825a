// The analytic strand machinery of the suite's grooms (include/coif/fidelity/drape.h): strands
// stay outside the body, slide off the shoulders instead of lying on them, stop at their cut,
// and the face shield never throws a strand across the face.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/fidelity/drape.h"

namespace coif::fidelity {
namespace {

using glm::dvec3;

TEST(Drape, PushOutReachesTheClearance) {
  for (const dvec3 p : {dvec3(0, 0, 0), dvec3(12, -20, 0), dvec3(0, 10.5, -1), dvec3(0, -10, 4)}) {
    const dvec3 q = push_out(p, 0.5);
    EXPECT_GE(body_distance(q), 0.5 - 1e-3) << p.x << " " << p.y << " " << p.z;
  }
  const dvec3 outside(30, 30, 30);
  EXPECT_EQ(push_out(outside, 0.5), outside);
}

// Dropped onto the top of the left shoulder, a strand under gravity slides along it and falls
// off its edge: it ends far below the shoulder and no point is inside the body.
TEST(Drape, StrandDroppedOnTheShoulderSlidesOff) {
  DrapePlan plan;
  plan.root = dvec3(12.0, -14.0, 0.5);
  plan.normal = dvec3(0, -1, 0);
  plan.max_length = 45.0;
  plan.clearance_root = plan.clearance_max = 0.4;
  plan.clearance_gain = 0.0;
  plan.shield.enabled = false;
  plan.steer = [](const dvec3&, double, const dvec3&) { return dvec3(0, -1, 0); };
  const auto points = drape(plan);
  ASSERT_GT(points.size(), 10u);
  for (const dvec3& p : points) ASSERT_GE(body_distance(p), 0.09) << p.x << " " << p.y << " " << p.z;
  // The canonical shoulder top is near y = -19; a strand lying on it would stay there.
  EXPECT_LT(points.back().y, -30.0);
  // Segments keep their length: it slid, it was not dragged.
  for (std::size_t i = 1; i < points.size(); ++i)
    EXPECT_NEAR(glm::distance(points[i - 1], points[i]), plan.step, 0.15);
}

TEST(Drape, StopsAtItsCutHeight) {
  DrapePlan plan;
  plan.root = dvec3(0.0, 10.0, -6.0);
  plan.normal = glm::normalize(dvec3(0, 0.6, -0.8));
  plan.max_length = 60.0;
  plan.end_height = -8.0;
  plan.steer = [](const dvec3&, double, const dvec3&) { return dvec3(0, -1, -0.1); };
  const auto points = drape(plan);
  ASSERT_GE(points.size(), 2u);
  EXPECT_LT(points.back().y, -8.0);
  EXPECT_GT(points.back().y, -8.0 - plan.step - 1e-9);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) EXPECT_GE(points[i].y, -8.0);
}

TEST(Drape, ShieldMovesPointsToTheSideTheyCameFrom) {
  FaceShield shield;
  const dvec3 on_face(0.5, -3.0, 8.0);
  const dvec3 left = apply_shield(shield, on_face, dvec3(3, -2.5, 8));
  const dvec3 right = apply_shield(shield, on_face, dvec3(-3, -2.5, 8));
  // To the shield's edge (a little narrower than its widest away from its middle), on the side
  // of the point the strand came from, and only along x.
  EXPECT_GT(left.x, 0.95 * shield.half_width);
  EXPECT_LE(left.x, shield.half_width);
  EXPECT_DOUBLE_EQ(right.x, -left.x);
  EXPECT_EQ(left.y, on_face.y);
  EXPECT_EQ(left.z, on_face.z);
  EXPECT_EQ(apply_shield(shield, left, left), left);
  // Outside the shield (behind it, above it, beside it) nothing moves.
  for (const dvec3 p : {dvec3(0, -3, 0.5), dvec3(0, 9, 8), dvec3(8, -3, 8)})
    EXPECT_EQ(apply_shield(shield, p, p), p);
}

}  // namespace
}  // namespace coif::fidelity
