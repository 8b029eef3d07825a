#include "coif/tools/mask_brush.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "coif/project/dirty.h"
#include "coif/project/history.h"
#include "tools/tools_fixture.h"

namespace coif::tools {
namespace {

using MB = MouseButton;
using project::MaskEditMode;
using test::kViewport;
// In the fixture's front view, screen pixels equal photo pixels.
const PhotoViewContext kFront{0, test::kView2D, kViewport};

// Sends events and returns every command they produced.
std::vector<project::Command> feed(MaskBrushTool& t, const project::Document& d,
                                   const std::vector<InputEvent>& events,
                                   const PhotoViewContext& ctx = kFront) {
  std::vector<project::Command> out;
  for (const InputEvent& e : events) {
    ToolResult r = t.handle(e, d, ctx);
    for (auto& c : r.commands) out.push_back(std::move(c));
  }
  return out;
}

// A drag from `path[0]` through the rest, released at the last point.
std::vector<InputEvent> drag(const std::vector<glm::dvec2>& path, Modifiers m = {}) {
  std::vector<InputEvent> ev{mouse_press(MB::Left, path.front(), m)};
  for (std::size_t i = 1; i < path.size(); ++i) ev.push_back(mouse_move(path[i], m));
  ev.push_back(mouse_release(MB::Left, path.back(), m));
  return ev;
}

// Distance from q to the polyline (one point: to that point).
double distance_to_path(glm::dvec2 q, const std::vector<glm::dvec2>& p) {
  double best = glm::length(q - p[0]);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const glm::dvec2 d = p[i + 1] - p[i];
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0 ? std::clamp(glm::dot(q - p[i], d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(q - (p[i] + t * d)));
  }
  return best;
}

const project::SetViewMask& only_mask_command(const std::vector<project::Command>& cs) {
  EXPECT_EQ(cs.size(), 1u);
  return std::get<project::SetViewMask>(cs.at(0));
}

TEST(MaskBrush, ADragIsOneEditOnReleaseFollowingTheCursor) {
  const project::Document d = test::two_view_document();
  MaskBrushTool t;
  // A wavy drag sampled about every pixel: nothing is sent while the button is held.
  std::vector<glm::dvec2> path;
  for (int i = 0; i <= 200; ++i) path.push_back({100.0 + i, 200.0 + 30.0 * std::sin(0.04 * i)});
  std::vector<InputEvent> ev = drag(path);
  for (std::size_t i = 0; i + 1 < ev.size(); ++i) {
    const ToolResult r = t.handle(ev[i], d, kFront);
    EXPECT_TRUE(r.consumed);
    EXPECT_TRUE(r.commands.empty()) << "event " << i;
    EXPECT_TRUE(t.dragging());
  }
  ASSERT_TRUE(t.active_edit());
  const ToolResult last = t.handle(ev.back(), d, kFront);
  EXPECT_FALSE(t.dragging());
  const project::SetViewMask& c = only_mask_command(last.commands);
  EXPECT_EQ(c.view, 0);
  ASSERT_EQ(c.mask.edits.size(), 1u);
  const project::MaskEdit& e = c.mask.edits[0];
  EXPECT_EQ(e.mode, MaskEditMode::Add);
  EXPECT_EQ(e.radius, t.radius_px());
  EXPECT_NEAR(glm::length(e.points.front() - path.front()), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(e.points.back() - path.back()), 0.0, 1e-9);
  // Decimated (the points are at least the spacing apart, the last excepted), yet every cursor
  // position lies within one spacing of the swept path: the painted band covers the drag.
  const double step = std::max(1.0, t.options().spacing * e.radius);
  EXPECT_LT(e.points.size(), path.size() / 2);
  for (std::size_t k = 1; k + 1 < e.points.size(); ++k) EXPECT_GE(glm::length(e.points[k] - e.points[k - 1]), step);
  for (const glm::dvec2& q : path) EXPECT_LE(distance_to_path(q, e.points), step + 1e-9);
  // The command is valid for the document and dirties the volume, not the photos' analysis.
  project::Document applied = d;
  ASSERT_TRUE(project::apply_command(applied, last.commands[0]));
  EXPECT_EQ(applied.views[0].mask.edits.size(), 1u);
  EXPECT_TRUE(applied.views[1].mask.edits.empty());
  const project::StageMask dirty = project::dirty_stages(last.commands[0]);
  EXPECT_TRUE(project::has_stage(dirty, project::Stage::Volume));
  EXPECT_FALSE(project::has_stage(dirty, project::Stage::Imaging));
}

TEST(MaskBrush, StrokesAppendInOrderAndEachIsOneUndoStep) {
  project::Document d = test::two_view_document();
  project::MaskEdit earlier;
  earlier.mode = MaskEditMode::Remove;
  earlier.radius = 4.0;
  earlier.points = {{5.0, 5.0}};
  d.views[0].mask.source = project::MaskSource::Segment;
  d.views[0].mask.edits = {earlier};
  project::History h;
  MaskBrushTool t;
  // Applied as the app does: every command through the history, sealed on release.
  auto stroke = [&](std::vector<glm::dvec2> path, Modifiers m = {}) {
    for (const InputEvent& e : drag(path, m)) {
      for (auto& c : t.handle(e, d, kFront).commands) ASSERT_TRUE(h.apply(d, std::move(c)));
      if (e.type == EventType::Release) h.seal();
    }
  };
  stroke({{50, 50}, {80, 50}, {120, 60}});
  stroke({{300, 300}, {310, 330}}, kShift);
  ASSERT_EQ(d.views[0].mask.edits.size(), 3u);
  EXPECT_EQ(d.views[0].mask.edits[0], earlier);  // kept, first
  EXPECT_EQ(d.views[0].mask.edits[1].mode, MaskEditMode::Add);
  EXPECT_EQ(d.views[0].mask.edits[2].mode, MaskEditMode::Remove);
  EXPECT_EQ(d.views[0].mask.source, project::MaskSource::Segment);  // the source is not touched
  EXPECT_EQ(h.undo_count(), 2u);
  h.undo(d);
  EXPECT_EQ(d.views[0].mask.edits.size(), 2u);
  h.undo(d);
  ASSERT_EQ(d.views[0].mask.edits.size(), 1u);
  EXPECT_EQ(d.views[0].mask.edits[0], earlier);
}

TEST(MaskBrush, ModifiersAndToggleChooseAddOrRemove) {
  const project::Document d = test::two_view_document();
  MaskBrushTool t;
  auto mode_of = [&](Modifiers m) {
    const auto cs = feed(t, d, drag({{100, 100}, {140, 100}}, m));
    return only_mask_command(cs).mask.edits.back().mode;
  };
  EXPECT_EQ(mode_of({}), MaskEditMode::Add);
  EXPECT_EQ(mode_of(kShift), MaskEditMode::Remove);
  EXPECT_EQ(mode_of(kAlt), MaskEditMode::Remove);
  EXPECT_TRUE(t.handle(key_press(Key::X), d, kFront).consumed);
  EXPECT_EQ(t.mode(), MaskEditMode::Remove);
  EXPECT_EQ(mode_of({}), MaskEditMode::Remove);
  EXPECT_EQ(mode_of(kShift), MaskEditMode::Add);
  feed(t, d, {key_press(Key::X)});
  EXPECT_EQ(t.mode(), MaskEditMode::Add);
  // Ctrl+left, the middle and right buttons belong to other handlers.
  EXPECT_FALSE(t.handle(mouse_press(MB::Left, {10, 10}, kCtrl), d, kFront).consumed);
  EXPECT_FALSE(t.handle(mouse_press(MB::Middle, {10, 10}), d, kFront).consumed);
  EXPECT_FALSE(t.handle(mouse_press(MB::Right, {10, 10}), d, kFront).consumed);
  EXPECT_FALSE(t.dragging());
}

TEST(MaskBrush, BracketsScaleTheRadiusWithinItsRange) {
  const project::Document d = test::two_view_document();
  MaskBrushTool t;
  const double r0 = t.radius_px();
  EXPECT_TRUE(t.handle(key_press(Key::RightBracket), d, kFront).consumed);
  EXPECT_NEAR(t.radius_px(), r0 * 1.25, 1e-12);
  feed(t, d, {key_press(Key::LeftBracket), key_press(Key::LeftBracket)});
  EXPECT_NEAR(t.radius_px(), r0 / 1.25, 1e-12);
  for (int i = 0; i < 100; ++i) feed(t, d, {key_press(Key::LeftBracket)});
  EXPECT_EQ(t.radius_px(), t.options().min_radius_px);
  for (int i = 0; i < 100; ++i) feed(t, d, {key_press(Key::RightBracket)});
  EXPECT_EQ(t.radius_px(), t.options().max_radius_px);
  // The radius a stroke started with is the one it keeps.
  t.set_radius_px(20.0);
  feed(t, d, {mouse_press(MB::Left, {100, 100}), key_press(Key::RightBracket), mouse_move({150, 100})});
  const auto cs = feed(t, d, {mouse_release(MB::Left, {150, 100})});
  EXPECT_EQ(only_mask_command(cs).mask.edits.back().radius, 20.0);
  EXPECT_EQ(t.radius_px(), 25.0);
  // Every edit the tool makes is one the project accepts, at both ends of the range.
  for (double r : {t.options().min_radius_px, t.options().max_radius_px}) {
    t.set_radius_px(r);
    project::Document applied = d;
    const auto c = feed(t, d, drag({{10, 10}}));
    EXPECT_TRUE(project::apply_command(applied, only_mask_command(c)));
  }
}

TEST(MaskBrush, EscapeDropsTheStrokeAndAClickPaintsOneDisc) {
  const project::Document d = test::two_view_document();
  MaskBrushTool t;
  EXPECT_TRUE(feed(t, d, {mouse_press(MB::Left, {100, 100}), mouse_move({200, 100}), key_press(Key::Escape),
                          mouse_release(MB::Left, {200, 100})})
                  .empty());
  EXPECT_FALSE(t.dragging());
  const auto cs = feed(t, d, drag({{123, 77}}));
  const project::MaskEdit& e = only_mask_command(cs).mask.edits.back();
  ASSERT_EQ(e.points.size(), 1u);
  EXPECT_NEAR(glm::length(e.points[0] - glm::dvec2(123, 77)), 0.0, 1e-9);
}

TEST(MaskBrush, PointsAreInPhotoPixelsWhateverTheZoom) {
  const project::Document d = test::two_view_document();
  // Zoomed in 2x about the viewport's centre: a 100 px screen drag is 50 photo pixels.
  PhotoViewContext zoomed = kFront;
  zoomed.view2d.pixels_per_cm = 20.0;
  MaskBrushTool t;
  const auto cs = feed(t, d, drag({{100, 200}, {200, 200}}), zoomed);
  const project::MaskEdit& e = only_mask_command(cs).mask.edits.back();
  const glm::dvec2 a = screen_to_photo(zoomed.view2d, kViewport, d.views[0].alignment, {100, 200});
  const glm::dvec2 b = screen_to_photo(zoomed.view2d, kViewport, d.views[0].alignment, {200, 200});
  EXPECT_NEAR(glm::length(e.points.front() - a), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(e.points.back() - b), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(b - a), 50.0, 1e-9);
  EXPECT_NEAR(screen_pixels_per_photo_pixel(kFront, d.views[0].alignment, {10, 10}), 1.0, 1e-9);
  EXPECT_NEAR(screen_pixels_per_photo_pixel(zoomed, d.views[0].alignment, {10, 10}), 2.0, 1e-9);
  // A rotated, scaled photo: the circle's scale is the similarity's, in any direction.
  project::Alignment rotated = d.views[0].alignment;
  rotated.rotation = 30.0;
  rotated.scale = 0.05;
  EXPECT_NEAR(screen_pixels_per_photo_pixel(kFront, rotated, {10, 10}), 0.5, 1e-9);
}

TEST(MaskBrush, NoViewNoEditWithAMessage) {
  const project::Document d = test::two_view_document();
  MaskBrushTool t;
  PhotoViewContext none = kFront;
  none.view = -1;
  const auto cs = feed(t, d, drag({{100, 100}, {150, 150}}), none);
  EXPECT_TRUE(cs.empty());
  EXPECT_FALSE(t.dragging());
  EXPECT_NE(t.message().find("open a photo"), std::string::npos) << t.message();
  // The second view is painted as itself.
  PhotoViewContext left = kFront;
  left.view = 1;
  const auto c2 = feed(t, d, drag({{100, 100}, {150, 150}}), left);
  EXPECT_EQ(only_mask_command(c2).view, 1);
  EXPECT_TRUE(t.message().empty());
}

TEST(MaskBrush, ALongStrokeStopsAtTheProjectLimit) {
  const project::Document d = test::two_view_document();
  MaskBrushOptions o;
  o.max_points = 10;
  MaskBrushTool t(o);
  std::vector<glm::dvec2> path;
  for (int i = 0; i < 50; ++i) path.push_back({10.0 + 8.0 * i, 100.0});
  const auto cs = feed(t, d, drag(path));
  EXPECT_EQ(only_mask_command(cs).mask.edits.back().points.size(), 10u);
  EXPECT_NE(t.message().find("at most 10"), std::string::npos);
}

}  // namespace
}  // namespace coif::tools
