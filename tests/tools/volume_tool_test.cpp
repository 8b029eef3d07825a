#include "coif/tools/volume_tool.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "coif/tools/orbit_camera.h"
#include "tools/tools_fixture.h"

namespace coif::tools {
namespace {

using MB = MouseButton;
const VolumeBounds kBounds{{-20.0, -30.0, -20.0}, {20.0, 30.0, 25.0}};

ToolResult drag(VolumeTool& t, const ScreenProjection& s, glm::dvec2 a, glm::dvec2 b,
                Modifiers m = {}) {
  t.handle(mouse_press(MB::Left, a, m), s, kBounds);
  t.handle(mouse_move(0.5 * (a + b), m), s, kBounds);
  return t.handle(mouse_release(MB::Left, b, m), s, kBounds);
}

void expect_near(glm::dvec3 a, glm::dvec3 b) { EXPECT_NEAR(glm::length(a - b), 0.0, 1e-6) << a.x << " " << a.y << " " << a.z; }

TEST(VolumeTool, FrontViewBoxIsExtrudedAlongZ) {
  project::Document d = test::two_view_document();
  const ScreenProjection s = screen_projection(test::kView2D, test::kViewport, d.views[0]);
  EXPECT_EQ(view_axis(s), 2);
  VolumeTool t;
  // u = (x - 200) / 10, v = 5 - (y - 200) / 10.
  ToolResult r = drag(t, s, {100, 200}, {300, 100});
  ASSERT_EQ(r.commands.size(), 2u);  // replace: unselect, then add
  test::apply_all(d, r.commands);
  ASSERT_EQ(d.volume.edits.size(), 2u);
  EXPECT_EQ(d.volume.edits[0].op, project::VolumeOp::Unselect);
  const project::VolumeEdit& e = d.volume.edits[1];
  EXPECT_EQ(e.op, project::VolumeOp::SelectBox);
  EXPECT_EQ(e.mode, project::SelectMode::Add);
  expect_near(e.min, {-10.0, 5.0, -20.0});
  expect_near(e.max, {10.0, 15.0, 25.0});
}

TEST(VolumeTool, LeftViewBoxIsExtrudedAlongXAndModifiersPickTheMode) {
  project::Document d = test::two_view_document();
  const ScreenProjection s = screen_projection(test::kView2D, test::kViewport, d.views[1]);
  EXPECT_EQ(view_axis(s), 0);
  VolumeTool t;
  // Left view: image right is -z, so u = -z.
  ToolResult r = drag(t, s, {100, 150}, {250, 600}, kShift);
  ASSERT_EQ(r.commands.size(), 1u);
  test::apply_all(d, r.commands);
  const project::VolumeEdit& e = d.volume.edits.back();
  EXPECT_EQ(e.mode, project::SelectMode::Add);
  expect_near(e.min, {-20.0, -30.0 /* clipped to the bounds */, -5.0});
  expect_near(e.max, {20.0, 10.0, 10.0});
  r = drag(t, s, {100, 150}, {250, 300}, kCtrl);
  ASSERT_EQ(r.commands.size(), 1u);
  EXPECT_EQ(std::get<project::AddVolumeEdit>(r.commands[0]).edit.mode, project::SelectMode::Remove);
}

TEST(VolumeTool, OrbitCameraAxisViewsWorkAndObliqueViewsAreRefused) {
  OrbitCamera cam;
  cam.target = {0.0, 0.0, 0.0};
  cam.projection = render::Projection::Orthographic;
  set_view(cam, StandardView::Top);
  const ScreenProjection top = screen_projection(cam, {800, 600});
  EXPECT_EQ(view_axis(top), 1);
  auto box = screen_rect_to_box(top, {300, 200}, {500, 400}, kBounds);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->first.y, kBounds.lo.y);
  EXPECT_EQ(box->second.y, kBounds.hi.y);
  cam.pitch = 0.0;
  cam.yaw = 30.0;
  const ScreenProjection oblique = screen_projection(cam, {800, 600});
  EXPECT_EQ(view_axis(oblique), -1);
  VolumeTool t;
  ToolResult r = drag(t, oblique, {300, 200}, {500, 400});
  EXPECT_TRUE(r.commands.empty());
  EXPECT_FALSE(t.message().empty());
  cam.projection = render::Projection::Perspective;
  cam.yaw = 0.0;
  EXPECT_EQ(view_axis(screen_projection(cam, {800, 600})), -1);
}

TEST(VolumeTool, SphereDrag) {
  project::Document d = test::two_view_document();
  const ScreenProjection s = screen_projection(test::kView2D, test::kViewport, d.views[0]);
  VolumeTool t;
  t.set_shape(VolumeShape::Sphere);
  ToolResult r = drag(t, s, {200, 200}, {230, 240}, kShift);
  ASSERT_EQ(r.commands.size(), 1u);
  test::apply_all(d, r.commands);
  const project::VolumeEdit& e = d.volume.edits.back();
  EXPECT_EQ(e.op, project::VolumeOp::SelectSphere);
  expect_near(e.center, {0.0, 5.0, 2.5});
  EXPECT_NEAR(e.radius, 5.0, 1e-6);
}

TEST(VolumeTool, KeysAndButtons) {
  project::Document d = test::two_view_document();
  const ScreenProjection s = screen_projection(test::kView2D, test::kViewport, d.views[0]);
  VolumeTool t;
  auto op = [&](const InputEvent& e) {
    ToolResult r = t.handle(e, s, kBounds);
    EXPECT_EQ(r.commands.size(), 1u);
    test::apply_all(d, r.commands);
    return d.volume.edits.back().op;
  };
  using project::VolumeOp;
  EXPECT_EQ(op(key_press(Key::H)), VolumeOp::Hide);
  EXPECT_EQ(op(key_press(Key::H, kAlt)), VolumeOp::UnhideAll);
  EXPECT_EQ(op(key_press(Key::Delete)), VolumeOp::DeleteSelected);
  EXPECT_EQ(op(key_press(Key::X, kShift)), VolumeOp::DeleteUnselected);
  EXPECT_FALSE(t.handle(key_press(Key::K), s, kBounds).consumed);
  test::apply_all(d, {volume_command(VolumeOp::Reset)});
  EXPECT_EQ(d.volume.edits.back().op, VolumeOp::Reset);
}

}  // namespace
}  // namespace coif::tools
