#include "coif/styling/selection.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

// Front view: camera at +z looking down -z, 40 x 40 cm orthographic, 400 x 400 pixels.
glm::dmat4 front_view() {
  return glm::ortho(-20.0, 20.0, -20.0, 20.0, 0.1, 100.0) *
         glm::lookAt(glm::dvec3(0, 0, 50), glm::dvec3(0), glm::dvec3(0, 1, 0));
}

TEST(Selection, ProjectionMapsWorldToTopLeftPixels) {
  glm::dvec2 px;
  ASSERT_TRUE(project_to_pixels(front_view(), {400, 400}, {0, 0, 0}, px));
  EXPECT_NEAR(px.x, 200, 1e-9);
  EXPECT_NEAR(px.y, 200, 1e-9);
  ASSERT_TRUE(project_to_pixels(front_view(), {400, 400}, {-20, 20, 0}, px));
  EXPECT_NEAR(px.x, 0, 1e-9);
  EXPECT_NEAR(px.y, 0, 1e-9);
  // Behind a perspective camera nothing projects.
  const glm::dmat4 persp = glm::perspective(1.0, 1.0, 0.1, 100.0) *
                           glm::lookAt(glm::dvec3(0, 0, 50), glm::dvec3(0), glm::dvec3(0, 1, 0));
  EXPECT_FALSE(project_to_pixels(persp, {400, 400}, {0, 0, 60}, px));
}

TEST(Selection, RectLassoAndCircleAgreeWithDirectTests) {
  const Strands s = test::hanging_strands(500, 16);
  SelectionSpec rect;
  rect.kind = SelectKind::ScreenRect;
  rect.view_projection = front_view();
  rect.viewport = {400, 400};
  rect.rect_min = {150, 100};
  rect.rect_max = {260, 200};
  SelectionSpec lasso = rect;
  lasso.kind = SelectKind::ScreenLasso;
  lasso.polygon = {{150, 100}, {260, 100}, {260, 200}, {150, 200}};
  const Mask a = *select(s, rect);
  const Mask b = *select(s, lasso);
  std::size_t expected = 0;
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    // Root in pixels: x = (X + 20) * 10, y = (20 - Y) * 10.
    const glm::vec3 r = s.positions[s.offsets[i]];
    const double x = (r.x + 20.0) * 10.0, y = (20.0 - r.y) * 10.0;
    const bool in = x >= 150 && x <= 260 && y >= 100 && y <= 200;
    EXPECT_EQ(a[i], in ? 1 : 0) << i;
    EXPECT_EQ(b[i], a[i]) << i;
    expected += in;
  }
  EXPECT_GT(expected, 10u);
  // Any point selects a superset of root-only: below the sphere's equator (y < -2 cm, rows
  // > 220) there are no roots, only the hanging lengths.
  rect.test = PointTest::AnyPoint;
  const Mask any = *select(s, rect);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_GE(any[i], a[i]);
  SelectionSpec low = rect;
  low.rect_min = {0, 220};
  low.rect_max = {400, 400};
  EXPECT_GT(count_selected(*select(s, low)), 100u);
  low.test = PointTest::Root;
  EXPECT_EQ(count_selected(*select(s, low)), 0u);
  // Circle brush.
  SelectionSpec circle = rect;
  circle.kind = SelectKind::ScreenCircle;
  circle.test = PointTest::Root;
  circle.circle_center = {200, 120};
  circle.circle_radius = 40;
  const Mask c = *select(s, circle);
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    const glm::vec3 r = s.positions[s.offsets[i]];
    const double dx = (r.x + 20.0) * 10.0 - 200, dy = (20.0 - r.y) * 10.0 - 120;
    EXPECT_EQ(c[i], dx * dx + dy * dy <= 1600 ? 1 : 0);
  }
}

TEST(Selection, SphereBoxStrandsInvertAllNone) {
  const Strands s = test::hanging_strands(300, 16);
  SelectionSpec sp;
  sp.kind = SelectKind::Sphere;
  sp.center = {0, 10, 0};
  sp.radius = 5;
  sp.test = PointTest::AnyPoint;
  const Mask m = *select(s, sp);
  sp.invert = true;
  const Mask inv = *select(s, sp);
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_NE(m[i], inv[i]);
    bool hit = false;
    for (const auto& p : s.strand_positions(i)) hit = hit || glm::length(glm::dvec3(p) - sp.center) <= 5.0;
    EXPECT_EQ(m[i], hit ? 1 : 0);
  }
  EXPECT_EQ(count_selected(*select(s, SelectionSpec{})), s.strand_count());
  SelectionSpec none;
  none.kind = SelectKind::None;
  EXPECT_EQ(count_selected(*select(s, none)), 0u);
  SelectionSpec list;
  list.kind = SelectKind::Strands;
  list.strands = {3, 5};
  const Mask l = *select(s, list);
  EXPECT_EQ(count_selected(l), 2u);
  EXPECT_TRUE(l[3] && l[5]);
  list.strands = {3, 300};
  auto bad = select(s, list);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("selection.strands[1]"), std::string::npos) << bad.error().message;
  // From the project's stored selection.
  project::Selection ps;
  ps.kind = project::SelectionKind::Box;
  ps.min = {-100, 5, -100};
  ps.max = {100, 100, 100};
  const Mask box = *select(s, from_project(ps));
  for (std::size_t i = 0; i < box.size(); ++i) {
    bool hit = false;
    for (const auto& p : s.strand_positions(i)) hit = hit || p.y >= 5.0f;
    EXPECT_EQ(box[i], hit ? 1 : 0);
  }
}

TEST(Selection, ScalpUvRegions) {
  const head::HeadModel& h = test::canonical_head();
  const Strands s = test::head_strands(400, 8);
  SelectionSpec uv;
  uv.kind = SelectKind::UvRect;
  uv.rect_min = {0.4, 0.2};
  uv.rect_max = {0.6, 0.9};
  EXPECT_FALSE(select(s, uv));  // needs the head
  const Mask m = *select(s, uv, &h);
  std::size_t n = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const auto q = h.scalp_to_uv(glm::dvec3(s.positions[s.offsets[i]]));
    const bool in = q && q->x >= 0.4 && q->x <= 0.6 && q->y >= 0.2 && q->y <= 0.9;
    EXPECT_EQ(m[i], in ? 1 : 0);
    n += in;
  }
  EXPECT_GT(n, 10u);
  uv.kind = SelectKind::UvCircle;
  uv.circle_center = {0.5, 0.5};
  uv.circle_radius = 0.2;
  const Mask c = *select(s, uv, &h);
  EXPECT_GT(count_selected(c), 5u);
  EXPECT_LT(count_selected(c), s.strand_count());
}

TEST(Selection, BadSpecsNameTheField) {
  const Strands s = test::hanging_strands(10, 4);
  SelectionSpec l;
  l.kind = SelectKind::ScreenLasso;
  l.polygon = {{0, 0}, {1, 1}};
  auto r = select(s, l, nullptr, "styling[1].selection");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("styling[1].selection.polygon", 0), 0u) << r.error().message;
  EXPECT_FALSE(check_mask(s, Mask(3, 1), "cut"));
}

}  // namespace
}  // namespace coif::styling
