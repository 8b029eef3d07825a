#include "coif/tools/stroke_tool.h"

#include <gtest/gtest.h>

#include "coif/project/history.h"
#include "tools/tools_fixture.h"

namespace coif::tools {
namespace {

using project::Command;
using test::apply_all;
using MB = MouseButton;

const PhotoViewContext kFront{0, test::kView2D, test::kViewport};

/// Press and release at one spot; returns every command emitted.
std::vector<Command> click(StrokeTool& t, project::Document& d, glm::dvec2 p, Modifiers m = {},
                           const PhotoViewContext& c = kFront) {
  std::vector<Command> out;
  for (const InputEvent& e : {mouse_press(MB::Left, p, m), mouse_release(MB::Left, p, m)}) {
    ToolResult r = t.handle(e, d, c);
    apply_all(d, r.commands);
    out.insert(out.end(), r.commands.begin(), r.commands.end());
  }
  return out;
}

std::vector<Command> send(StrokeTool& t, project::Document& d, const InputEvent& e,
                          const PhotoViewContext& c = kFront) {
  ToolResult r = t.handle(e, d, c);
  apply_all(d, r.commands);
  return r.commands;
}

project::Document with_stroke(std::vector<glm::dvec2> pts) {
  project::Document d = test::two_view_document();
  project::Stroke s;
  s.points = std::move(pts);
  d.views[0].strokes.push_back(s);
  return d;
}

TEST(StrokeTool, TwoClicksMakeAStrokeAndMoreClicksExtendIt) {
  project::Document d = test::two_view_document();
  StrokeTool t;
  EXPECT_TRUE(click(t, d, {100, 100}).empty());
  ASSERT_TRUE(t.pending_point());
  test::expect_points({*t.pending_point()}, {glm::dvec2(100, 100)});
  EXPECT_TRUE(d.views[0].strokes.empty());

  auto cs = click(t, d, {150, 120});
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<project::AddStroke>(cs[0]));
  ASSERT_EQ(d.views[0].strokes.size(), 1u);
  test::expect_points(d.views[0].strokes[0].points, {{100, 100}, {150, 120}});
  EXPECT_FALSE(t.pending_point());
  ASSERT_TRUE(t.active_stroke());
  EXPECT_EQ(t.active_stroke()->stroke, 0);

  cs = click(t, d, {200, 160});
  ASSERT_EQ(cs.size(), 1u);
  const auto& ins = std::get<project::SetStrokePoints>(cs[0]);
  EXPECT_EQ(ins.edit, project::PointEdit::Insert);
  EXPECT_EQ(ins.point, 2);
  test::expect_points({d.views[0].strokes[0].points.back()}, {glm::dvec2(200, 160)});

  // Enter finishes: the next click starts another stroke.
  EXPECT_TRUE(t.handle(key_press(Key::Enter), d, kFront).consumed);
  EXPECT_FALSE(t.active_stroke());
  EXPECT_TRUE(click(t, d, {300, 300}).empty());
  click(t, d, {320, 340});
  ASSERT_EQ(d.views[0].strokes.size(), 2u);
  test::expect_points(d.views[0].strokes[1].points, {{300, 300}, {320, 340}});
  EXPECT_EQ(d.views[0].strokes[0].points.size(), 3u);
}

TEST(StrokeTool, PressAndDragPlacesThePointWhereReleased) {
  project::Document d = test::two_view_document();
  StrokeTool t;
  click(t, d, {50, 50});
  send(t, d, mouse_press(MB::Left, {80, 60}));
  send(t, d, mouse_move({90, 70}));
  send(t, d, mouse_move({95, 90}));
  send(t, d, mouse_release(MB::Left, {95, 90}));
  test::expect_points({d.views[0].strokes[0].points.back()}, {glm::dvec2(95, 90)});
}

TEST(StrokeTool, DragMovesAPointAsOneUndoStep) {
  project::Document d = with_stroke({{100, 100}, {200, 100}, {300, 150}});
  project::History h;
  StrokeTool t;
  auto run = [&](const InputEvent& e) {
    for (Command& c : t.handle(e, d, kFront).commands) ASSERT_TRUE(h.apply(d, c));
  };
  run(mouse_press(MB::Left, {203, 98}));  // within the pick radius of point 1
  ASSERT_TRUE(t.selected_point());
  EXPECT_EQ(t.selected_point()->point, 1);
  run(mouse_move({204, 99}));  // below the drag threshold: nothing moves
  test::expect_points({d.views[0].strokes[0].points[1]}, {glm::dvec2(200, 100)});
  run(mouse_move({213, 118}));
  run(mouse_move({223, 138}));
  run(mouse_release(MB::Left, {223, 138}));
  h.seal();
  // The grab offset is kept: the point moved by the cursor's motion.
  test::expect_points({d.views[0].strokes[0].points[1]}, {glm::dvec2(220, 140)});
  test::expect_points({d.views[0].strokes[0].points[0]}, {glm::dvec2(100, 100)});
  EXPECT_EQ(h.undo_count(), 1u);
  h.undo(d);
  test::expect_points({d.views[0].strokes[0].points[1]}, {glm::dvec2(200, 100)});
}

TEST(StrokeTool, CtrlClickOnTheCurveInsertsAPoint) {
  // The first segment is straight (its neighbours are collinear), so the displayed curve
  // passes through (150, 100).
  project::Document d = with_stroke({{100, 100}, {200, 100}, {300, 100}, {300, 300}});
  StrokeTool t;
  auto cs = click(t, d, {150, 102}, kCtrl);
  ASSERT_EQ(cs.size(), 1u);
  const auto& c = std::get<project::SetStrokePoints>(cs[0]);
  EXPECT_EQ(c.edit, project::PointEdit::Insert);
  EXPECT_EQ(c.point, 1);
  test::expect_points(d.views[0].strokes[0].points, {{100, 100}, {150, 102}, {200, 100}, {300, 100}, {300, 300}});
  // Far from every curve Ctrl+click does not insert into the stroke.
  cs = click(t, d, {50, 380}, kCtrl);
  EXPECT_TRUE(cs.empty());
  EXPECT_EQ(d.views[0].strokes[0].points.size(), 5u);
}

TEST(StrokeTool, DeleteRemovesPointsThenTheStroke) {
  project::Document d = with_stroke({{100, 100}, {200, 100}, {300, 150}});
  StrokeTool t;
  click(t, d, {200, 100});
  auto cs = send(t, d, key_press(Key::Delete));
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(std::get<project::SetStrokePoints>(cs[0]).edit, project::PointEdit::Delete);
  test::expect_points(d.views[0].strokes[0].points, {{100, 100}, {300, 150}});
  click(t, d, {300, 150});
  cs = send(t, d, key_press(Key::Delete));
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<project::RemoveStroke>(cs[0]));
  EXPECT_TRUE(d.views[0].strokes.empty());
  EXPECT_FALSE(t.selected_point());
  EXPECT_TRUE(send(t, d, key_press(Key::Delete)).empty());
}

TEST(StrokeTool, KindToggle) {
  project::Document d = with_stroke({{100, 100}, {200, 100}});
  StrokeTool t;
  EXPECT_FALSE(t.handle(key_press(Key::K), d, kFront).consumed);  // nothing selected
  click(t, d, {100, 100});
  send(t, d, key_press(Key::K));
  EXPECT_EQ(d.views[0].strokes[0].kind, project::SplineKind::CatmullRom);
  send(t, d, key_press(Key::K));
  EXPECT_EQ(d.views[0].strokes[0].kind, project::SplineKind::Hermite);
}

TEST(StrokeTool, ClickingCurvesSelectsStrokesAndShiftAdds) {
  project::Document d = with_stroke({{100, 50}, {100, 350}});
  project::Stroke s2;
  s2.points = {{200, 50}, {200, 350}};
  d.views[0].strokes.push_back(s2);
  StrokeTool t;
  click(t, d, {102, 200});
  ASSERT_EQ(t.selected_strokes().size(), 1u);
  EXPECT_EQ(t.selected_strokes()[0].stroke, 0);
  click(t, d, {198, 210});  // plain click replaces
  ASSERT_EQ(t.selected_strokes().size(), 1u);
  EXPECT_EQ(t.selected_strokes()[0].stroke, 1);
  click(t, d, {101, 180}, kShift);  // Shift adds
  EXPECT_EQ(t.selected_strokes().size(), 2u);
  click(t, d, {101, 180}, kShift);  // and toggles off
  EXPECT_EQ(t.selected_strokes().size(), 1u);
  EXPECT_TRUE(d.views[0].strokes.size() == 2 && !t.pending_point());
  // Delete with strokes selected and no point removes them.
  click(t, d, {101, 180}, kShift);
  send(t, d, key_press(Key::Delete));
  EXPECT_TRUE(d.views[0].strokes.empty());
}

TEST(StrokeTool, ConnectOrdersStrokesAcrossTheSurfaceWhateverTheClickOrder) {
  // Three roughly vertical strokes at x = 300, 100, 200 (the middle one drawn upwards).
  project::Document d = with_stroke({{300, 50}, {305, 200}, {300, 350}});
  project::Stroke b, c;
  b.points = {{100, 40}, {110, 340}};
  c.points = {{200, 360}, {195, 60}};
  d.views[0].strokes.push_back(b);
  d.views[0].strokes.push_back(c);
  StrokeTool t;
  EXPECT_FALSE(t.connect_selected(d));  // nothing selected
  click(t, d, {302, 125});
  click(t, d, {105, 190}, kShift);
  click(t, d, {197, 210}, kShift);
  ASSERT_EQ(t.selected_strokes().size(), 3u);
  auto cmd = t.connect_selected(d);
  ASSERT_TRUE(cmd) << cmd.error().message;
  apply_all(d, {*cmd});
  ASSERT_EQ(d.surfaces.size(), 1u);
  const auto& refs = d.surfaces[0].strokes;
  ASSERT_EQ(refs.size(), 3u);
  EXPECT_EQ(refs[0].stroke, 1);  // x = 100
  EXPECT_EQ(refs[1].stroke, 2);  // x = 200
  EXPECT_EQ(refs[2].stroke, 0);  // x = 300
}

TEST(StrokeTool, OrderAcrossSortsHorizontalStrokesByHeight) {
  std::vector<std::vector<glm::dvec3>> lines = {
      {{0, 5, 0}, {10, 5, 1}}, {{10, -3, 0}, {0, -3, 0}}, {{0, 12, 0}, {3, 12, 0}, {10, 12, 0}}};
  EXPECT_EQ(order_across(lines), (std::vector<int>{1, 0, 2}));
  std::swap(lines[0], lines[2]);
  EXPECT_EQ(order_across(lines), (std::vector<int>{1, 2, 0}));
}

TEST(StrokeTool, SurvivesUndoOfTheStrokeBeingDrawn) {
  project::Document d = test::two_view_document();
  project::History h;
  StrokeTool t;
  for (glm::dvec2 p : {glm::dvec2(10, 10), glm::dvec2(60, 60)})
    for (const InputEvent& e : {mouse_press(MB::Left, p), mouse_release(MB::Left, p)})
      for (Command& c : t.handle(e, d, kFront).commands) ASSERT_TRUE(h.apply(d, c));
  ASSERT_EQ(d.views[0].strokes.size(), 1u);
  h.undo(d);
  ASSERT_TRUE(d.views[0].strokes.empty());
  // The tool notices the stroke is gone: the next click starts a new one.
  EXPECT_TRUE(click(t, d, {200, 200}).empty());
  EXPECT_TRUE(t.pending_point());
}

TEST(StrokeTool, IgnoresAltAndOtherButtons) {
  project::Document d = test::two_view_document();
  StrokeTool t;
  EXPECT_FALSE(t.handle(mouse_press(MB::Left, {10, 10}, kAlt), d, kFront).consumed);
  EXPECT_FALSE(t.handle(mouse_press(MB::Middle, {10, 10}), d, kFront).consumed);
  EXPECT_FALSE(t.pending_point());
}

TEST(StrokeTool, PicksThroughZoomAndAlignment) {
  project::Document d = with_stroke({{100, 100}, {200, 100}});
  d.views[0].alignment.rotation = 30.0;
  PhotoViewContext c{0, View2D{{-3.0, 8.0}, 27.0}, {640, 480}};
  StrokeTool t;
  const glm::dvec2 s = photo_to_screen(c.view2d, c.viewport, d.views[0].alignment, {200, 100});
  t.handle(mouse_press(MB::Left, s + glm::dvec2(3, -2)), d, c);
  ASSERT_TRUE(t.selected_point());
  EXPECT_EQ(t.selected_point()->point, 1);
}

}  // namespace
}  // namespace coif::tools
