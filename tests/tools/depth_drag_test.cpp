#include "coif/tools/depth_drag.h"

#include <gtest/gtest.h>

#include "coif/sketch/view_frame.h"
#include "coif/tools/orbit_camera.h"
#include "tools/tools_fixture.h"

namespace coif::tools {
namespace {

using MB = MouseButton;

struct Scene {
  project::Document doc = test::two_view_document();
  std::vector<LiftedPoint> points;
  Scene() {
    project::Stroke s;
    s.points = {{100, 100}, {200, 150}};
    doc.views[0].strokes.push_back(s);
    project::View back = doc.views[0];
    back.side = project::ViewSide::Back;
    back.strokes.clear();
    doc.views.push_back(back);
    // The front stroke's points lifted to depth 3 cm.
    const sketch::ViewFrame f = sketch::view_frame(doc.views[0]);
    for (int i = 0; i < 2; ++i)
      points.push_back({PointRef{0, 0, i},
                        sketch::to_world(f, project::photo_to_head(doc.views[0].alignment,
                                                                   s.points[i]), 3.0)});
  }
};

TEST(DepthDrag, DragInTheSideViewSetsTheFrontDepth) {
  Scene sc;
  const ScreenProjection left = screen_projection(test::kView2D, test::kViewport, sc.doc.views[1]);
  DepthDrag drag;
  const glm::dvec2 at(*to_pixel(left, sc.points[1].world));
  EXPECT_TRUE(drag.handle(mouse_press(MB::Left, at + glm::dvec2(2, 1)), sc.doc, 1, left, sc.points)
                  .consumed);
  ASSERT_TRUE(drag.dragging());
  // In the left view +z (the front view's depth axis) points to the screen's left, 10 px/cm;
  // the vertical part of the drag does not count.
  ToolResult r = drag.handle(mouse_move(at + glm::dvec2(2 - 20, 1 + 7)), sc.doc, 1, left, sc.points);
  ASSERT_EQ(r.commands.size(), 1u);
  test::apply_all(sc.doc, r.commands);
  const auto& depths = sc.doc.views[0].strokes[0].depths;
  ASSERT_EQ(depths.size(), 1u);
  EXPECT_EQ(depths[0].point, 1);
  EXPECT_EQ(depths[0].view, 1);
  EXPECT_NEAR(depths[0].depth, 5.0, 1e-9);
  EXPECT_EQ(project::merge_key(r.commands[0]),
            project::merge_key(drag.handle(mouse_move(at), sc.doc, 1, left, sc.points).commands[0]));
  drag.handle(mouse_release(MB::Left, at), sc.doc, 1, left, sc.points);
  EXPECT_FALSE(drag.dragging());
  // Delete clears the override of the picked point.
  r = drag.handle(key_press(Key::Delete), sc.doc, 1, left, sc.points);
  test::apply_all(sc.doc, r.commands);
  EXPECT_TRUE(sc.doc.views[0].strokes[0].depths.empty());
}

TEST(DepthDrag, OwnAndParallelViewsCannotDrag) {
  Scene sc;
  DepthDrag drag;
  const ScreenProjection front = screen_projection(test::kView2D, test::kViewport, sc.doc.views[0]);
  const glm::dvec2 a(*to_pixel(front, sc.points[0].world));
  EXPECT_FALSE(drag.handle(mouse_press(MB::Left, a), sc.doc, 0, front, sc.points).consumed);
  const ScreenProjection back = screen_projection(test::kView2D, test::kViewport, sc.doc.views[2]);
  const glm::dvec2 b(*to_pixel(back, sc.points[0].world));
  EXPECT_TRUE(drag.handle(mouse_press(MB::Left, b), sc.doc, 2, back, sc.points).consumed);
  EXPECT_FALSE(drag.dragging());
  EXPECT_FALSE(drag.message().empty());
  EXPECT_TRUE(drag.handle(mouse_move(b + glm::dvec2(30, 0)), sc.doc, 2, back, sc.points).commands.empty());
}

TEST(DepthDrag, ThreeDViewRecordsAnotherView) {
  Scene sc;
  OrbitCamera cam;
  cam.target = sc.points[0].world;
  cam.yaw = 90.0;  // looking from the left
  const ScreenProjection p = screen_projection(cam, {800, 600});
  DepthDrag drag;
  const glm::dvec2 a(*to_pixel(p, sc.points[0].world));
  drag.handle(mouse_press(MB::Left, a), sc.doc, -1, p, sc.points);
  ASSERT_TRUE(drag.dragging());
  ToolResult r = drag.handle(mouse_move(a + glm::dvec2(-40, 0)), sc.doc, -1, p, sc.points);
  ASSERT_EQ(r.commands.size(), 1u);
  const auto& c = std::get<project::SetPointDepth>(r.commands[0]);
  EXPECT_NE(c.set_in_view, 0);
  EXPECT_GT(*c.depth, 3.0);  // dragged toward the front
  test::apply_all(sc.doc, r.commands);
}

}  // namespace
}  // namespace coif::tools
