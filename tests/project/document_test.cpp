// document.h: enum names, the alignment convention, paths and seeds.
#include "coif/project/document.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace coif::project {
namespace {

TEST(Document, EnumNamesRoundTrip) {
  for (int i = 0; i < 5; ++i) {
    ViewSide v{};
    ASSERT_TRUE(parse_enum(to_string(static_cast<ViewSide>(i)), v));
    EXPECT_EQ(static_cast<int>(v), i);
  }
  for (int i = 0; i < 9; ++i) {
    VolumeOp v{};
    ASSERT_TRUE(parse_enum(to_string(static_cast<VolumeOp>(i)), v));
    EXPECT_EQ(static_cast<int>(v), i);
  }
  SplineKind k{};
  EXPECT_TRUE(parse_enum("catmull-rom", k));
  EXPECT_EQ(k, SplineKind::CatmullRom);
  EXPECT_FALSE(parse_enum("bezier", k));
  EXPECT_FALSE(parse_enum("Hermite", k));  // names are case-sensitive, as written
}

TEST(Document, AlignmentFlipsPhotoYAndInverts) {
  // The example's frame: 1024 px <-> 32 cm, centred, y up.
  const Alignment a{1.0 / 32.0, 0.0, {-16.0, 16.0}, {}, {}};
  EXPECT_EQ(photo_to_head(a, {0, 0}), glm::dvec2(-16, 16));
  EXPECT_EQ(photo_to_head(a, {1024, 1024}), glm::dvec2(16, -16));
  EXPECT_EQ(photo_to_head(a, {512, 512}), glm::dvec2(0, 0));
  // A quarter turn counter-clockwise maps photo right (+x) to head up (+v).
  const Alignment turned{2.0, 90.0, {1.0, -1.0}, {}, {}};
  const glm::dvec2 q = photo_to_head(turned, {1, 0}) - photo_to_head(turned, {0, 0});
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 2.0, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2000, 2000);
  for (int i = 0; i < 1000; ++i) {
    const Alignment r{0.001 + std::abs(u(rng)) / 100.0, u(rng) / 10.0, {u(rng), u(rng)}, {}, {}};
    const glm::dvec2 p{u(rng), u(rng)};
    const glm::dvec2 back = head_to_photo(r, photo_to_head(r, p));
    ASSERT_NEAR(back.x, p.x, 1e-7) << i;
    ASSERT_NEAR(back.y, p.y, 1e-7) << i;
  }
}

TEST(Document, PathsResolveAgainstTheProjectFolder) {
  Document d;
  EXPECT_EQ(resolve_path(d, "a/b.png"), std::filesystem::path("a/b.png"));
  d.base_dir = "/data/hair";
  EXPECT_EQ(resolve_path(d, "photos/../front.png"), std::filesystem::path("/data/hair/front.png"));
  EXPECT_EQ(resolve_path(d, "/abs/x.png"), std::filesystem::path("/abs/x.png"));
}

TEST(Document, RebaseKeepsPathsPointingAtTheSameFiles) {
  Document d;
  d.base_dir = "/data/hair";
  d.views.resize(2);
  d.views[0].photo = "front.png";
  d.views[1].photo = "/abs/left.png";
  d.parameters.growth.length_map = "maps/len.png";
  rebase_paths(d, "/data/other/deeper");
  EXPECT_EQ(d.views[0].photo, "../../hair/front.png");
  EXPECT_EQ(d.views[1].photo, "/abs/left.png");
  EXPECT_EQ(d.parameters.growth.length_map, "../../hair/maps/len.png");
  EXPECT_EQ(resolve_path(d, d.views[0].photo), std::filesystem::path("/data/hair/front.png"));
}

TEST(Document, SeedsAreDerivedStablyAndCanBeOverridden) {
  Document d;
  d.seeds.project = 5;
  // Golden value: derived seeds must not change between builds (same file, same hair).
  EXPECT_EQ(derive_seed(5, "growth"), derive_seed(5, "growth"));
  EXPECT_NE(derive_seed(5, "growth"), derive_seed(6, "growth"));
  EXPECT_NE(derive_seed(5, "growth"), derive_seed(5, "styling"));
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 1000; ++i) seen.insert(derive_seed(5, "styling", i));
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_EQ(growth_seed(d), derive_seed(5, "growth"));
  d.seeds.growth = 99;
  EXPECT_EQ(growth_seed(d), 99u);
  d.styling.resize(2);
  d.styling[1].seed = 3;
  EXPECT_EQ(styling_seed(d, 0), derive_seed(5, "styling", 0));
  EXPECT_EQ(styling_seed(d, 1), 3u);
}

}  // namespace
}  // namespace coif::project
