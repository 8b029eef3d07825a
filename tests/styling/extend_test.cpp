#include "coif/styling/extend.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

TEST(Extend, AddsLengthAlongTipTangent) {
  const Strands before = test::hanging_strands(200, 32, 7, true);
  Strands after = before;
  const Mask mask = test::half_mask(before);
  ExtendParams p;
  p.length = 3.0;
  ASSERT_TRUE(extend(after, mask, p, ToolContext{}));
  test::expect_common(before, after, mask);
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    if (!mask[i]) continue;
    const double l0 = polyline_length(before.strand_positions(i));
    EXPECT_NEAR(polyline_length(after.strand_positions(i)), l0 + 3.0, 1e-4 * l0);
    const auto a = std::as_const(after).strand_positions(i);
    const auto b = before.strand_positions(i);
    for (std::size_t k = 0; k < b.size(); ++k) EXPECT_EQ(a[k], b[k]);
    // Straight continuation of the tip tangent.
    const glm::dvec3 t0 = glm::normalize(glm::dvec3(b[b.size() - 1]) - glm::dvec3(b[b.size() - 2]));
    const glm::dvec3 t1 = glm::normalize(glm::dvec3(a.back()) - glm::dvec3(b.back()));
    EXPECT_GT(glm::dot(t0, t1), 1.0 - 1e-6);
    EXPECT_NEAR(after.strand_radius(i).back(), before.strand_radius(i).back(), 1e-6);
    EXPECT_EQ(after.strand_radius(i).front(), before.strand_radius(i).front());
  }
}

TEST(Extend, FollowsFieldAndStaysOutsideHead) {
  const head::HeadModel& h = test::canonical_head();
  const Strands before = test::head_strands(300, 16, 4.0);
  Strands after = before;
  const Mask mask = select_all(before);
  ExtendParams p;
  p.length = 15.0;
  ToolContext ctx{&h, &test::head_field()};
  ASSERT_TRUE(extend(after, mask, p, ctx));
  test::expect_common(before, after, mask);
  for (std::size_t i = 0; i < after.strand_count(); ++i) {
    const auto a = after.strand_positions(i);
    for (std::size_t k = before.points_in(i); k < a.size(); ++k)
      EXPECT_FALSE(h.inside(glm::dvec3(a[k]))) << "strand " << i << " point " << k;
  }
  Strands again = before;
  ASSERT_TRUE(extend(again, mask, p, ctx));
  EXPECT_TRUE(test::identical(after, again));
}

}  // namespace
}  // namespace coif::styling
