// The hair selection tool and the selection set (issue 14 item 2), without a window: every
// mask is checked against a brute-force projection of the strands through the same camera, and
// what a step stores is checked to replay to the same strands.
#include <gtest/gtest.h>

#include <random>

#include "coif/styling/selection.h"
#include "coif/tools/selection_set.h"
#include "coif/tools/selection_tool.h"
#include "coif/tools/view2d.h"
#include "tools_fixture.h"

namespace coif::tools {
namespace {

using test::kView2D;
using test::kViewport;

// A grid of 10 x 10 vertical strands hanging 6 cm from roots at z = +5 (facing the front view)
// and a copy rooted at z = -5 (the back, hidden behind the head in the front view).
Strands grid_strands() {
  Strands s;
  s.offsets = {0};
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const glm::vec3 root(-9.0f + 2.0f * float(i), 2.0f + 2.0f * float(j), side == 0 ? 5.0f : -5.0f);
        for (int k = 0; k < 4; ++k) s.positions.push_back(root - glm::vec3(0, 2.0f * float(k), 0));
        s.offsets.push_back(std::uint32_t(s.positions.size()));
      }
  s.radius.assign(s.positions.size(), 0.004f);
  return s;
}

ScreenProjection front_projection() {
  project::View v;
  v.side = project::ViewSide::Front;
  return screen_projection(kView2D, kViewport, v);
}

// Strands whose root (or, with any, some point) projects inside `inside`.
template <class F>
styling::Mask brute(const Strands& s, const ScreenProjection& p, bool any, F inside) {
  styling::Mask m(s.strand_count(), 0);
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    const std::size_t last = any ? s.offsets[i + 1] : s.offsets[i] + 1;
    for (std::size_t k = s.offsets[i]; k < last; ++k) {
      const auto q = to_pixel(p, glm::dvec3(s.positions[k]));
      if (q && inside(glm::dvec2(*q))) m[i] = 1;
    }
  }
  return m;
}

void drag(SelectionTool& t, SelectionSet& sel, const ScreenProjection& p, const std::vector<glm::dvec2>& path,
          Modifiers m = {}) {
  t.handle(mouse_press(MouseButton::Left, path.front(), m), p, sel);
  for (std::size_t i = 1; i < path.size(); ++i) t.handle(mouse_move(path[i], m), p, sel);
  t.handle(mouse_release(MouseButton::Left, path.back(), m), p, sel);
}

styling::Mask eval(const SelectionSet& sel, const Strands& s) {
  auto m = sel.evaluate(s);
  EXPECT_TRUE(m) << m.error().message;
  return m ? *m : styling::Mask{};
}

TEST(SelectionTool, LassoSelectsTheStrandsWhoseRootsItEncloses) {
  const Strands s = grid_strands();
  const ScreenProjection p = front_projection();
  SelectionToolOptions o;
  o.shape = SelectShape::Lasso;
  o.test = project::SelectionTest::Root;
  o.near_side = false;
  SelectionTool tool(o);
  SelectionSet sel;
  // A triangle over the left of the grid, drawn as a dragged path.
  const std::vector<glm::dvec2> tri{{100, 50}, {260, 120}, {120, 230}};
  std::vector<glm::dvec2> path;
  for (int e = 0; e < 3; ++e)
    for (int k = 0; k < 20; ++k) path.push_back(tri[e] + (tri[(e + 1) % 3] - tri[e]) * (k / 20.0));
  drag(tool, sel, p, path);
  const styling::Mask got = eval(sel, s);
  const styling::Mask want = brute(s, p, false, [&](glm::dvec2 q) { return styling::inside_polygon(path, q); });
  EXPECT_EQ(got, want);
  EXPECT_GT(styling::count_selected(got), 4u);
  EXPECT_LT(styling::count_selected(got), s.strand_count() / 2);
}

TEST(SelectionTool, ShiftAddsCtrlSubtractsAndPlainReplaces) {
  const Strands s = grid_strands();
  const ScreenProjection p = front_projection();
  SelectionToolOptions o;
  o.shape = SelectShape::Rect;
  o.test = project::SelectionTest::Any;
  o.near_side = false;
  SelectionTool tool(o);
  auto in_rect = [](glm::dvec2 a, glm::dvec2 b) {
    return [=](glm::dvec2 q) { return q.x >= std::min(a.x, b.x) && q.x <= std::max(a.x, b.x) &&
                                      q.y >= std::min(a.y, b.y) && q.y <= std::max(a.y, b.y); };
  };
  const glm::dvec2 a0{90, 60}, a1{200, 200}, b0{150, 100}, b1{320, 260}, c0{170, 40}, c1{240, 300};
  const styling::Mask A = brute(s, p, true, in_rect(a0, a1)), B = brute(s, p, true, in_rect(b0, b1)),
                      C = brute(s, p, true, in_rect(c0, c1));
  SelectionSet sel;
  drag(tool, sel, p, {a0, a1});
  EXPECT_EQ(eval(sel, s), A);
  drag(tool, sel, p, {b0, b1}, kShift);
  drag(tool, sel, p, {c0, c1}, kCtrl);
  styling::Mask want(s.strand_count());
  for (std::size_t i = 0; i < want.size(); ++i) want[i] = (A[i] || B[i]) && !C[i];
  EXPECT_EQ(eval(sel, s), want);
  EXPECT_FALSE(sel.is_single_region());
  // What a step stores for a combination: the strands it selects now.
  const project::Selection stored = sel.to_project(want);
  ASSERT_EQ(stored.kind, project::SelectionKind::Strands);
  auto replay = styling::select(s, styling::from_project(stored));
  ASSERT_TRUE(replay);
  EXPECT_EQ(*replay, want);
  // A plain drag replaces all of it.
  drag(tool, sel, p, {b0, b1});
  EXPECT_EQ(eval(sel, s), B);
  EXPECT_TRUE(sel.is_single_region());
}

TEST(SelectionTool, ASingleScreenRegionIsStoredWithItsCameraAndReplaysExactly) {
  const Strands s = grid_strands();
  // A zoomed, panned view: the stored matrix is this view's, not the default one.
  View2D v2{{3.0, 9.0}, 23.0};
  project::View view;
  view.side = project::ViewSide::Front;
  const ScreenProjection p = screen_projection(v2, glm::dvec2(640, 480), view);
  for (const SelectShape shape : {SelectShape::Rect, SelectShape::Lasso, SelectShape::Brush}) {
    SelectionToolOptions o;
    o.shape = shape;
    o.near_side = false;
    o.radius_px = 60;
    SelectionTool tool(o);
    SelectionSet sel;
    drag(tool, sel, p, {{200, 120}, {330, 180}, {260, 330}});
    const styling::Mask mask = eval(sel, s);
    const project::Selection stored = sel.to_project(mask);
    if (shape == SelectShape::Brush) {
      // Three discs (moved more than half a radius each time): a combination, stored as strands.
      EXPECT_EQ(sel.terms().size(), 3u);
      EXPECT_EQ(stored.kind, project::SelectionKind::Strands);
    } else {
      EXPECT_EQ(stored.kind, shape == SelectShape::Rect ? project::SelectionKind::ScreenRect
                                                        : project::SelectionKind::ScreenLasso);
      EXPECT_EQ(stored.viewport, glm::dvec2(640, 480));
      EXPECT_EQ(stored.view_projection[0], p.world_to_clip[0][0]);
      EXPECT_EQ(stored.view_projection[13], p.world_to_clip[3][1]);  // column-major translation
    }
    auto replay = styling::select(s, styling::from_project(stored));
    ASSERT_TRUE(replay) << replay.error().message;
    EXPECT_EQ(*replay, mask) << "shape " << int(shape);
    EXPECT_GT(styling::count_selected(mask), 0u);
    // Inverted, it is still one region: the stored selection carries the invert flag.
    sel.invert();
    const styling::Mask inv = eval(sel, s);
    for (std::size_t i = 0; i < inv.size(); ++i) ASSERT_NE(inv[i], mask[i]);
    if (shape != SelectShape::Brush) {
      const project::Selection si = sel.to_project(inv);
      EXPECT_TRUE(si.invert);
      EXPECT_EQ(*styling::select(s, styling::from_project(si)), inv);
    }
  }
}

TEST(SelectionTool, RootTestIgnoresStrandsThatOnlyHangIntoTheRegion) {
  const Strands s = grid_strands();
  const ScreenProjection p = front_projection();
  // A band below the roots of the bottom row: only their lower points fall in it.
  const glm::dvec2 a = glm::dvec2(*to_pixel(p, {-10, 0.5, 5})), b = glm::dvec2(*to_pixel(p, {10, -3, 5}));
  for (const auto test : {project::SelectionTest::Root, project::SelectionTest::Any}) {
    SelectionToolOptions o;
    o.shape = SelectShape::Rect;
    o.test = test;
    o.near_side = false;
    SelectionTool tool(o);
    SelectionSet sel;
    drag(tool, sel, p, {a, b});
    const std::size_t n = styling::count_selected(eval(sel, s));
    if (test == project::SelectionTest::Root) EXPECT_EQ(n, 0u);
    else EXPECT_EQ(n, 60u);  // rows rooted at y = 2, 4, 6 reach into it, front and back (no depth test)
  }
}

TEST(SelectionTool, NearSideKeepsOnlyStrandsRootedOnTheHalfFacingTheView) {
  const Strands s = grid_strands();
  const ScreenProjection p = front_projection();
  SelectionToolOptions o;
  o.shape = SelectShape::Rect;
  o.near_side = true;
  SelectionTool tool(o);
  SelectionSet sel;
  const glm::dvec2 a{0, 0}, b = kViewport;
  tool.handle(mouse_press(MouseButton::Left, a), p, sel, glm::dvec3(0.0));
  tool.handle(mouse_move(b), p, sel, glm::dvec3(0.0));
  tool.handle(mouse_release(MouseButton::Left, b), p, sel, glm::dvec3(0.0));
  const styling::Mask m = eval(sel, s);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i], i < 100 ? 1 : 0) << "strand " << i;
  EXPECT_FALSE(sel.is_single_region());  // the plane is not a project kind: stored as strands
  EXPECT_EQ(sel.to_project(m).strands.size(), 100u);
}

TEST(SelectionTool, KeysSelectAllNoneAndInvert) {
  const Strands s = grid_strands();
  const ScreenProjection p = front_projection();
  SelectionTool tool;
  SelectionSet sel;
  EXPECT_TRUE(sel.empty());
  EXPECT_EQ(styling::count_selected(eval(sel, s)), 0u);
  EXPECT_EQ(sel.to_project({}).kind, project::SelectionKind::None);
  tool.handle(key_press(Key::I), p, sel);  // inverting nothing: everything
  EXPECT_EQ(styling::count_selected(eval(sel, s)), s.strand_count());
  tool.handle(key_press(Key::A, kAlt), p, sel);
  EXPECT_TRUE(sel.empty());
  tool.handle(key_press(Key::A), p, sel);
  EXPECT_EQ(styling::count_selected(eval(sel, s)), s.strand_count());
  EXPECT_EQ(sel.to_project(eval(sel, s)).kind, project::SelectionKind::All);
  // Two inverts cancel (the set does not grow).
  const auto before = sel.terms();
  sel.invert();
  sel.invert();
  EXPECT_EQ(sel.terms(), before);
  // A plain click in empty space selects nothing; a Shift click keeps the selection.
  drag(tool, sel, p, {{50, 50}, {51, 50}}, kShift);
  EXPECT_EQ(styling::count_selected(eval(sel, s)), s.strand_count());
  drag(tool, sel, p, {{50, 50}, {51, 50}});
  EXPECT_TRUE(sel.empty());
  // Ctrl on an empty selection takes nothing away from nothing.
  drag(tool, sel, p, {{10, 10}, {300, 300}}, kCtrl);
  EXPECT_TRUE(sel.empty());
}

TEST(SelectionTool, BrushPaintsDiscsAlongTheDragAndCtrlErases) {
  const Strands s = grid_strands();
  const ScreenProjection p = front_projection();
  SelectionToolOptions o;
  o.shape = SelectShape::Brush;
  o.near_side = false;
  o.test = project::SelectionTest::Root;
  o.radius_px = 15;
  SelectionTool tool(o);
  SelectionSet sel;
  std::vector<glm::dvec2> path;
  for (int k = 0; k <= 40; ++k) path.push_back({60.0 + 7.0 * k, 150.0});
  drag(tool, sel, p, path);
  // Every painted disc is within half a radius of the last: the band is covered without gaps.
  const auto& terms = sel.terms();
  ASSERT_GE(terms.size(), 2u);
  std::vector<glm::dvec2> centres;
  for (const auto& t : terms) centres.push_back(t.region.pixel_center);
  auto in_band = [&](glm::dvec2 q) {
    for (const auto& c : centres)
      if (glm::distance(c, q) <= o.radius_px) return true;
    return false;
  };
  EXPECT_EQ(eval(sel, s), brute(s, p, false, in_band));
  for (std::size_t i = 1; i < centres.size(); ++i) EXPECT_LE(glm::distance(centres[i], centres[i - 1]), 0.5 * 15 + 7.0 + 1e-9);
  // Ctrl+drag over the same path erases it all.
  drag(tool, sel, p, path, kCtrl);
  EXPECT_EQ(styling::count_selected(eval(sel, s)), 0u);
  // [ and ] scale the radius within its limits.
  for (int k = 0; k < 50; ++k) tool.handle(key_press(Key::RightBracket), p, sel);
  EXPECT_EQ(tool.options().radius_px, o.max_radius_px);
}

TEST(SelectionTool, ScalpPaintSelectsStrandsRootedUnderThePaintedPatch) {
  const Strands s = grid_strands();
  const ScreenProjection p = front_projection();
  // The "head": a quad at z = 5 through the front roots.
  const std::vector<glm::vec3> quad{{-20, -10, 5}, {20, -10, 5}, {20, 30, 5}, {-20, 30, 5}};
  const std::vector<std::uint32_t> idx{0, 1, 2, 0, 2, 3};
  const HeadHit hit = [&](const Ray& r) { return ray_mesh_hit(r, quad, idx); };
  SelectionToolOptions o;
  o.shape = SelectShape::Scalp;
  o.radius_px = 25;  // 2.5 cm at 10 px/cm
  SelectionTool tool(o);
  SelectionSet sel;
  const glm::dvec2 at = glm::dvec2(*to_pixel(p, {1, 10, 5}));
  tool.handle(mouse_press(MouseButton::Left, at), p, sel, glm::dvec3(0.0), hit);
  tool.handle(mouse_release(MouseButton::Left, at), p, sel, glm::dvec3(0.0), hit);
  ASSERT_EQ(sel.terms().size(), 1u);
  const project::Selection& sphere = sel.terms()[0].region;
  EXPECT_EQ(sphere.kind, project::SelectionKind::Sphere);
  EXPECT_NEAR(sphere.center.z, 5.0, 1e-9);
  EXPECT_NEAR(sphere.radius, 2.5, 1e-9);
  const styling::Mask m = eval(sel, s);
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    const glm::dvec3 root(s.positions[s.offsets[i]]);
    EXPECT_EQ(m[i] != 0, glm::distance(root, sphere.center) <= 2.5) << "strand " << i;
  }
  EXPECT_EQ(styling::count_selected(m), 5u);  // the root under the cursor and its 4 neighbours 2 cm away
  // Off the head nothing is painted, and the tool says why.
  tool.handle(mouse_press(MouseButton::Left, {-1000, -1000}), p, sel, glm::dvec3(0.0), hit);
  EXPECT_FALSE(tool.message().empty());
  tool.handle(mouse_release(MouseButton::Left, {-1000, -1000}), p, sel, glm::dvec3(0.0), hit);
  EXPECT_EQ(styling::count_selected(eval(sel, s)), 5u);
}

TEST(SelectionTool, RayMeshHitIsTheNearestTriangle) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<glm::vec3> pos{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {-1, -1, 3}, {1, -1, 3}, {0, 1, 3}};
  const std::vector<std::uint32_t> idx{0, 1, 2, 3, 4, 5};
  for (int k = 0; k < 200; ++k) {
    const Ray r{{u(rng) * 0.3, u(rng) * 0.3, 10.0}, {0, 0, -1}};
    const auto h = ray_mesh_hit(r, pos, idx);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->z, 3.0, 1e-12);
  }
  EXPECT_FALSE(ray_mesh_hit({{5, 5, 10}, {0, 0, -1}}, pos, idx));
}

}  // namespace
}  // namespace coif::tools
