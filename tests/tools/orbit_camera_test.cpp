#include "coif/tools/orbit_camera.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace coif::tools {
namespace {

const glm::dvec2 kViewport{800.0, 600.0};

TEST(OrbitCamera, FrontViewLooksDownMinusZWithUpY) {
  OrbitCamera c;
  set_view(c, StandardView::Front);
  EXPECT_NEAR(glm::length(toward_eye(c) - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(camera_up(c) - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(camera_right(c) - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
  set_view(c, StandardView::Left);  // eye on +x, the subject's left
  EXPECT_NEAR(glm::length(toward_eye(c) - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
  set_view(c, StandardView::Top);  // image up = the back of the head
  EXPECT_NEAR(glm::length(toward_eye(c) - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(camera_up(c) - glm::dvec3(0, 0, -1)), 0.0, 1e-12);
  EXPECT_TRUE(render::validate(to_render_camera(c)));
}

TEST(OrbitCamera, TargetProjectsToTheCentreAndFrameIsOrthonormal) {
  for (double yaw : {-170.0, -30.0, 0.0, 45.0, 135.0})
    for (double pitch : {-90.0, -40.0, 0.0, 60.0, 90.0}) {
      OrbitCamera c;
      c.yaw = yaw;
      c.pitch = pitch;
      const glm::dvec3 r = camera_right(c), u = camera_up(c), z = toward_eye(c);
      EXPECT_NEAR(glm::dot(r, u), 0.0, 1e-9);
      EXPECT_NEAR(glm::dot(u, z), 0.0, 1e-9);
      EXPECT_NEAR(glm::length(glm::cross(r, u) - z), 0.0, 1e-9);
      const auto p = to_pixel(screen_projection(c, kViewport), c.target);
      ASSERT_TRUE(p);
      EXPECT_NEAR(p->x, 400.0, 1e-3) << yaw << " " << pitch;
      EXPECT_NEAR(p->y, 300.0, 1e-3);
    }
}

TEST(OrbitCamera, ImageUpIsScreenUp) {
  OrbitCamera c;
  const ScreenProjection s = screen_projection(c, kViewport);
  const auto top = to_pixel(s, c.target + glm::dvec3(0, 5, 0));
  const auto right = to_pixel(s, c.target + glm::dvec3(5, 0, 0));
  EXPECT_LT(top->y, 300.0);   // +y up is towards row 0
  EXPECT_GT(right->x, 400.0);  // +x (subject's left) on the viewer's right in the front view
}

TEST(OrbitCamera, OrbitClampsPitchAndTurnsYaw) {
  OrbitCamera c;
  orbit(c, {100.0, 0.0}, 0.5);  // drag right: the eye moves to the left (-x)
  EXPECT_NEAR(c.yaw, -50.0, 1e-12);
  EXPECT_LT(eye_position(c).x, 0.0);
  orbit(c, {0.0, 1000.0}, 0.5);
  EXPECT_EQ(c.pitch, kMaxPitch);
  EXPECT_TRUE(render::validate(to_render_camera(c)));
  orbit(c, {0.0, -5000.0}, 0.5);
  EXPECT_EQ(c.pitch, kMinPitch);
}

TEST(OrbitCamera, PanKeepsThePointUnderTheCursor) {
  for (auto proj : {render::Projection::Perspective, render::Projection::Orthographic}) {
    OrbitCamera c;
    c.yaw = 30.0;
    c.pitch = 20.0;
    c.projection = proj;
    // A point at the target's depth, under some pixel.
    const ScreenProjection s0 = screen_projection(c, kViewport);
    const glm::dvec3 p = c.target + 4.0 * camera_right(c) - 3.0 * camera_up(c);
    const glm::dvec2 before(*to_pixel(s0, p));
    const glm::dvec2 delta(37.0, -21.0);
    pan(c, delta, kViewport.y);
    const glm::dvec2 after(*to_pixel(screen_projection(c, kViewport), p));
    EXPECT_NEAR(after.x, before.x + delta.x, 1e-3);
    EXPECT_NEAR(after.y, before.y + delta.y, 1e-3);
  }
}

TEST(OrbitCamera, DollyIsMultiplicativeAndReversible) {
  OrbitCamera c;
  c.distance = 50.0;
  dolly(c, 2.0, 1.25);
  EXPECT_NEAR(c.distance, 50.0 / 1.5625, 1e-9);
  dolly(c, -2.0, 1.25);
  EXPECT_NEAR(c.distance, 50.0, 1e-9);
  dolly(c, 1e6);
  EXPECT_EQ(c.distance, kMinDistance);
}

TEST(OrbitCamera, FramedBoxCornersProjectInsideTheViewport) {
  const glm::dvec3 lo(-12.0, -4.0, -9.0), hi(10.0, 22.0, 13.0);
  for (auto proj : {render::Projection::Perspective, render::Projection::Orthographic})
    for (double yaw : {0.0, 37.0, 90.0, 200.0})
      for (double pitch : {0.0, 25.0, -60.0, 90.0}) {
        OrbitCamera c;
        c.yaw = yaw;
        c.pitch = pitch;
        c.projection = proj;
        frame(c, lo, hi, kViewport.x / kViewport.y, 1.1);
        const ScreenProjection s = screen_projection(c, kViewport);
        double max_extent = 0.0;  // the box should also fill the view, not just fit
        for (int i = 0; i < 8; ++i) {
          const glm::dvec3 q{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
          const auto px = to_pixel(s, q);
          ASSERT_TRUE(px);
          EXPECT_GE(px->x, 0.0);
          EXPECT_LE(px->x, kViewport.x);
          EXPECT_GE(px->y, 0.0);
          EXPECT_LE(px->y, kViewport.y);
          EXPECT_GE(px->z, 0.0);  // in front of the near plane
          max_extent = std::max({max_extent, std::abs(px->x - 400.0) / 400.0,
                                 std::abs(px->y - 300.0) / 300.0});
        }
        EXPECT_GT(max_extent, 0.6) << yaw << " " << pitch;
      }
}

TEST(OrbitCamera, ToggleKeepsTheSizeAtTheTarget) {
  OrbitCamera c;
  const glm::dvec3 p = c.target + glm::dvec3(5.0, 0.0, 0.0);
  const double persp = to_pixel(screen_projection(c, kViewport), p)->x;
  toggle_projection(c);
  EXPECT_EQ(c.projection, render::Projection::Orthographic);
  EXPECT_NEAR(to_pixel(screen_projection(c, kViewport), p)->x, persp, 1e-3);
}

TEST(OrbitCamera, PixelRayPassesThroughThePointShownThere) {
  for (auto proj : {render::Projection::Perspective, render::Projection::Orthographic}) {
    OrbitCamera c;
    c.yaw = -65.0;
    c.pitch = 15.0;
    c.projection = proj;
    const glm::dvec3 p(3.0, 9.0, -2.0);
    const glm::dvec2 px(*to_pixel(screen_projection(c, kViewport), p));
    const Ray r = pixel_ray(c, px, kViewport);
    const glm::dvec3 w = p - r.origin;
    EXPECT_NEAR(glm::length(w - glm::dot(w, r.direction) * r.direction), 0.0, 1e-3);
    EXPECT_GT(glm::dot(w, r.direction), 0.0);
  }
}

}  // namespace
}  // namespace coif::tools
