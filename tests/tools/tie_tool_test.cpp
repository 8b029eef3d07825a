#include "coif/tools/tie_tool.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "coif/project/history.h"

namespace coif::tools {
namespace {

// An orthographic front view: 40 cm across 400 px, so 10 px per cm, centre at pixel (200, 200).
ScreenProjection front_view() {
  ScreenProjection p;
  p.world_to_clip = glm::ortho(-20.0, 20.0, -20.0, 20.0, -100.0, 100.0);
  // glm::ortho maps z to [-1, 1]; the tools want [0, 1].
  p.world_to_clip = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 0.5)) *
                    glm::scale(glm::dmat4(1.0), glm::dvec3(1, 1, 0.5)) * p.world_to_clip;
  p.viewport = {400.0, 400.0};
  p.orthographic = true;
  return p;
}

project::Document with_tie() {
  project::Document d;
  project::Tie t;
  t.center = {0.0, 5.0, -10.0};
  t.normal = {0.0, 0.0, -1.0};
  t.radius = 2.0;
  d.ties.push_back(t);
  return d;
}

Status apply(project::Document& d, const ToolResult& r) {
  for (const auto& c : r.commands) COIF_TRY(project::apply_command(d, c));
  return {};
}

TEST(TieTool, DraggingTheCentreMovesTheTieAndTheRimSetsItsRadius) {
  project::Document d = with_tie();
  const ScreenProjection p = front_view();
  TieTool tool;
  const auto c = to_pixel(p, d.ties[0].center);
  ASSERT_TRUE(c);
  ASSERT_NEAR(c->x, 200.0, 1e-6);
  ASSERT_NEAR(c->y, 150.0, 1e-6);
  ASSERT_TRUE(tool.handle(mouse_press(MouseButton::Left, {c->x, c->y}), d, p).consumed);
  EXPECT_EQ(tool.selected(), 0);
  auto r = tool.handle(mouse_move({c->x + 30.0, c->y + 10.0}), d, p);
  ASSERT_EQ(r.commands.size(), 1u);
  ASSERT_TRUE(apply(d, r));
  EXPECT_NEAR(d.ties[0].center.x, 3.0, 1e-6);   // 30 px right = 3 cm
  EXPECT_NEAR(d.ties[0].center.y, 4.0, 1e-6);   // 10 px down = 1 cm lower
  EXPECT_NEAR(d.ties[0].center.z, -10.0, 1e-6); // the depth is kept
  tool.handle(mouse_release(MouseButton::Left, {c->x + 30.0, c->y + 10.0}), d, p);
  // The rim handle sits radius * rim direction (+x here) from the centre.
  const auto h = tool.handles_px(d, p);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->second.x - h->first.x, 20.0, 1e-6);
  ASSERT_TRUE(tool.handle(mouse_press(MouseButton::Left, h->second), d, p).consumed);
  r = tool.handle(mouse_move(h->first + glm::dvec2(35.0, 0.0)), d, p);
  ASSERT_TRUE(apply(d, r));
  EXPECT_NEAR(d.ties[0].radius, 3.5, 1e-6);
  EXPECT_NEAR(d.ties[0].center.x, 3.0, 1e-6) << "the rim does not move the centre";
  // One merge key: a drag is one undo step.
  EXPECT_EQ(project::merge_key(r.commands[0]), "ties");
}

TEST(TieTool, RingIsDrawnAtTheRadiusAndDeleteRemovesTheSelectedTie) {
  project::Document d = with_tie();
  const ScreenProjection p = front_view();
  TieTool tool;
  const auto ring = tool.ring_px(d, 0, p);
  ASSERT_GT(ring.size(), 8u);
  EXPECT_EQ(ring.front(), ring.back());
  for (const glm::dvec2& q : ring) EXPECT_NEAR(glm::length(q - glm::dvec2(200.0, 150.0)), 20.0, 1e-6);
  // Nothing selected: Delete does nothing.
  EXPECT_TRUE(tool.handle(key_press(Key::Delete), d, p).commands.empty());
  tool.select(0);
  auto r = tool.handle(key_press(Key::Delete), d, p);
  ASSERT_TRUE(apply(d, r));
  EXPECT_TRUE(d.ties.empty());
  EXPECT_EQ(tool.selected(), -1);
  // Adding one selects it.
  project::Tie t;
  t.center = {1, 2, 3};
  ASSERT_TRUE(project::apply_command(d, tool.add_tie(d, t)));
  EXPECT_EQ(d.ties.size(), 1u);
  EXPECT_EQ(tool.selected(), 0);
}

TEST(TieTool, APressOnNothingDeselectsAndIsLeftToNavigation) {
  project::Document d = with_tie();
  const ScreenProjection p = front_view();
  TieTool tool;
  tool.select(0);
  const ToolResult r = tool.handle(mouse_press(MouseButton::Left, {20.0, 380.0}), d, p);
  EXPECT_FALSE(r.consumed);
  EXPECT_EQ(tool.selected(), -1);
}

}  // namespace
}  // namespace coif::tools
