#include "coif/styling/cut.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

TEST(Cut, LengthKeepsPrefixRootAndTaper) {
  const Strands before = test::hanging_strands(200, 32, 7, true);
  Strands after = before;
  const Mask mask = test::half_mask(before);
  CutParams p;
  p.length = 18.0;
  ASSERT_TRUE(cut(after, mask, p));
  test::expect_common(before, after, mask);
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    if (!mask[i]) continue;
    const double l0 = polyline_length(before.strand_positions(i));
    const double l1 = polyline_length(after.strand_positions(i));
    EXPECT_NEAR(l1, std::min(l0, 18.0), 1e-4 * l0) << i;
    if (l0 <= 18.0) {
      EXPECT_TRUE(test::same_strand(before, i, after, i));
      continue;
    }
    // Kept points are the old ones; tip radius is the old tip radius, root radius kept.
    const auto a = std::as_const(after).strand_positions(i);
    const auto b = before.strand_positions(i);
    for (std::size_t k = 0; k + 1 < a.size(); ++k) EXPECT_EQ(a[k], b[k]);
    EXPECT_NEAR(after.strand_radius(i).back(), before.strand_radius(i).back(), 1e-6);
    EXPECT_EQ(after.strand_radius(i).front(), before.strand_radius(i).front());
  }
}

TEST(Cut, PlaneKeepsRootSide) {
  const Strands before = test::hanging_strands(200, 32);
  Strands after = before;
  const Mask mask = select_all(before);
  CutParams p;
  p.mode = CutMode::Plane;
  p.plane_point = {0, -2, 0};
  p.plane_normal = {0, 1, 0};
  ASSERT_TRUE(cut(after, mask, p));
  test::expect_common(before, after, mask);
  int cut_count = 0;
  for (std::size_t i = 0; i < after.strand_count(); ++i) {
    for (const auto& q : after.strand_positions(i)) EXPECT_GE(q.y, -2.0f - 1e-4f);
    cut_count += after.points_in(i) < before.points_in(i);
  }
  EXPECT_GT(cut_count, 100);
}

TEST(Cut, SphereBrushCutsAtEntry) {
  const Strands before = test::hanging_strands(300, 32);
  Strands after = before;
  const Mask mask = select_all(before);
  CutParams p;
  p.mode = CutMode::Sphere;
  p.center = {0, -5, 10};
  p.radius = 6;
  ASSERT_TRUE(cut(after, mask, p));
  test::expect_common(before, after, mask);
  int changed = 0;
  for (std::size_t i = 0; i < after.strand_count(); ++i) {
    const auto pts = after.strand_positions(i);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) EXPECT_GT(glm::length(glm::dvec3(pts[k]) - p.center), 6.0 - 1e-4);
    if (!test::same_strand(before, i, after, i)) {
      ++changed;
      EXPECT_NEAR(glm::length(glm::dvec3(pts.back()) - p.center), 6.0, 1e-3);
    }
  }
  EXPECT_GT(changed, 10);
}

TEST(Cut, DeterministicAndRejectsBadParams) {
  const Strands s = test::hanging_strands(100, 16);
  Strands a = s, b = s;
  CutParams p;
  p.length = 10;
  ASSERT_TRUE(cut(a, select_all(s), p));
  ASSERT_TRUE(cut(b, select_all(s), p));
  EXPECT_TRUE(test::identical(a, b));
  p.length = -1;
  Strands c = s;
  auto r = cut(c, select_all(s), p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("length"), std::string::npos);
  EXPECT_TRUE(test::identical(c, s));
}

}  // namespace
}  // namespace coif::styling
