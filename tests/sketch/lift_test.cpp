#include "coif/sketch/lift.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "head_fixture.h"

namespace coif::sketch {
namespace {

using project::ViewSide;
using test::canonical_head;

Spline2 line_through(std::vector<glm::dvec2> p) { return catmull_rom<glm::dvec2>(p); }

TEST(Lift, PointsOnTheHeadLandAtTheThicknessAboveIt) {
  const auto& head = canonical_head();
  for (ViewSide side : {ViewSide::Front, ViewSide::Back, ViewSide::Left, ViewSide::Right}) {
    for (double t : {0.0, 1.0, 2.5}) {
      const ViewFrame f = view_frame(side);
      const Spline2 s = line_through({{-3, 9}, {0, 7}, {2, 5}, {3, 4}});
      LiftOptions o;
      o.thickness = t;
      auto lifted = lift_spline(s, f, head, {}, {}, o);
      ASSERT_TRUE(lifted) << lifted.error().message;
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        ASSERT_EQ(lifted->source[i], DepthSource::Head) << project::to_string(side) << " " << i;
        const glm::dvec3 p = lifted->curve.points[i];
        const auto c = head.closest(p);
        EXPECT_NEAR(c.distance, t, 0.02 * t + 1e-6) << project::to_string(side) << " " << i;
        if (t > 0) {
          EXPECT_FALSE(head.inside(p));
        }
        // The point is on the camera's side of the head: moving toward the camera never hits it.
        EXPECT_FALSE(head.ray_cast(p, f.toward).has_value());
        // It projects where it was drawn, up to the sideways part of the offset.
        const glm::dvec3 uvd = to_view(f, p);
        EXPECT_LE(glm::length(glm::dvec2(uvd.x, uvd.y) - s.points[i]), t + 1e-9);
      }
      // The 3D curve passes through the lifted points.
      for (std::size_t i = 0; i < s.points.size(); ++i)
        EXPECT_NEAR(glm::length(evaluate(lifted->curve, double(i)) - lifted->curve.points[i]), 0,
                    1e-9);
    }
  }
}

TEST(Lift, DepthOverridesWin) {
  const auto& head = canonical_head();
  const ViewFrame f = view_frame(ViewSide::Front);
  const Spline2 s = line_through({{-3, 8}, {0, 5}, {2, 0}});
  std::vector<project::DepthOverride> ov(1);
  ov[0].point = 1;
  ov[0].view = 1;
  ov[0].depth = 20.0;  // far in front of the face
  auto lifted = lift_spline(s, f, head, ov, {}, {});
  ASSERT_TRUE(lifted);
  EXPECT_EQ(lifted->source[1], DepthSource::Override);
  EXPECT_NEAR(glm::length(lifted->curve.points[1] - glm::dvec3(0, 5, 20)), 0, 1e-12);
  EXPECT_EQ(lifted->source[0], DepthSource::Head);
  // Overrides are matched through the stroke's original point indices.
  const std::vector<int> source{0, 3, 4};
  ov[0].point = 3;
  lifted = lift_spline(s, f, head, ov, source, {});
  ASSERT_TRUE(lifted);
  EXPECT_EQ(lifted->source[1], DepthSource::Override);
  EXPECT_NEAR(lifted->depth[1], 20.0, 1e-12);
}

TEST(Lift, PointsOffTheHeadInterpolateDepth) {
  const auto& head = canonical_head();
  const ViewFrame f = view_frame(ViewSide::Front);
  // Two points on the face, one far above the head between them, one beside the head at the end.
  const Spline2 s = line_through({{-4, 4}, {0, 40}, {4, 4}, {40, 4}});
  auto lifted = lift_spline(s, f, head, {}, {}, {});
  ASSERT_TRUE(lifted);
  EXPECT_EQ(lifted->source[0], DepthSource::Head);
  EXPECT_EQ(lifted->source[1], DepthSource::Interpolated);
  EXPECT_EQ(lifted->source[2], DepthSource::Head);
  EXPECT_EQ(lifted->source[3], DepthSource::Interpolated);
  const auto seg = segment_lengths(s);
  const double w = seg[0] / (seg[0] + seg[1]);
  EXPECT_NEAR(lifted->depth[1], (1 - w) * lifted->depth[0] + w * lifted->depth[2], 1e-9);
  EXPECT_NEAR(lifted->depth[3], lifted->depth[2], 1e-12);  // constant beyond the last hit
  // Off-head points keep their drawn (u, v).
  const glm::dvec3 uvd = to_view(f, lifted->curve.points[1]);
  EXPECT_NEAR(uvd.x, 0, 1e-12);
  EXPECT_NEAR(uvd.y, 40, 1e-12);
}

TEST(Lift, StrokesThatMissTheHeadLieInThePlaneThroughItsCentre) {
  const auto& head = canonical_head();
  const ViewFrame f = view_frame(ViewSide::Left);
  const Spline2 s = line_through({{-5, 40}, {0, 45}, {5, 50}});
  auto lifted = lift_spline(s, f, head, {}, {}, {});
  ASSERT_TRUE(lifted);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(lifted->source[i], DepthSource::Plane);
    EXPECT_NEAR(lifted->depth[i], glm::dot(head.scalp_center(), f.toward), 1e-12);
  }
}

TEST(Lift, RefusesBadInput) {
  const auto& head = canonical_head();
  const Spline2 s = line_through({{-3, 8}, {0, 5}});
  LiftOptions o;
  o.thickness = -1;
  EXPECT_FALSE(lift_spline(s, view_frame(ViewSide::Front), head, {}, {}, o));
  o.thickness = std::nan("");
  EXPECT_FALSE(lift_spline(s, view_frame(ViewSide::Front), head, {}, {}, o));
  Spline2 one;
  one.points = {{0, 0}};
  EXPECT_FALSE(lift_spline(one, view_frame(ViewSide::Front), head, {}, {}, {}));
  Spline2 nan = s;
  nan.points[0].x = std::nan("");
  EXPECT_FALSE(lift_spline(nan, view_frame(ViewSide::Front), head, {}, {}, {}));
}

// Off the head, the guess (held from the last head point) is kept inside the other views' hull:
// a slab of hair z in [-2, 2] pulls a point beside the head (held at the face's depth, far in
// front of the slab) onto its front, and a point whose guess is already inside stays.
TEST(Lift, OffTheHeadPointsAreKeptInsideTheHull) {
  const auto& head = canonical_head();
  const ViewFrame f = view_frame(ViewSide::Front);
  const Spline2 s = line_through({{-4, 4}, {30, 4}});
  LiftOptions o;
  o.hair = [](const glm::dvec3& p) { return std::abs(p.z) <= 2.0; };
  auto lifted = lift_spline(s, f, head, {}, {}, o);
  ASSERT_TRUE(lifted) << lifted.error().message;
  ASSERT_EQ(lifted->source[0], DepthSource::Head);
  ASSERT_GT(lifted->depth[0], 2.5);  // the face is in front of the slab
  EXPECT_EQ(lifted->source[1], DepthSource::Hull);
  EXPECT_NEAR(lifted->depth[1], 2.0, o.hull_step + 1e-9);
  // A slab around the held depth changes nothing.
  const double held = lifted->depth[0];
  o.hair = [held](const glm::dvec3& p) { return std::abs(p.z - held) <= 3.0; };
  lifted = lift_spline(s, f, head, {}, {}, o);
  ASSERT_TRUE(lifted);
  EXPECT_EQ(lifted->source[1], DepthSource::Interpolated);
  EXPECT_NEAR(lifted->depth[1], held, 1e-9);
}

// Only the head proper (scalp, face) takes points onto its skin; hair drawn over the neck or the
// chest is guessed, and never lands inside the body: every guessed point lies in front of what
// its ray hits first, whatever the evidence says (here a hull that claims hair deep inside).
TEST(Lift, GuessedPointsNeverLieInsideTheBody) {
  const auto& head = canonical_head();
  for (ViewSide side : {ViewSide::Front, ViewSide::Back, ViewSide::Left, ViewSide::Right}) {
    const ViewFrame f = view_frame(side);
    for (bool with_hull : {false, true}) {
      LiftOptions o;
      if (with_hull) o.hair = [](const glm::dvec3& p) { return glm::length(p) < 12.0; };
      for (double u : {-14.0, -6.0, 0.0, 6.0, 14.0}) {
        const Spline2 s = line_through({{u, 12}, {u, 0}, {u, -12}, {u, -24}, {u, -36}});
        auto lifted = lift_spline(s, f, head, {}, {}, o);
        ASSERT_TRUE(lifted) << lifted.error().message;
        for (std::size_t i = 0; i < s.points.size(); ++i) {
          const glm::dvec3 p = lifted->curve.points[i];
          const auto hit = cast_onto_head(head, f, s.points[i]);
          if (hit && (hit->part == head::BodyPart::Neck || hit->part == head::BodyPart::Torso))
            EXPECT_NE(lifted->source[i], DepthSource::Head) << u << " " << i;
          if (lifted->source[i] == DepthSource::Head) continue;
          EXPECT_FALSE(head.inside(p)) << project::to_string(side) << " u " << u << " point " << i;
          EXPECT_FALSE(head.ray_cast(p, f.toward).has_value())
              << project::to_string(side) << " u " << u << " point " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace coif::sketch
