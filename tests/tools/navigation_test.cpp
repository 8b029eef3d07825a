#include "coif/tools/navigation.h"

#include <gtest/gtest.h>

namespace coif::tools {
namespace {

const glm::dvec2 kViewport{800.0, 600.0};
using MB = MouseButton;

TEST(Navigation, PresetTables) {
  using P = NavigationPreset;
  EXPECT_EQ(drag_action(P::Blender, MB::Middle, {}), NavAction::Orbit);
  EXPECT_EQ(drag_action(P::Blender, MB::Middle, kShift), NavAction::Pan);
  EXPECT_EQ(drag_action(P::Blender, MB::Middle, kCtrl), NavAction::Zoom);
  EXPECT_EQ(drag_action(P::Blender, MB::Left, {}), NavAction::None);
  EXPECT_EQ(drag_action(P::Blender, MB::Right, {}), NavAction::None);
  EXPECT_EQ(drag_action(P::Blender, MB::Left, kAlt), NavAction::None);
  EXPECT_EQ(drag_action(P::Maya, MB::Left, kAlt), NavAction::Orbit);
  EXPECT_EQ(drag_action(P::Maya, MB::Middle, kAlt), NavAction::Pan);
  EXPECT_EQ(drag_action(P::Maya, MB::Right, kAlt), NavAction::Zoom);
  EXPECT_EQ(drag_action(P::Maya, MB::Left, {}), NavAction::None);
  EXPECT_EQ(drag_action(P::Maya, MB::Middle, {}), NavAction::None);
  EXPECT_EQ(drag_action(P::Maya, MB::Left, Modifiers{true, false, true}), NavAction::None);
}

TEST(Navigation, BlenderMiddleDragOrbitsAndLeftClicksPassThrough) {
  NavigationController nav;
  OrbitCamera cam;
  const OrbitCamera start = cam;
  EXPECT_FALSE(nav.handle(mouse_press(MB::Left, {100, 100}), cam, kViewport, 0.0));
  EXPECT_FALSE(nav.handle(mouse_move({150, 100}), cam, kViewport, 0.0));
  EXPECT_FALSE(nav.handle(mouse_release(MB::Left, {150, 100}), cam, kViewport, 0.0));
  EXPECT_EQ(cam, start);
  EXPECT_TRUE(nav.handle(mouse_press(MB::Middle, {100, 100}), cam, kViewport, 1.0));
  EXPECT_TRUE(nav.dragging());
  EXPECT_TRUE(nav.handle(mouse_move({110, 100}), cam, kViewport, 1.0));
  EXPECT_NEAR(cam.yaw, -10.0 * nav.options().orbit_degrees_per_px, 1e-12);
  EXPECT_TRUE(nav.handle(mouse_release(MB::Middle, {110, 100}), cam, kViewport, 1.0));
  EXPECT_FALSE(nav.dragging());
  EXPECT_EQ(cam.target, start.target);
}

TEST(Navigation, ShiftMiddlePansAndCtrlMiddleZooms) {
  NavigationController nav;
  OrbitCamera cam;
  nav.handle(mouse_press(MB::Middle, {100, 100}, kShift), cam, kViewport, 0.0);
  nav.handle(mouse_move({120, 100}, kShift), cam, kViewport, 0.0);
  nav.handle(mouse_release(MB::Middle, {120, 100}, kShift), cam, kViewport, 0.0);
  EXPECT_LT(cam.target.x, 0.0);  // scene follows the cursor to the right
  EXPECT_EQ(cam.yaw, 0.0);
  const double d0 = cam.distance;
  nav.handle(mouse_press(MB::Middle, {100, 100}, kCtrl), cam, kViewport, 0.0);
  nav.handle(mouse_move({100, 50}, kCtrl), cam, kViewport, 0.0);  // up = in
  EXPECT_LT(cam.distance, d0);
}

TEST(Navigation, MayaAltButtonsAndPlainClicksPassThrough) {
  NavigationOptions o;
  o.preset = NavigationPreset::Maya;
  NavigationController nav(o);
  OrbitCamera cam;
  EXPECT_FALSE(nav.handle(mouse_press(MB::Middle, {10, 10}), cam, kViewport, 0.0));
  EXPECT_FALSE(nav.handle(mouse_press(MB::Left, {10, 10}), cam, kViewport, 0.0));
  EXPECT_TRUE(nav.handle(mouse_press(MB::Left, {10, 10}, kAlt), cam, kViewport, 0.0));
  nav.handle(mouse_move({10, 30}, kAlt), cam, kViewport, 0.0);
  nav.handle(mouse_release(MB::Left, {10, 30}, kAlt), cam, kViewport, 0.0);
  EXPECT_GT(cam.pitch, 0.0);
  const double d0 = cam.distance;
  EXPECT_TRUE(nav.handle(mouse_press(MB::Right, {10, 10}, kAlt), cam, kViewport, 0.0));
  nav.handle(mouse_move({60, 10}, kAlt), cam, kViewport, 0.0);  // right = in
  nav.handle(mouse_release(MB::Right, {60, 10}, kAlt), cam, kViewport, 0.0);
  EXPECT_LT(cam.distance, d0);
  const glm::dvec3 t0 = cam.target;
  EXPECT_TRUE(nav.handle(mouse_press(MB::Middle, {10, 10}, kAlt), cam, kViewport, 0.0));
  nav.handle(mouse_move({10, 40}, kAlt), cam, kViewport, 0.0);
  EXPECT_NE(cam.target, t0);
}

TEST(Navigation, WheelZoomsUnmodifiedOnly) {
  NavigationController nav;
  OrbitCamera cam;
  const double d0 = cam.distance;
  EXPECT_TRUE(nav.handle(mouse_wheel(1.0, {0, 0}), cam, kViewport, 0.0));
  EXPECT_NEAR(cam.distance, d0 / nav.options().wheel_factor, 1e-9);
  EXPECT_FALSE(nav.handle(mouse_wheel(1.0, {0, 0}, kCtrl), cam, kViewport, 0.0));
}

TEST(Navigation, KeysFrameAndSwitchViews) {
  NavigationController nav;
  OrbitCamera cam;
  FrameTargets t;
  t.scene_lo = glm::dvec3(-10.0);
  t.scene_hi = glm::dvec3(10.0, 30.0, 10.0);
  EXPECT_TRUE(nav.handle(key_press(Key::Home), cam, kViewport, 0.0, t));
  EXPECT_NEAR(cam.target.y, 10.0, 1e-9);
  t.selection_lo = glm::dvec3(1.0);
  t.selection_hi = glm::dvec3(3.0);
  EXPECT_TRUE(nav.handle(key_press(Key::F), cam, kViewport, 0.0, t));
  EXPECT_NEAR(cam.target.x, 2.0, 1e-9);
  const double small = cam.distance;
  nav.handle(key_press(Key::Home), cam, kViewport, 0.0, t);
  EXPECT_GT(cam.distance, small);

  EXPECT_TRUE(nav.handle(key_press(Key::Numpad3), cam, kViewport, 0.0));
  EXPECT_NEAR(cam.yaw, 90.0, 1e-12);  // left view: eye on +x
  EXPECT_EQ(cam.projection, render::Projection::Orthographic);  // auto perspective
  nav.handle(key_press(Key::Numpad3, kCtrl), cam, kViewport, 0.0);
  EXPECT_NEAR(cam.yaw, -90.0, 1e-12);
  nav.handle(key_press(Key::Numpad1, kCtrl), cam, kViewport, 0.0);
  EXPECT_NEAR(std::abs(cam.yaw), 180.0, 1e-12);
  nav.handle(key_press(Key::Numpad7), cam, kViewport, 0.0);
  EXPECT_NEAR(cam.pitch, 90.0, 1e-12);
  nav.handle(key_press(Key::Numpad1), cam, kViewport, 0.0);
  EXPECT_EQ(cam.yaw, 0.0);
  EXPECT_EQ(cam.pitch, 0.0);
  // Orbiting out of an automatic orthographic view returns to perspective.
  nav.handle(mouse_press(MB::Middle, {0, 0}), cam, kViewport, 0.0);
  nav.handle(mouse_move({5, 0}), cam, kViewport, 0.0);
  nav.handle(mouse_release(MB::Middle, {5, 0}), cam, kViewport, 0.0);
  EXPECT_EQ(cam.projection, render::Projection::Perspective);
  nav.handle(key_press(Key::Numpad5), cam, kViewport, 0.0);
  EXPECT_EQ(cam.projection, render::Projection::Orthographic);
  EXPECT_FALSE(nav.handle(key_press(Key::K), cam, kViewport, 0.0));
}

TEST(Navigation, MovingForAWindowAfterEachChange) {
  NavigationController nav;
  OrbitCamera cam;
  EXPECT_FALSE(nav.moving(0.0));
  nav.handle(mouse_wheel(1.0, {0, 0}), cam, kViewport, 10.0);
  EXPECT_TRUE(nav.moving(10.1));
  EXPECT_FALSE(nav.moving(10.2));
  nav.handle(mouse_press(MB::Middle, {0, 0}), cam, kViewport, 11.0);
  EXPECT_FALSE(nav.moving(11.0));  // a press alone changes nothing
  nav.handle(mouse_move({3, 3}), cam, kViewport, 11.05);
  EXPECT_TRUE(nav.moving(11.1));
}

}  // namespace
}  // namespace coif::tools
