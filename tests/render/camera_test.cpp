// Camera presets and matrices: where the presets put the eye, which way the image axes point,
// and that the framed bounding box lands inside the image.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/render/camera.h"

namespace coif::render {
namespace {

glm::vec2 to_pixels(const Camera& c, float aspect, glm::vec3 p, float w, float h) {
  const glm::vec4 clip = projection_matrix(c, aspect, 1.0f, 500.0f) * view_matrix(c) * glm::vec4(p, 1);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * w, (ndc.y * 0.5f + 0.5f) * h};
}

TEST(Camera, PresetsLookFromTheDocumentedSides) {
  const glm::vec3 lo{-10, -12, -9}, hi{10, 10, 11};
  const glm::vec3 centre = 0.5f * (lo + hi);
  struct Case {
    ViewPreset preset;
    glm::vec3 side;
  } cases[] = {{ViewPreset::Front, {0, 0, 1}},
               {ViewPreset::Back, {0, 0, -1}},
               {ViewPreset::Left, {1, 0, 0}},
               {ViewPreset::Right, {-1, 0, 0}},
               {ViewPreset::ThreeQuarter, glm::normalize(glm::vec3(1, 0, 1))}};
  for (const Case& c : cases) {
    const Camera cam = frame_bounds(c.preset, lo, hi, 1.0f);
    EXPECT_TRUE(validate(cam)) << to_string(c.preset);
    const glm::vec3 from = glm::normalize(cam.eye - centre);
    EXPECT_GT(glm::dot(from, c.side), 0.999f) << to_string(c.preset);
    EXPECT_LT(glm::length(cam.target - centre), 1e-5f);
    auto parsed = parse_view_preset(to_string(c.preset));
    ASSERT_TRUE(parsed);
    EXPECT_EQ(*parsed, c.preset);
  }
  EXPECT_FALSE(parse_view_preset("top"));
}

TEST(Camera, ImageAxesFollowTheConventions) {
  // Front view: +x (the subject's left) on the image's right, +y up, i.e. toward row 0.
  const Camera front = frame_bounds(ViewPreset::Front, {-10, -10, -10}, {10, 10, 10}, 1.0f);
  const glm::vec2 c = to_pixels(front, 1.0f, {0, 0, 0}, 100, 100);
  EXPECT_NEAR(c.x, 50.0f, 1e-3f);
  EXPECT_NEAR(c.y, 50.0f, 1e-3f);
  EXPECT_GT(to_pixels(front, 1.0f, {5, 0, 0}, 100, 100).x, 55.0f);
  EXPECT_LT(to_pixels(front, 1.0f, {0, 5, 0}, 100, 100).y, 45.0f);
  // Left view (eye on +x): the face (+z) is on the image's left.
  const Camera left = frame_bounds(ViewPreset::Left, {-10, -10, -10}, {10, 10, 10}, 1.0f);
  EXPECT_LT(to_pixels(left, 1.0f, {0, 0, 5}, 100, 100).x, 45.0f);
  // Depth runs 0..1 from near to far.
  const glm::vec4 n = projection_matrix(front, 1.0f, 2.0f, 50.0f) * glm::vec4(0, 0, -2, 1);
  const glm::vec4 f = projection_matrix(front, 1.0f, 2.0f, 50.0f) * glm::vec4(0, 0, -50, 1);
  EXPECT_NEAR(n.z / n.w, 0.0f, 1e-5f);
  EXPECT_NEAR(f.z / f.w, 1.0f, 1e-5f);
}

TEST(Camera, FramedBoxCornersAreInsideTheImageForBothProjectionsAndAspects) {
  const glm::vec3 lo{-10, -14, -9}, hi{10, 9, 11};
  for (Projection proj : {Projection::Perspective, Projection::Orthographic})
    for (float aspect : {1.0f, 16.0f / 9.0f, 0.5f})
      for (ViewPreset v : {ViewPreset::Front, ViewPreset::Left, ViewPreset::ThreeQuarter}) {
        const Camera cam = frame_bounds(v, lo, hi, aspect, proj);
        const float w = 100.0f * aspect, h = 100.0f;
        for (int i = 0; i < 8; ++i) {
          const glm::vec3 p{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
          const glm::vec2 px = to_pixels(cam, aspect, p, w, h);
          EXPECT_GE(px.x, 0.0f);
          EXPECT_LE(px.x, w);
          EXPECT_GE(px.y, 0.0f);
          EXPECT_LE(px.y, h);
        }
      }
}

TEST(Camera, ValidateNamesTheBadField) {
  Camera c;
  c.up = {0, 0, 1};  // parallel to the view direction (eye on +z)
  auto s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("up"), std::string::npos);
  c = Camera{};
  c.fov_y_degrees = 180.0f;
  s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("fov_y_degrees"), std::string::npos);
  c = Camera{};
  c.near_cm = 5.0f;
  c.far_cm = 1.0f;
  EXPECT_FALSE(validate(c));
}

}  // namespace
}  // namespace coif::render
