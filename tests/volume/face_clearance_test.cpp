// The face clearance rule: which cells it constrains (exactly those in front of the face, within
// reach, away from surfaces) and the direction it gives them (down and away from the mid line).
#include "coif/volume/face_clearance.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/volume/constraints.h"
#include "volume/analytic_body.h"

namespace coif::volume {
namespace {

// A sphere head whose lower half is face (its front faces +z).
test::AnalyticBody face_body() {
  test::AnalyticBody body;
  body.head_radius = 6.0;
  body.scalp_y = 0.0;
  return body;
}

Volume head_volume(const test::AnalyticBody& body) {
  auto made = make_volume({{-10, -10, -10}, {10, 10, 10}, 0.5}, &body);
  EXPECT_TRUE(made.has_value());
  return std::move(*made);
}

bool expected_in_front(const test::AnalyticBody& body, const glm::dvec3& p,
                       const FaceClearanceOptions& o) {
  const BodyPoint b = body.closest(p);
  return b.part == BodyPart::Face && b.normal.z >= o.min_forward && b.normal.y >= -0.5 &&
         glm::length(p - b.point) <= o.reach;
}

TEST(FaceClearance, ConstrainsExactlyTheCellsInFrontOfTheFace) {
  const auto body = face_body();
  Volume v = head_volume(body);
  BodyConstraintOptions options;
  auto st = apply_body_constraints(v, body, options);
  ASSERT_TRUE(st.has_value()) << st.error().message;
  const FaceClearanceOptions& o = options.face;
  const glm::dvec3 g(0, -1, 0);
  std::int64_t set = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    if (v.kind[i] == CellKind::Body) continue;
    const glm::dvec3 p = v.grid.center(v.grid.coords(i));
    const glm::dvec3 d(v.direction[i]);
    const bool front = expected_in_front(body, p, o);
    if (!front) {
      // Outside the region nothing points aside (only scalp normals and downhill skin).
      if (v.kind[i] == CellKind::Skin) {
        EXPECT_NEAR(glm::dot(d, glm::normalize(body.closest(p).normal)), 0.0, 1e-5) << i;
      }
      continue;
    }
    ++set;
    ASSERT_EQ(v.kind[i], CellKind::Skin) << "cell " << i << " in front of the face left free";
    EXPECT_NEAR(glm::length(d), 1.0, 1e-6);
    EXPECT_NEAR(std::acos(glm::dot(d, g)) * 180 / M_PI, p.x == 0 ? 0.0 : o.part_degrees, 1e-3);
    EXPECT_EQ(d.z, 0.0f);
    if (p.x != 0) EXPECT_GT(d.x * p.x, 0.0) << "cell " << i << " turns toward the mid line";
  }
  EXPECT_GT(set, 300);
  EXPECT_EQ(set, st->face);
}

TEST(FaceClearance, SurfacesWinWithAMarginAroundThem) {
  const auto body = face_body();
  Volume v = head_volume(body);
  // A "bang" surface cell 1.5 cm in front of the lower face.
  const glm::ivec3 bang = v.grid.cell_of({0.25, -2.25, 7.25});
  const std::int64_t bi = v.grid.index(bang);
  ASSERT_NE(v.kind[bi], CellKind::Body);
  v.kind[bi] = CellKind::Surface;
  v.direction[bi] = {0, -1, 0.2f};
  BodyConstraintOptions options;
  options.face.surface_margin = 2;
  ASSERT_TRUE(apply_body_constraints(v, body, options).has_value());
  EXPECT_EQ(v.kind[bi], CellKind::Surface);
  EXPECT_EQ(v.direction[bi], glm::vec3(0, -1, 0.2f));
  int near = 0, far = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const glm::ivec3 c = v.grid.coords(i);
    const glm::dvec3 p = v.grid.center(c);
    if (v.kind[i] == CellKind::Body || i == bi || !expected_in_front(body, p, options.face))
      continue;
    const glm::ivec3 dc = glm::abs(c - bang);
    const bool within = std::max({dc.x, dc.y, dc.z}) <= 2;
    const glm::dvec3 d(v.direction[i]);
    // A face cell points aside from the mid line; near the bang it is left to the solve (or
    // keeps the skin layer's downhill tangent when it touches the body).
    const bool aside = v.kind[i] == CellKind::Skin && std::abs(d.x) > 0.5;
    if (within) {
      ++near;
      EXPECT_FALSE(aside) << "cell " << i << " within the margin of the surface";
    } else if (p.x != 0) {
      ++far;
      EXPECT_TRUE(aside) << "cell " << i;
    }
  }
  EXPECT_GT(near, 20);
  EXPECT_GT(far, 200);
}

TEST(FaceClearance, DisabledLeavesTheSkinRuleAndStandaloneMatches) {
  const auto body = face_body();
  Volume a = head_volume(body), b = head_volume(body);
  BodyConstraintOptions off;
  off.face.enabled = false;
  auto st = apply_body_constraints(a, body, off);
  ASSERT_TRUE(st.has_value());
  EXPECT_EQ(st->face, 0);
  for (std::int64_t i = 0; i < a.grid.count(); ++i)
    if (a.kind[i] == CellKind::Skin) ASSERT_LE(a.direction[i].y, 0.0f);
  // The standalone call after the skin layer gives what apply_body_constraints gives.
  ASSERT_TRUE(apply_body_constraints(b, body).has_value());
  const std::int64_t n = apply_face_clearance(a, body, {0, -1, 0}, FaceClearanceOptions{});
  EXPECT_GT(n, 0);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.direction, b.direction);
}

TEST(FaceClearance, DirectionAndBadOptions) {
  FaceClearanceOptions o;
  o.part_degrees = 30;
  const glm::dvec3 d = face_clearance_direction({2, 0, 5}, {0, -2, 0}, o);
  EXPECT_NEAR(glm::length(d - glm::dvec3(0.5, -std::sqrt(3.0) / 2, 0)), 0.0, 1e-12);
  const glm::dvec3 l = face_clearance_direction({-2, 0, 5}, {0, -1, 0}, o);
  EXPECT_LT(l.x, 0.0);
  EXPECT_EQ(face_clearance_direction({0, 0, 5}, {0, -1, 0}, o), glm::dvec3(0, -1, 0));
  o.midline_x = 3;  // a head off centre: x = 2 is on its right
  EXPECT_LT(face_clearance_direction({2, 0, 5}, {0, -1, 0}, o).x, 0.0);
  EXPECT_TRUE(check_face_clearance(FaceClearanceOptions{}));
  using Spoil = void (*)(FaceClearanceOptions&);
  for (Spoil bad : std::initializer_list<Spoil>{
                   [](FaceClearanceOptions& x) { x.reach = -1; },
                   [](FaceClearanceOptions& x) { x.part_degrees = 95; },
                   [](FaceClearanceOptions& x) { x.min_forward = 2; },
                   [](FaceClearanceOptions& x) { x.midline_x = NAN; },
                   [](FaceClearanceOptions& x) { x.surface_margin = 9; }}) {
    FaceClearanceOptions x;
    bad(x);
    const Status s = check_face_clearance(x);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("face clearance"), std::string::npos);
  }
}

}  // namespace
}  // namespace coif::volume
