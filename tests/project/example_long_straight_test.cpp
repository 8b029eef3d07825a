// The example project assets/examples/long_straight/long_straight.coif and its photos (made by
// scripts/make-example.sh, strokes by scripts/make-example-strokes.py).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <fstream>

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

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23), or {0, 0}.
std::array<std::uint32_t, 2> png_size(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {};
  if (!in.read(reinterpret_cast<char*>(b), sizeof b)) return {0, 0};
  auto be = [&](int o) {
    return std::uint32_t(b[o]) << 24 | std::uint32_t(b[o + 1]) << 16 | std::uint32_t(b[o + 2]) << 8 |
           std::uint32_t(b[o + 3]);
  };
  return {be(16), be(20)};
}

TEST(ExampleLongStraight, PhotosExistAndTheProjectChecksClean) {
  const auto problems = check_project(example_path());
  for (const Problem& p : problems) ADD_FAILURE() << p.text();
}

TEST(ExampleLongStraight, StrokesLieInThePhotoFrame) {
  const Document d = load_example();
  for (const View& v : d.views) {
    ASSERT_FALSE(v.strokes.empty()) << v.photo;
    const auto [w, h] = png_size(example_path().parent_path() / v.photo);
    ASSERT_GT(w, 0u) << v.photo;
    // The photo shows the head: its frame spans the head's width and height (cm).
    const glm::dvec2 lo = photo_to_head(v.alignment, {0, double(h)});
    const glm::dvec2 hi = photo_to_head(v.alignment, {double(w), 0});
    EXPECT_LT(lo.x, -9.0);
    EXPECT_GT(hi.x, 9.0);
    EXPECT_GT(hi.y, 11.0);
    EXPECT_LT(lo.y, -12.0);
    for (const Stroke& s : v.strokes)
      for (const glm::dvec2& p : s.points) {
        EXPECT_GE(p.x, 0.0);
        EXPECT_LE(p.x, double(w));
        EXPECT_GE(p.y, 0.0);
        EXPECT_LE(p.y, double(h));
      }
    // Landmarks agree with the alignment they document.
    for (const Landmark& l : v.alignment.landmarks) {
      const glm::dvec2 mapped = photo_to_head(v.alignment, l.photo);
      EXPECT_NEAR(mapped.x, l.head.x, 1e-9);
      EXPECT_NEAR(mapped.y, l.head.y, 1e-9);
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
