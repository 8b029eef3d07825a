#include "coif/sketch/view_frame.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "coif/project/document.h"

namespace coif::sketch {
namespace {

using project::ViewSide;

TEST(ViewFrame, EveryFrameIsOrthonormalAndRightHanded) {
  for (ViewSide side : {ViewSide::Front, ViewSide::Back, ViewSide::Left, ViewSide::Right}) {
    const ViewFrame f = view_frame(side);
    EXPECT_NEAR(glm::length(f.right), 1, 1e-12);
    EXPECT_NEAR(glm::dot(f.right, f.up), 0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(f.right, f.up) - f.toward), 0, 1e-12)
        << project::to_string(side);
  }
  for (double yaw = -180; yaw <= 180; yaw += 15) {
    const ViewFrame f = view_frame(ViewSide::Other, yaw);
    EXPECT_NEAR(glm::length(glm::cross(f.right, f.up) - f.toward), 0, 1e-12) << yaw;
  }
}

// Head-view (u, v) -> photo pixel with a plain alignment: 0.1 cm per pixel, head centre at pixel
// (500, 500). Returns the photo position of a world point seen from `side`.
glm::dvec2 photo_of(const glm::dvec3& p, ViewSide side, double yaw = 0) {
  project::Alignment a;
  a.scale = 0.1;
  a.translation = {-50.0, 50.0};  // pixel (500, 500) -> (0, 0)
  const glm::dvec3 uvd = to_view(view_frame(side, yaw), p);
  return project::head_to_photo(a, {uvd.x, uvd.y});
}

TEST(ViewFrame, KnownPointsProjectToTheExpectedSideOfThePhoto) {
  const glm::dvec3 left_ear{7.5, 0, 0};   // the subject's left
  const glm::dvec3 nose{0, 0, 10.9};
  const glm::dvec3 crown{0, 11, 0};
  // Front: the subject faces the camera, so their left ear is on the photo's right.
  EXPECT_GT(photo_of(left_ear, ViewSide::Front).x, 500);
  EXPECT_NEAR(photo_of(nose, ViewSide::Front).x, 500, 1e-9);
  // Back: the left ear is on the photo's left.
  EXPECT_LT(photo_of(left_ear, ViewSide::Back).x, 500);
  // Left view (camera at +x): the face (+z) points to the photo's left; the ear is at the centre.
  EXPECT_LT(photo_of(nose, ViewSide::Left).x, 500);
  EXPECT_NEAR(photo_of(left_ear, ViewSide::Left).x, 500, 1e-9);
  // Right view (camera at -x): the face points to the photo's right.
  EXPECT_GT(photo_of(nose, ViewSide::Right).x, 500);
  // Rows go down: the crown is above the centre in every view.
  for (ViewSide s : {ViewSide::Front, ViewSide::Back, ViewSide::Left, ViewSide::Right})
    EXPECT_NEAR(photo_of(crown, s).y, 500 - 110, 1e-9);
  // Depth grows toward each camera.
  EXPECT_GT(to_view(view_frame(ViewSide::Front), nose).z, 0);
  EXPECT_LT(to_view(view_frame(ViewSide::Back), nose).z, 0);
  EXPECT_GT(to_view(view_frame(ViewSide::Left), left_ear).z, 0);
  EXPECT_LT(to_view(view_frame(ViewSide::Right), left_ear).z, 0);
}

TEST(ViewFrame, OtherWithYawMatchesTheNamedSides) {
  auto same = [](const ViewFrame& a, const ViewFrame& b) {
    return glm::length(a.right - b.right) + glm::length(a.up - b.up) +
               glm::length(a.toward - b.toward) < 1e-12;
  };
  EXPECT_TRUE(same(view_frame(ViewSide::Other, 0), view_frame(ViewSide::Front)));
  EXPECT_TRUE(same(view_frame(ViewSide::Other, 90), view_frame(ViewSide::Left)));
  EXPECT_TRUE(same(view_frame(ViewSide::Other, 180), view_frame(ViewSide::Back)));
  EXPECT_TRUE(same(view_frame(ViewSide::Other, -90), view_frame(ViewSide::Right)));
}

TEST(ViewFrame, ToWorldAndToViewAreInverse) {
  const ViewFrame f = view_frame(ViewSide::Other, 37);
  const glm::dvec3 p{1.5, -2.0, 3.25};
  const glm::dvec3 uvd = to_view(f, p);
  EXPECT_NEAR(glm::length(to_world(f, {uvd.x, uvd.y}, uvd.z) - p), 0, 1e-12);
}

}  // namespace
}  // namespace coif::sketch
