#include "coif/tools/template_tool.h"

#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>

#include "tools/tools_fixture.h"

namespace coif::tools {
namespace {

using MB = MouseButton;

struct Scene {
  project::Document doc = test::two_view_document();
  ScreenProjection front;
  Scene() {
    project::Template t;
    t.name = "bun";
    t.transform.translate = {0.0, 5.0, 0.0};  // at the screen centre (200, 200)
    doc.templates.push_back(t);
    front = screen_projection(test::kView2D, test::kViewport, doc.views[0]);
  }
  void drag(TemplateTool& tool, glm::dvec2 a, glm::dvec2 b) {
    test::apply_all(doc, tool.handle(mouse_press(MB::Left, a), doc, front).commands);
    for (int i = 1; i <= 4; ++i)
      test::apply_all(doc, tool.handle(mouse_move(glm::mix(a, b, i / 4.0)), doc, front).commands);
    test::apply_all(doc, tool.handle(mouse_release(MB::Left, b), doc, front).commands);
  }
};

TEST(TemplateTool, EulerRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-170.0, 170.0), v(-85.0, 85.0);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 e(u(rng), v(rng), u(rng));
    const glm::dvec3 back = matrix_to_euler(euler_to_matrix(e));
    EXPECT_NEAR(glm::length(back - e), 0.0, 1e-7) << e.x << " " << e.y << " " << e.z;
  }
  // Gimbal lock still reproduces the rotation.
  const glm::dmat3 r = euler_to_matrix({30.0, 90.0, 0.0});
  const glm::dmat3 r2 = euler_to_matrix(matrix_to_euler(r));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(r[c] - r2[c]), 0.0, 1e-7);
}

TEST(TemplateTool, ClickSelectsThenAxisDragTranslates) {
  Scene sc;
  TemplateTool tool;
  EXPECT_TRUE(tool.handles(sc.doc, sc.front).empty());
  EXPECT_TRUE(tool.handle(mouse_press(MB::Left, {203, 198}), sc.doc, sc.front).consumed);
  tool.handle(mouse_release(MB::Left, {203, 198}), sc.doc, sc.front);
  EXPECT_EQ(tool.selected(), 0);
  const auto hs = tool.handles(sc.doc, sc.front);
  ASSERT_EQ(hs.size(), 4u);
  EXPECT_NEAR(glm::length(hs[0].b_px - glm::dvec2(280, 200)), 0.0, 1e-6);  // +x to the right
  EXPECT_NEAR(glm::length(hs[1].b_px - glm::dvec2(200, 120)), 0.0, 1e-6);  // +y up
  sc.drag(tool, {250, 201}, {270, 230});  // along x by 20 px = 2 cm; the y part is ignored
  EXPECT_NEAR(glm::length(sc.doc.templates[0].transform.translate - glm::dvec3(2, 5, 0)), 0.0, 1e-9);
  sc.drag(tool, {272, 200}, {272, 200});  // no motion, no command
  // The z axis points at the viewer in the front view: it has no handle to grab; the centre
  // moves in the view plane.
  sc.drag(tool, {220, 200}, {200, 150});
  EXPECT_NEAR(glm::length(sc.doc.templates[0].transform.translate - glm::dvec3(0, 10, 0)), 0.0,
              1e-9);
}

TEST(TemplateTool, RingRotatesAboutTheViewAxis) {
  Scene sc;
  TemplateTool tool;
  tool.select(0);
  tool.set_mode(TransformMode::Rotate);
  const auto hs = tool.handles(sc.doc, sc.front);
  ASSERT_TRUE(hs[2].ring);
  // A quarter turn counter-clockwise on screen, from the ring's right to its top.
  const std::vector<glm::dvec2> path = {{240, 200}, {228.3, 171.7}, {200, 160}};
  test::apply_all(sc.doc, tool.handle(mouse_press(MB::Left, path[0]), sc.doc, sc.front).commands);
  for (glm::dvec2 p : path)
    test::apply_all(sc.doc, tool.handle(mouse_move(p), sc.doc, sc.front).commands);
  tool.handle(mouse_release(MB::Left, path.back()), sc.doc, sc.front);
  EXPECT_NEAR(sc.doc.templates[0].transform.rotate.z, 90.0, 1e-6);
  EXPECT_NEAR(sc.doc.templates[0].transform.rotate.x, 0.0, 1e-6);
}

TEST(TemplateTool, AxisScaleDoublesPerHandleLength) {
  Scene sc;
  TemplateTool tool;
  tool.select(0);
  EXPECT_TRUE(tool.handle(key_press(Key::S), sc.doc, sc.front).consumed);
  EXPECT_EQ(tool.mode(), TransformMode::Scale);
  sc.drag(tool, {200, 160}, {200, 80});  // the y handle, one handle length outwards
  EXPECT_NEAR(sc.doc.templates[0].transform.scale.y, 2.0, 1e-9);
  EXPECT_NEAR(sc.doc.templates[0].transform.scale.x, 1.0, 1e-12);
}

TEST(TemplateTool, ScaleHandlesFollowTheRotation) {
  Scene sc;
  sc.doc.templates[0].transform.rotate = {0.0, 0.0, 90.0};
  TemplateTool tool;
  tool.select(0);
  tool.set_mode(TransformMode::Scale);
  const auto hs = tool.handles(sc.doc, sc.front);
  // The local x axis is turned onto +y: its handle points up on screen.
  EXPECT_NEAR(glm::length(hs[0].b_px - glm::dvec2(200, 120)), 0.0, 1e-6);
}

}  // namespace
}  // namespace coif::tools
