#include "coif/styling/wisps.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

TEST(Wisps, TipSpreadFallsByOneMinusStrength) {
  const Strands before = test::hanging_strands(600, 32);
  Strands after = before;
  const Mask mask = test::half_mask(before);
  WispParams p;
  p.k = 20;
  p.strength = 0.6;
  p.exponent = 1.5;
  auto r = make_wisps(after, mask, p);
  ASSERT_TRUE(r) << r.error().message;
  test::expect_common(before, after, mask);
  EXPECT_EQ(r->k, 20);
  // Per cluster: the central fibre's tip is the mean of the tips; each member's tip distance
  // to it shrinks by exactly (1 - strength).
  std::vector<glm::dvec3> centre(20, glm::dvec3(0.0));
  std::vector<int> count(20, 0);
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    if (!mask[i]) {
      EXPECT_EQ(r->label[i], -1);
      continue;
    }
    ASSERT_GE(r->label[i], 0);
    centre[std::size_t(r->label[i])] += glm::dvec3(before.strand_positions(i).back());
    count[std::size_t(r->label[i])]++;
  }
  double spread_before = 0, spread_after = 0;
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    if (!mask[i]) continue;
    const int l = r->label[i];
    const glm::dvec3 c = centre[std::size_t(l)] / double(count[std::size_t(l)]);
    const double d0 = glm::length(glm::dvec3(before.strand_positions(i).back()) - c);
    const double d1 = glm::length(glm::dvec3(after.strand_positions(i).back()) - c);
    EXPECT_NEAR(d1, (1.0 - p.strength) * d0, 1e-4 * (1.0 + d0));
    spread_before += d0;
    spread_after += d1;
  }
  EXPECT_GT(spread_before, 0.0);
  EXPECT_NEAR(spread_after / spread_before, 1.0 - p.strength, 1e-4);
}

TEST(Wisps, PullGrowsFromRootToTip) {
  const Strands before = test::hanging_strands(300, 32);
  Strands after = before;
  WispParams p;
  p.k = 10;
  p.strength = 0.8;
  ASSERT_TRUE(make_wisps(after, select_all(before), p));
  // Displacement grows along the strand on average (s(t) = strength * t).
  double early = 0, late = 0;
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    early += glm::length(glm::dvec3(after.strand_positions(i)[4]) - glm::dvec3(before.strand_positions(i)[4]));
    late += glm::length(glm::dvec3(after.strand_positions(i)[28]) - glm::dvec3(before.strand_positions(i)[28]));
  }
  EXPECT_GT(late, 3.0 * early);
}

TEST(Wisps, DeterministicForSeed) {
  const Strands s = test::hanging_strands(400, 16);
  WispParams p;
  p.k = 25;
  Strands a = s, b = s, c = s;
  auto ra = make_wisps(a, select_all(s), p);
  auto rb = make_wisps(b, select_all(s), p);
  ASSERT_TRUE(ra && rb);
  EXPECT_EQ(ra->label, rb->label);
  EXPECT_TRUE(test::identical(a, b));
  p.seed = 99;
  auto rc = make_wisps(c, select_all(s), p);
  ASSERT_TRUE(rc);
  EXPECT_NE(ra->label, rc->label);
  p.k = 0;
  EXPECT_FALSE(make_wisps(c, select_all(s), p));
}

}  // namespace
}  // namespace coif::styling
