// Selections stored in a project file replay as the SelectionSpec the artist made (issue 6):
// every kind goes document -> JSON text -> document -> from_project and selects exactly the
// strands the direct spec selects, and a stored lasso replays a cut bit for bit.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "coif/project/project_io.h"
#include "coif/styling/cut.h"
#include "coif/styling/selection.h"
#include "coif/styling/styling_step.h"
#include "fixtures.h"

namespace coif::styling {
namespace {

// An off-axis perspective three-quarter view, 900 x 700 pixels: its matrix is far from
// symmetric, so a transposed or row-major read of the stored matrix selects other strands.
glm::dmat4 three_quarter_view() {
  return glm::perspective(glm::radians(40.0), 900.0 / 700.0, 1.0, 200.0) *
         glm::lookAt(glm::dvec3(35, 12, 45), glm::dvec3(0, -2, 0), glm::dvec3(0, 1, 0));
}
const glm::dvec2 kViewport{900, 700};

std::array<double, 16> column_major(const glm::dmat4& m) {
  std::array<double, 16> a{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a[std::size_t(4 * c + r)] = m[c][r];
  return a;
}

/// The selection as `coif build` sees it: written into a project file, read back, mapped.
SelectionSpec through_file(const project::Selection& sel) {
  project::Document doc;
  project::StylingStep step;
  step.tool = "cut";
  step.selection = sel;
  doc.styling = {step};
  auto back = project::parse_project(project::to_json(doc), "replay.coif");
  EXPECT_TRUE(back) << back.error().message;
  if (!back) return {};
  EXPECT_TRUE(back->styling[0].selection == sel);
  return from_project(back->styling[0].selection);
}

/// A lasso around the crown and fringe in pixels of three_quarter_view() (concave, so the
/// even-odd rule matters).
std::vector<glm::dvec2> crown_lasso() {
  return {{300, 120}, {620, 140}, {560, 330}, {450, 240}, {330, 360}};
}

TEST(SelectionReplay, StoredLassoSelectsTheSameStrandsAsTheDirectSpec) {
  const Strands s = test::hanging_strands(800, 16);
  for (bool any : {false, true}) {
    SCOPED_TRACE(any ? "any point" : "root");
    SelectionSpec direct;
    direct.kind = SelectKind::ScreenLasso;
    direct.test = any ? PointTest::AnyPoint : PointTest::Root;
    direct.view_projection = three_quarter_view();
    direct.viewport = kViewport;
    direct.polygon = crown_lasso();

    project::Selection stored;
    stored.kind = project::SelectionKind::ScreenLasso;
    stored.view_projection = column_major(three_quarter_view());
    stored.viewport = kViewport;
    stored.polygon = crown_lasso();
    if (any) stored.test = project::SelectionTest::Any;  // root is the default

    const SelectionSpec replayed = through_file(stored);
    EXPECT_TRUE(replayed == direct);
    const Mask a = *select(s, direct);
    const Mask b = *select(s, replayed);
    EXPECT_EQ(a, b);
    // Not a trivial mask: the lasso catches some strands and misses others.
    EXPECT_GT(count_selected(a), 20u);
    EXPECT_LT(count_selected(a), s.strand_count() - 20u);

    // The matrix's layout matters: the transposed matrix selects different strands.
    project::Selection transposed = stored;
    transposed.view_projection = column_major(glm::transpose(three_quarter_view()));
    EXPECT_NE(*select(s, from_project(transposed)), a);
  }
}

TEST(SelectionReplay, StoredLassoReplaysACutExactly) {
  const Strands s = test::hanging_strands(400, 16);
  project::Document doc;
  project::StylingStep step;
  step.tool = "cut";
  step.params = {{"length", 6.0}};
  step.selection.kind = project::SelectionKind::ScreenLasso;
  step.selection.view_projection = column_major(three_quarter_view());
  step.selection.viewport = kViewport;
  step.selection.polygon = crown_lasso();
  step.selection.test = project::SelectionTest::Any;
  doc.styling = {step};
  auto back = project::parse_project(project::to_json(doc), "replay.coif");
  ASSERT_TRUE(back) << back.error().message;

  Strands replay = s;
  ASSERT_TRUE(apply_styling_steps(replay, back->styling, ToolContext{}));

  SelectionSpec lasso;
  lasso.kind = SelectKind::ScreenLasso;
  lasso.test = PointTest::AnyPoint;
  lasso.view_projection = three_quarter_view();
  lasso.viewport = kViewport;
  lasso.polygon = crown_lasso();
  Strands direct = s;
  const Mask mask = *select(direct, lasso);
  CutParams cp;
  cp.length = 6.0;
  ASSERT_TRUE(cut(direct, mask, cp));
  EXPECT_TRUE(test::identical(replay, direct));
  EXPECT_FALSE(test::identical(replay, s));  // the cut did something
}

TEST(SelectionReplay, EveryScreenAndUvKindMapsToItsSpec) {
  const Strands s = test::hanging_strands(600, 12);
  // Screen rectangle: project [x0, y0, x1, y1] -> rect_min / rect_max.
  project::Selection rect;
  rect.kind = project::SelectionKind::ScreenRect;
  rect.view_projection = column_major(three_quarter_view());
  rect.viewport = kViewport;
  rect.rect = {350, 150, 600, 400};
  rect.invert = true;
  SelectionSpec rect_spec;
  rect_spec.kind = SelectKind::ScreenRect;
  rect_spec.view_projection = three_quarter_view();
  rect_spec.viewport = kViewport;
  rect_spec.rect_min = {350, 150};
  rect_spec.rect_max = {600, 400};
  rect_spec.invert = true;
  EXPECT_TRUE(through_file(rect) == rect_spec);
  EXPECT_EQ(*select(s, through_file(rect)), *select(s, rect_spec));

  // Screen circle: "center" (px) and "radius" (px).
  project::Selection circle;
  circle.kind = project::SelectionKind::ScreenCircle;
  circle.view_projection = column_major(three_quarter_view());
  circle.viewport = kViewport;
  circle.pixel_center = {450, 250};
  circle.radius = 90;
  circle.test = project::SelectionTest::Any;
  SelectionSpec circle_spec;
  circle_spec.kind = SelectKind::ScreenCircle;
  circle_spec.test = PointTest::AnyPoint;
  circle_spec.view_projection = three_quarter_view();
  circle_spec.viewport = kViewport;
  circle_spec.circle_center = {450, 250};
  circle_spec.circle_radius = 90;
  EXPECT_TRUE(through_file(circle) == circle_spec);
  const Mask cm = *select(s, through_file(circle));
  EXPECT_EQ(cm, *select(s, circle_spec));
  EXPECT_GT(count_selected(cm), 0u);

  // None, and its inverse (every strand).
  project::Selection none;
  none.kind = project::SelectionKind::None;
  EXPECT_EQ(count_selected(*select(s, through_file(none))), 0u);
  none.invert = true;
  EXPECT_EQ(count_selected(*select(s, through_file(none))), s.strand_count());

  // Box keeps its historical "any point" default; "test": "root" narrows it.
  project::Selection box;
  box.kind = project::SelectionKind::Box;
  box.min = {-100, 5, -100};
  box.max = {100, 100, 100};
  EXPECT_EQ(through_file(box).test, PointTest::AnyPoint);
  box.test = project::SelectionTest::Root;
  EXPECT_EQ(through_file(box).test, PointTest::Root);
}

TEST(SelectionReplay, ScalpUvKindsMapToTheirSpec) {
  const head::HeadModel& h = test::canonical_head();
  const Strands s = test::head_strands(400, 8);
  project::Selection uv;
  uv.kind = project::SelectionKind::UvRect;
  uv.uv_min = {0.3, 0.2};
  uv.uv_max = {0.7, 0.8};
  SelectionSpec uv_spec;
  uv_spec.kind = SelectKind::UvRect;
  uv_spec.rect_min = {0.3, 0.2};
  uv_spec.rect_max = {0.7, 0.8};
  EXPECT_TRUE(through_file(uv) == uv_spec);
  const Mask a = *select(s, through_file(uv), &h);
  EXPECT_EQ(a, *select(s, uv_spec, &h));
  EXPECT_GT(count_selected(a), 0u);
  EXPECT_LT(count_selected(a), s.strand_count());

  project::Selection disc;
  disc.kind = project::SelectionKind::UvCircle;
  disc.uv_center = {0.5, 0.5};
  disc.uv_radius = 0.25;
  SelectionSpec disc_spec;
  disc_spec.kind = SelectKind::UvCircle;
  disc_spec.circle_center = {0.5, 0.5};
  disc_spec.circle_radius = 0.25;
  EXPECT_TRUE(through_file(disc) == disc_spec);
  const Mask b = *select(s, through_file(disc), &h);
  EXPECT_EQ(b, *select(s, disc_spec, &h));
  EXPECT_GT(count_selected(b), 0u);
}

}  // namespace
}  // namespace coif::styling
