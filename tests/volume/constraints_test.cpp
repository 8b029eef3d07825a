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

TEST(Constraints, ScalpCellsPointAlongTheNormalSkinCellsAreLevelTangents) {
  test::AnalyticBody body;
  body.head_radius = 5.0;
  body.scalp_y = -1.0;
  auto made = make_volume({{-8, -8, -8}, {8, 8, 8}, 0.5}, &body);
  ASSERT_TRUE(made.has_value());
  Volume v = std::move(*made);
  auto stats = apply_body_constraints(v, body);
  ASSERT_TRUE(stats.has_value()) << stats.error().message;
  EXPECT_GT(stats->scalp, 100);
  EXPECT_GT(stats->skin, 50);
  const glm::dvec3 g(0, -1, 0);
  std::int64_t scalp = 0, skin = 0, fallback = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const glm::ivec3 c = v.grid.coords(i);
    const glm::dvec3 p = v.grid.center(c);
    const glm::dvec3 n = glm::normalize(p);  // the sphere's normal at the nearest point
    const glm::dvec3 d(v.direction[i]);
    if (v.kind[i] == CellKind::Scalp) {
      ++scalp;
      ASSERT_TRUE(touches_body(v, c));
      EXPECT_NEAR(glm::dot(d, n), 1.0, 1e-6) << "scalp cell " << i;
      EXPECT_GT(5.0 * n.y, body.scalp_y);
    } else if (v.kind[i] == CellKind::Skin) {
      ++skin;
      ASSERT_TRUE(touches_body(v, c));
      EXPECT_NEAR(glm::length(d), 1.0, 1e-6);
      EXPECT_NEAR(glm::dot(d, g), 0.0, 1e-6) << "skin cell " << i << " not level";
      EXPECT_NEAR(glm::dot(d, n), 0.0, 1e-6) << "skin cell " << i << " not tangent";
      // Same sense as g x n (not its opposite).
      EXPECT_GT(glm::dot(d, glm::cross(g, n)), 0.0);
    } else if (v.kind[i] == CellKind::Free && touches_body(v, c)) {
      // Only the fallback leaves a first-layer cell free: the bottom of the head, n ~ gravity.
      EXPECT_LT(glm::length(glm::cross(g, n)), std::sin(5.0 * M_PI / 180)) << "cell " << i;
      ++fallback;
    }
  }
  EXPECT_EQ(scalp, stats->scalp);
  EXPECT_EQ(skin, stats->skin);
  EXPECT_EQ(fallback, stats->fallback);
}

TEST(Constraints, GravityParallelToTheNormalFallsBack) {
  BodyConstraintOptions o;
  bool fell_back = false;
  EXPECT_EQ(skin_direction({0, 1, 0}, o, &fell_back), glm::dvec3(0.0));
  EXPECT_TRUE(fell_back);
  // 3 degrees off vertical is still within the default 5 degrees.
  const double a = 3.0 * M_PI / 180;
  EXPECT_EQ(skin_direction({std::sin(a), std::cos(a), 0}, o, &fell_back), glm::dvec3(0.0));
  EXPECT_TRUE(fell_back);
  // 10 degrees is not.
  const double b = 10.0 * M_PI / 180;
  const glm::dvec3 n(std::sin(b), std::cos(b), 0);
  const glm::dvec3 t = skin_direction(n, o, &fell_back);
  EXPECT_FALSE(fell_back);
  EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-12);
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  // WorldAxis: still level and tangent where g x n vanishes.
  o.fallback = SkinFallback::WorldAxis;
  for (glm::dvec3 up : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0)}) {
    const glm::dvec3 w = skin_direction(up, o, &fell_back);
    EXPECT_TRUE(fell_back);
    EXPECT_NEAR(glm::length(w), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(w, up), 0.0, 1e-12);
  }
}

TEST(Constraints, TopOfTheShouldersIsLeftFreeOrUsesTheWorldAxis) {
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

  BodyConstraintOptions o;
  o.fallback = SkinFallback::WorldAxis;
  ASSERT_TRUE(apply_body_constraints(v, body, o).has_value());
  EXPECT_EQ(v.kind[top], CellKind::Skin);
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
}

}  // namespace
}  // namespace coif::volume
