#include "coif/volume/constraints.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "volume/analytic_body.h"

namespace coif::volume {
namespace {

bool touches_body(const Volume& v, glm::ivec3 c) {
  const glm::ivec3 o[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::ivec3& d : o)
    if (v.grid.contains(c + d) && v.kind[v.grid.index(c + d)] == CellKind::Body) return true;
  return false;
}

TEST(Constraints, ScalpCellsLieDownhillWithALiftSkinCellsRunDownhill) {
  test::AnalyticBody body;
  body.head_radius = 5.0;
  body.scalp_y = -1.0;
  auto made = make_volume({{-8, -8, -8}, {8, 8, 8}, 0.5}, &body);
  ASSERT_TRUE(made.has_value());
  Volume v = std::move(*made);
  BodyConstraintOptions options;
  options.face.enabled = false;  // the pure skin rule (face_clearance_test.cpp has the rest)
  auto stats = apply_body_constraints(v, body, options);
  ASSERT_TRUE(stats.has_value()) << stats.error().message;
  EXPECT_GT(stats->scalp, 100);
  EXPECT_GT(stats->skin, 50);
  EXPECT_EQ(stats->face, 0);
  const glm::dvec3 g(0, -1, 0);
  std::int64_t scalp = 0, skin = 0, fallback = 0, top = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const glm::ivec3 c = v.grid.coords(i);
    const glm::dvec3 p = v.grid.center(c);
    const glm::dvec3 n = glm::normalize(p);  // the sphere's normal at the nearest point
    const glm::dvec3 d(v.direction[i]);
    if (v.kind[i] == CellKind::Scalp) {
      ++scalp;
      ASSERT_TRUE(touches_body(v, c));
      EXPECT_GT(5.0 * n.y, body.scalp_y);
      // Unit, rising atan(lift) off the tangent plane, its tangential part the downhill
      // direction: in the plane of g and n, pointing down.
      const double lift = options.scalp.lift;
      EXPECT_NEAR(glm::length(d), 1.0, 1e-6);
      EXPECT_NEAR(glm::dot(d, n), lift / std::sqrt(1 + lift * lift), 1e-6) << "scalp cell " << i;
      EXPECT_NEAR(glm::dot(d, glm::cross(g, n)), 0.0, 1e-6) << "scalp cell " << i;
      const glm::dvec3 t = d - glm::dot(d, n) * n;
      EXPECT_GT(glm::dot(t, g), 0.0) << "scalp cell " << i << " runs uphill";
      // Never within top_degrees of straight up: the top is left free.
      EXPECT_LT(n.y, std::cos(options.scalp.top_degrees * M_PI / 180) + 1e-9);
    } else if (v.kind[i] == CellKind::Skin) {
      ++skin;
      ASSERT_TRUE(touches_body(v, c));
      EXPECT_NEAR(glm::length(d), 1.0, 1e-6);
      EXPECT_NEAR(glm::dot(d, n), 0.0, 1e-6) << "skin cell " << i << " not tangent";
      // Downhill: in the plane of g and n (no level component across the slope), pointing
      // down, and as steep as a tangent can be: d.g = |g - (g.n) n| = sqrt(1 - (g.n)^2).
      EXPECT_NEAR(glm::dot(d, glm::cross(g, n)), 0.0, 1e-6) << "skin cell " << i;
      EXPECT_LT(d.y, 0.0) << "skin cell " << i << " runs uphill";
      EXPECT_NEAR(glm::dot(d, g), std::sqrt(1.0 - glm::dot(g, n) * glm::dot(g, n)), 1e-6);
    } else if (v.kind[i] == CellKind::Free && touches_body(v, c)) {
      // The top of the scalp (downhill undefined) or the skin fallback at the bottom of the
      // head, n ~ gravity.
      if (n.y > 0) {
        EXPECT_GT(n.y, std::cos(options.scalp.top_degrees * M_PI / 180) - 1e-9) << "cell " << i;
        ++top;
      } else {
        EXPECT_LT(glm::length(glm::cross(g, n)), std::sin(5.0 * M_PI / 180)) << "cell " << i;
        ++fallback;
      }
    }
  }
  EXPECT_EQ(top, stats->scalp_top);
  EXPECT_GT(top, 0);
  EXPECT_EQ(stats->scalp_near_surface, 0);
  EXPECT_EQ(scalp, stats->scalp);
  EXPECT_EQ(skin, stats->skin);
  EXPECT_EQ(fallback, stats->fallback);
}

TEST(Constraints, GravityParallelToTheNormalFallsBack) {
  BodyConstraintOptions o;
  bool fell_back = false;
  EXPECT_EQ(skin_direction({0, 1, 0}, o, &fell_back), glm::dvec3(0.0));
  EXPECT_TRUE(fell_back);
  EXPECT_EQ(skin_direction({0, -1, 0}, o, &fell_back), glm::dvec3(0.0));
  EXPECT_TRUE(fell_back);
  // 3 degrees off vertical is still within the default 5 degrees.
  const double a = 3.0 * M_PI / 180;
  EXPECT_EQ(skin_direction({std::sin(a), std::cos(a), 0}, o, &fell_back), glm::dvec3(0.0));
  EXPECT_TRUE(fell_back);
  // 10 degrees is not: downhill along the slope, in the x-y plane, 80 degrees from gravity.
  const double b = 10.0 * M_PI / 180;
  const glm::dvec3 n(std::sin(b), std::cos(b), 0);
  const glm::dvec3 t = skin_direction(n, o, &fell_back);
  EXPECT_FALSE(fell_back);
  EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-12);
  EXPECT_NEAR(t.z, 0.0, 1e-12);
  EXPECT_GT(t.x, 0.0);   // off the +x side of the bump
  EXPECT_NEAR(-t.y, std::sin(b), 1e-12);
  // A vertical wall (normal +z, the chest): straight down.
  const glm::dvec3 wall = skin_direction({0, 0, 1}, o, &fell_back);
  EXPECT_NEAR(glm::length(wall - glm::dvec3(0, -1, 0)), 0.0, 1e-12);
  // Any gravity: the result is g's tangent part, whatever its length.
  o.gravity = {0, 0, -3};
  EXPECT_NEAR(glm::length(skin_direction({0, 1, 0}, o, &fell_back) - glm::dvec3(0, 0, -1)), 0.0,
              1e-12);
  // Outward: level, tangent and away from the vertical axis through axis_point.
  o.gravity = {0, -1, 0};
  o.fallback = SkinFallback::Outward;
  o.axis_point = {1, 0, 2};
  for (glm::dvec3 up : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0)}) {
    const glm::dvec3 w = skin_direction(up, o, &fell_back, {4, 7, 2});
    EXPECT_TRUE(fell_back);
    EXPECT_NEAR(glm::length(w - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
  }
  const glm::dvec3 on_axis = skin_direction({0, 1, 0}, o, &fell_back, {1, 5, 2});
  EXPECT_NEAR(glm::length(on_axis), 1.0, 1e-12);
  EXPECT_NEAR(on_axis.y, 0.0, 1e-12);
}

TEST(Constraints, TopOfTheShouldersIsLeftFreeOrSlidesOutward) {
  test::AnalyticBody body;           // torso sphere only: its top has n = +y = -gravity
  body.head_radius = 0.0;
  body.head_center = {100, 100, 100};
  body.with_torso = true;
  body.torso_center = {0.5, 0, 0.5};  // a cell centre straight above the top
  body.torso_radius = 5.0;
  auto made = make_volume({{-8, -8, -8}, {8, 8, 8}, 1.0}, &body);
  ASSERT_TRUE(made.has_value());
  Volume v = std::move(*made);
  auto stats = apply_body_constraints(v, body);
  ASSERT_TRUE(stats.has_value());
  EXPECT_GT(stats->fallback, 0);
  const std::int64_t top = v.grid.index(v.grid.cell_of({0.5, 5.5, 0.5}));
  ASSERT_TRUE(touches_body(v, v.grid.coords(top)));
  EXPECT_EQ(v.kind[top], CellKind::Free);
  // Every other first-layer cell on the sphere's upper half runs down its slope.
  for (std::int64_t i = 0; i < v.grid.count(); ++i)
    if (v.kind[i] == CellKind::Skin) ASSERT_LT(v.direction[i].y, 0.0f) << i;

  BodyConstraintOptions o;
  o.fallback = SkinFallback::Outward;
  o.axis_point = {0.5, 0, 0.5};
  ASSERT_TRUE(apply_body_constraints(v, body, o).has_value());
  EXPECT_EQ(v.kind[top], CellKind::Skin);  // on the axis: some level direction
  EXPECT_NEAR(v.direction[top].y, 0.0f, 1e-6f);
}

TEST(Constraints, SurfaceCellsKeepTheirFlow) {
  test::AnalyticBody body;
  body.head_radius = 3.0;
  auto made = make_volume({{-5, -5, -5}, {5, 5, 5}, 1.0}, &body);
  ASSERT_TRUE(made.has_value());
  Volume v = std::move(*made);
  const std::int64_t above = v.grid.index(v.grid.cell_of({0.5, 3.5, 0.5}));
  v.kind[above] = CellKind::Surface;
  v.direction[above] = {1, 0, 0};
  ASSERT_TRUE(apply_body_constraints(v, body).has_value());
  EXPECT_EQ(v.kind[above], CellKind::Surface);
  EXPECT_EQ(v.direction[above], glm::vec3(1, 0, 0));
  clear_constraints(v);
  EXPECT_EQ(count_cells(v).surface + count_cells(v).scalp + count_cells(v).skin, 0);
  EXPECT_GT(count_cells(v).body, 0);
}

TEST(Constraints, PaperRuleConstrainsTheScalpToTheNormal) {
  test::AnalyticBody body;
  body.head_radius = 5.0;
  auto made = make_volume({{-8, -8, -8}, {8, 8, 8}, 0.5}, &body);
  ASSERT_TRUE(made.has_value());
  Volume v = std::move(*made);
  BodyConstraintOptions o;
  o.face.enabled = false;
  o.scalp.paper_normal = true;
  auto stats = apply_body_constraints(v, body, o);
  ASSERT_TRUE(stats.has_value());
  EXPECT_EQ(stats->scalp_top, 0);
  std::int64_t checked = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i)
    if (v.kind[i] == CellKind::Scalp) {
      const glm::dvec3 n = glm::normalize(v.grid.center(v.grid.coords(i)));
      EXPECT_NEAR(glm::dot(glm::dvec3(v.direction[i]), n), 1.0, 1e-6);
      ++checked;
    }
  EXPECT_GT(checked, 100);
  // The lift 0 rule is the bare downhill tangent; the lift tilts it toward n by atan(lift).
  BodyConstraintOptions flat;
  flat.scalp.lift = 0;
  const glm::dvec3 side(1, 0, 0);   // the side of the head: downhill is straight down
  EXPECT_NEAR(glm::length(scalp_direction(side, flat) - glm::dvec3(0, -1, 0)), 0.0, 1e-12);
  flat.scalp.lift = 1;
  EXPECT_NEAR(glm::length(scalp_direction(side, flat) - glm::normalize(glm::dvec3(1, -1, 0))),
              0.0, 1e-12);
  EXPECT_EQ(scalp_direction({0, 1, 0}, flat), glm::dvec3(0.0));   // the top: free
}

TEST(Constraints, ScalpNearSurfacesIsLeftFreeForTheSurfacesFlow) {
  test::AnalyticBody body;
  body.head_radius = 5.0;
  auto made = make_volume({{-8, -8, -8}, {8, 8, 8}, 1.0}, &body);
  ASSERT_TRUE(made.has_value());
  Volume v = std::move(*made);
  // A surface cell 2 cells off the side of the head (+x), another far from the scalp.
  const std::int64_t s = v.grid.index(v.grid.cell_of({7.5, 0.5, 0.5}));
  v.kind[s] = CellKind::Surface;
  v.direction[s] = {0, 0, 1};
  BodyConstraintOptions o;
  o.face.enabled = false;
  auto stats = apply_body_constraints(v, body, o);
  ASSERT_TRUE(stats.has_value());
  EXPECT_GT(stats->scalp_near_surface, 0);
  const glm::ivec3 cs = v.grid.coords(s);
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const glm::ivec3 c = v.grid.coords(i);
    if (!touches_body(v, c) || v.kind[i] == CellKind::Body || i == s) continue;
    if (5.0 * glm::normalize(v.grid.center(c)).y <= body.scalp_y) continue;   // face, not scalp
    const glm::ivec3 d = glm::abs(c - cs);
    const bool near = std::max({d.x, d.y, d.z}) <= o.scalp.surface_reach;
    if (near) { EXPECT_EQ(v.kind[i], CellKind::Free) << "cell " << i << " near the surface"; }
  }
  o.scalp.surface_reach = 0;
  ASSERT_TRUE(apply_body_constraints(v, body, o).has_value());
  EXPECT_EQ(v.kind[v.grid.index(cs - glm::ivec3(2, 0, 0))], CellKind::Scalp);
}

TEST(Constraints, RefusesBadOptions) {
  test::AnalyticBody body;
  auto v = make_volume({{-10, -10, -10}, {10, 10, 10}, 2.0}, &body);
  ASSERT_TRUE(v.has_value());
  BodyConstraintOptions o;
  o.gravity = {0, 0, 0};
  auto r = apply_body_constraints(*v, body, o);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("gravity"), std::string::npos);
  o.gravity = {0, -1, 0};
  o.parallel_degrees = 90;
  EXPECT_FALSE(apply_body_constraints(*v, body, o).has_value());
  o.parallel_degrees = 5;
  o.face.reach = -1;
  r = apply_body_constraints(*v, body, o);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("reach"), std::string::npos) << r.error().message;
  o.face.reach = FaceClearanceOptions{}.reach;
  o.scalp.lift = -0.1;
  r = apply_body_constraints(*v, body, o);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("lift"), std::string::npos) << r.error().message;
  o.scalp.lift = 0.6;
  o.scalp.top_degrees = 90;
  EXPECT_FALSE(apply_body_constraints(*v, body, o).has_value());
}

}  // namespace
}  // namespace coif::volume
