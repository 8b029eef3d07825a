#include "coif/tools/view2d.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "coif/sketch/view_frame.h"
#include "tools/tools_fixture.h"

namespace coif::tools {
namespace {

using test::kViewport;

project::Alignment tilted() {
  project::Alignment a;
  a.scale = 0.07;
  a.rotation = 12.0;
  a.translation = {-13.0, 21.0};
  return a;
}

TEST(View2D, RoundTrips) {
  const View2D v{{1.5, 4.0}, 13.0};
  const project::Alignment a = tilted();
  for (glm::dvec2 s : {glm::dvec2(0, 0), glm::dvec2(123.4, 321.0), glm::dvec2(-50, 700)}) {
    EXPECT_NEAR(glm::length(head_to_screen(v, kViewport, screen_to_head(v, kViewport, s)) - s),
                0.0, 1e-9);
    EXPECT_NEAR(
        glm::length(photo_to_screen(v, kViewport, a, screen_to_photo(v, kViewport, a, s)) - s),
        0.0, 1e-9);
  }
  // The centre shows `center`; up on screen is +v.
  EXPECT_NEAR(glm::length(screen_to_head(v, kViewport, 0.5 * kViewport) - v.center), 0.0, 1e-12);
  EXPECT_GT(screen_to_head(v, kViewport, {200, 0}).y, v.center.y);
}

TEST(View2D, FixtureMapsScreenToPhotoIdentically) {
  const glm::dvec2 s(37.0, 281.0);
  EXPECT_NEAR(glm::length(screen_to_photo(test::kView2D, kViewport, test::unit_alignment(), s) - s),
              0.0, 1e-9);
}

TEST(View2D, ZoomAboutTheCursorKeepsItsPhotoPoint) {
  View2D v{{0.0, 5.0}, 10.0};
  const project::Alignment a = tilted();
  const glm::dvec2 cursor(87.0, 311.0);
  const glm::dvec2 photo = screen_to_photo(v, kViewport, a, cursor);
  zoom_about(v, kViewport, cursor, 1.7);
  EXPECT_NEAR(v.pixels_per_cm, 17.0, 1e-12);
  EXPECT_NEAR(glm::length(screen_to_photo(v, kViewport, a, cursor) - photo), 0.0, 1e-9);
  // Zooming out about another point: that point's photo position stays instead.
  const glm::dvec2 other(5.0, 5.0), other_photo = screen_to_photo(v, kViewport, a, other);
  zoom_about(v, kViewport, other, 0.25);
  EXPECT_NEAR(glm::length(screen_to_photo(v, kViewport, a, other) - other_photo), 0.0, 1e-9);
}

TEST(View2D, PanMovesContentWithTheCursor) {
  View2D v;
  const glm::dvec2 head(3.0, 7.0);
  const glm::dvec2 before = head_to_screen(v, kViewport, head);
  pan(v, {12.0, -30.0});
  EXPECT_NEAR(glm::length(head_to_screen(v, kViewport, head) - (before + glm::dvec2(12, -30))),
              0.0, 1e-9);
}

TEST(View2D, FitPhotoAndHeadBox) {
  View2D v;
  const project::Alignment a = tilted();
  const glm::dvec2 size(640, 480);
  fit_photo(v, {300, 500}, a, size);
  for (int i = 0; i < 4; ++i) {
    const glm::dvec2 s =
        photo_to_screen(v, {300, 500}, a, {i & 1 ? size.x : 0.0, i & 2 ? size.y : 0.0});
    EXPECT_GE(s.x, -1e-9);
    EXPECT_LE(s.x, 300 + 1e-9);
    EXPECT_GE(s.y, -1e-9);
    EXPECT_LE(s.y, 500 + 1e-9);
  }
  fit_head_box(v, kViewport, {-10, -5}, {10, 25}, 1.0);
  EXPECT_NEAR(head_to_screen(v, kViewport, {0, 25}).y, 0.0, 1e-9);  // height limits: 30 cm
  EXPECT_NEAR(head_to_screen(v, kViewport, {0, -5}).y, 400.0, 1e-9);
}

TEST(View2D, ScreenProjectionMatchesTheViewFrame) {
  const View2D v{{1.0, 6.0}, 12.0};
  for (auto side : {project::ViewSide::Front, project::ViewSide::Left, project::ViewSide::Back}) {
    project::View view;
    view.side = side;
    const ScreenProjection s = screen_projection(v, kViewport, view);
    const sketch::ViewFrame f = sketch::view_frame(view);
    const glm::dvec2 uv(-3.0, 11.0);
    const glm::dvec3 p = sketch::to_world(f, uv, 4.0);
    const auto px = to_pixel(s, p);
    ASSERT_TRUE(px);
    EXPECT_NEAR(glm::length(glm::dvec2(*px) - head_to_screen(v, kViewport, uv)), 0.0, 1e-9);
    // Nearer the camera = smaller depth.
    EXPECT_LT(to_pixel(s, sketch::to_world(f, uv, 5.0))->z, px->z);
    EXPECT_NEAR(pixels_per_cm(s, p), 12.0, 1e-6);
  }
}

TEST(View2D, ControllerPresets) {
  View2D v;
  View2DController blender;
  EXPECT_FALSE(blender.handle(mouse_press(MouseButton::Left, {10, 10}), v, kViewport));
  EXPECT_TRUE(blender.handle(mouse_press(MouseButton::Middle, {10, 10}), v, kViewport));
  EXPECT_TRUE(blender.handle(mouse_move({30, 10}), v, kViewport));
  EXPECT_TRUE(blender.handle(mouse_release(MouseButton::Middle, {30, 10}), v, kViewport));
  EXPECT_NEAR(v.center.x, -20.0 / v.pixels_per_cm, 1e-12);
  EXPECT_FALSE(blender.handle(mouse_move({50, 10}), v, kViewport));

  View2DController maya(NavigationPreset::Maya);
  View2D w;
  EXPECT_FALSE(maya.handle(mouse_press(MouseButton::Middle, {10, 10}), w, kViewport));
  EXPECT_TRUE(maya.handle(mouse_press(MouseButton::Middle, {10, 10}, kAlt), w, kViewport));
  maya.handle(mouse_move({10, 40}, kAlt), w, kViewport);
  EXPECT_NEAR(w.center.y, 5.0 + 30.0 / w.pixels_per_cm, 1e-12);

  const double z = w.pixels_per_cm;
  EXPECT_TRUE(maya.handle(mouse_wheel(2.0, {100, 100}), w, kViewport));
  EXPECT_NEAR(w.pixels_per_cm, z * 1.44, 1e-9);
  EXPECT_FALSE(maya.handle(mouse_wheel(2.0, {100, 100}, kCtrl), w, kViewport));

  View2DTargets t;
  t.head_lo = glm::dvec2(-10, -5);
  t.head_hi = glm::dvec2(10, 25);
  EXPECT_TRUE(blender.handle(key_press(Key::Home), w, kViewport, t));
  EXPECT_NEAR(w.center.y, 10.0, 1e-12);
}

}  // namespace
}  // namespace coif::tools
