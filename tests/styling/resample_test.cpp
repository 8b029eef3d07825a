#include "coif/styling/resample.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

// Symmetric Hausdorff distance between two polylines, sampled densely on each.
double hausdorff(std::span<const glm::vec3> a, std::span<const glm::vec3> b) {
  auto dist_to = [](const glm::dvec3& p, std::span<const glm::vec3> l) {
    double best = 1e300;
    for (std::size_t k = 0; k + 1 < l.size(); ++k) {
      const glm::dvec3 u(l[k]), v(l[k + 1]);
      const glm::dvec3 d = v - u;
      const double t = glm::dot(d, d) > 0 ? std::clamp(glm::dot(p - u, d) / glm::dot(d, d), 0.0, 1.0) : 0.0;
      best = std::min(best, glm::length(u + t * d - p));
    }
    return best;
  };
  auto one_way = [&](std::span<const glm::vec3> x, std::span<const glm::vec3> y) {
    double m = 0;
    for (std::size_t k = 0; k + 1 < x.size(); ++k)
      for (int j = 0; j < 8; ++j) m = std::max(m, dist_to(glm::mix(glm::dvec3(x[k]), glm::dvec3(x[k + 1]), j / 8.0), y));
    return std::max(m, dist_to(glm::dvec3(x.back()), y));
  };
  return std::max(one_way(a, b), one_way(b, a));
}

TEST(Resample, KeepsShapeWithinOnePercent) {
  const Strands before = test::hanging_strands(100, 24, 7, true);
  for (int n : {24, 40, 97, 12}) {
    Strands after = before;
    const Mask mask = test::half_mask(before);
    ASSERT_TRUE(resample(after, mask, ResampleParams{n}));
    test::expect_common(before, after, mask);
    for (std::size_t i = 0; i < before.strand_count(); ++i) {
      if (!mask[i]) continue;
      ASSERT_EQ(after.points_in(i), std::size_t(n));
      const double len = polyline_length(before.strand_positions(i));
      const double h = hausdorff(before.strand_positions(i), after.strand_positions(i));
      // >= the old count: < 1% of the length (the stated tolerance); fewer points (chords
      // across the 3 cm bend near the root): < 3%.
      EXPECT_LT(h, (n >= 24 ? 0.01 : 0.03) * len) << "n " << n << " strand " << i;
      EXPECT_EQ(after.strand_positions(i).back(), before.strand_positions(i).back());
      EXPECT_NEAR(after.strand_radius(i).back(), before.strand_radius(i).back(), 1e-7);
    }
  }
}

TEST(Resample, RejectsBadCount) {
  Strands s = test::hanging_strands(3, 4);
  EXPECT_FALSE(resample(s, select_all(s), ResampleParams{1}));
}

}  // namespace
}  // namespace coif::styling
