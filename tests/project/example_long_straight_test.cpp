// The example project assets/examples/long_straight/long_straight.coif. Its photos are made by
// another tool, so these tests load it without the photo check (ExampleLongStraight.*).
#include <gtest/gtest.h>

#include "coif/project/project_io.h"
#include "test_util.h"

namespace coif::project {
namespace {

std::filesystem::path example_path() {
  return std::filesystem::path(COIF_SOURCE_DIR) / "assets" / "examples" / "long_straight" /
         "long_straight.coif";
}

Document load_example() {
  LoadOptions o;
  o.check_files = false;
  auto d = load_project(example_path(), o);
  EXPECT_TRUE(d) << d.error().message;
  return d ? std::move(*d) : Document{};
}

TEST(ExampleLongStraight, LoadsAndValidates) {
  const Document d = load_example();
  ASSERT_EQ(d.views.size(), 3u);
  EXPECT_EQ(d.views[0].side, ViewSide::Front);
  EXPECT_EQ(d.views[1].side, ViewSide::Left);
  EXPECT_EQ(d.views[2].side, ViewSide::Back);
  EXPECT_EQ(d.views[0].photo, "front.png");
  EXPECT_EQ(d.views[1].photo, "left.png");
  EXPECT_EQ(d.views[2].photo, "back.png");
  EXPECT_EQ(d.head.kind, HeadKind::Canonical);
  EXPECT_GE(d.parameters.growth.strand_count, 25000);
  EXPECT_LE(d.parameters.growth.strand_count, 35000);
  EXPECT_NEAR(d.parameters.growth.length, 35.0, 5.0);
  EXPECT_FALSE(d.surfaces.empty());
  EXPECT_TRUE(validate(d));
}

TEST(ExampleLongStraight, StrokesLieInThePhotoFrame) {
  const Document d = load_example();
  for (const View& v : d.views) {
    ASSERT_FALSE(v.strokes.empty()) << v.photo;
    // 0..1024 px maps to about -16..16 cm.
    const glm::dvec2 lo = photo_to_head(v.alignment, {0, 1024});
    const glm::dvec2 hi = photo_to_head(v.alignment, {1024, 0});
    EXPECT_NEAR(lo.x, -16.0, 1.0);
    EXPECT_NEAR(hi.y, 16.0, 1.0);
    for (const Stroke& s : v.strokes)
      for (const glm::dvec2& p : s.points) {
        EXPECT_GE(p.x, 0.0);
        EXPECT_LE(p.x, 1024.0);
        EXPECT_GE(p.y, 0.0);
        EXPECT_LE(p.y, 1024.0);
      }
    // Landmarks agree with the alignment they document.
    for (const Landmark& l : v.alignment.landmarks) {
      const glm::dvec2 h = photo_to_head(v.alignment, l.photo);
      EXPECT_NEAR(h.x, l.head.x, 1e-9);
      EXPECT_NEAR(h.y, l.head.y, 1e-9);
    }
  }
}

TEST(ExampleLongStraight, RoundTripsByteIdentically) {
  const Document d = load_example();
  const std::string once = to_json(d);
  auto again = parse_project(once);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_TRUE(*again == d);
  EXPECT_EQ(to_json(*again), once);
}

TEST(ExampleLongStraight, CheckFindsNothingButMissingPhotos) {
  for (const Problem& p : check_project(example_path())) {
    EXPECT_EQ(p.kind, ErrorKind::NotFound) << p.text();
    EXPECT_NE(p.path.find(".photo"), std::string::npos) << p.text();
  }
}

}  // namespace
}  // namespace coif::project
