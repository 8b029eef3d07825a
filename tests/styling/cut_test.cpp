#include "coif/styling/cut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "coif/styling/styling_step.h"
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


// Feather ----------------------------------------------------------------------------------------

// Height of each tip above the plane y = plane_y (a horizontal cut of hanging strands).
std::vector<double> tip_depths(const Strands& s, double plane_y) {
  std::vector<double> d;
  for (std::size_t i = 0; i < s.strand_count(); ++i) d.push_back(double(s.strand_positions(i).back().y) - plane_y);
  return d;
}

TEST(CutFeather, ZeroIsTheExactCutWhateverTheSeed) {
  const Strands before = test::hanging_strands(300, 32, 3, true);
  for (CutMode mode : {CutMode::Length, CutMode::Plane, CutMode::Sphere}) {
    CutParams p;
    p.mode = mode;
    p.length = 18.0;
    p.plane_point = {0, -2, 0};
    p.center = {0, -5, 10};
    p.radius = 6;
    Strands exact = before;
    ASSERT_TRUE(cut(exact, select_all(before), p));
    p.feather = 0.0;
    p.seed = 987654321;
    Strands zero = before;
    ASSERT_TRUE(cut(zero, select_all(before), p));
    EXPECT_TRUE(test::identical(exact, zero)) << int(mode);
    // The exact cut is still where it was: the plane's tips on the plane, lengths at 18 cm.
    for (std::size_t i = 0; i < zero.strand_count(); ++i) {
      if (test::same_strand(before, i, zero, i)) continue;
      const glm::dvec3 tip(zero.strand_positions(i).back());
      if (mode == CutMode::Plane) {
        EXPECT_NEAR(tip.y, -2.0, 1e-4) << i;
      } else if (mode == CutMode::Length) {
        EXPECT_NEAR(polyline_length(zero.strand_positions(i)), 18.0, 1e-3) << i;
      } else {
        EXPECT_NEAR(glm::length(tip - p.center), 6.0, 1e-3) << i;
      }
    }
  }
}

TEST(CutFeather, PlaneEndsSpreadOverTheFeatherOnTheRootSide) {
  const double f = 4.0, plane_y = -20.0;
  const Strands before = test::straight_strands(1000, 61, 30.0);
  CutParams p;
  p.mode = CutMode::Plane;
  p.plane_point = {0, plane_y, 0};
  p.feather = f;
  p.seed = 42;
  Strands after = before;
  const Mask mask = select_all(before);
  ASSERT_TRUE(cut(after, mask, p));
  test::expect_common(before, after, mask);
  const std::vector<double> d = tip_depths(after, plane_y);
  double mean = 0.0, var = 0.0;
  int low = 0, high = 0;
  for (double x : d) {
    // Never beyond the unfeathered cut, never deeper than the feather.
    ASSERT_GE(x, -1e-4);
    ASSERT_LE(x, f + 1e-4);
    mean += x;
    low += x < 0.1 * f;
    high += x > 0.9 * f;
  }
  mean /= double(d.size());
  for (double x : d) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / double(d.size() - 1));
  // Beta(2, 2) * f: mean f/2 (sd of the mean 0.007 f at 1000 strands), sd f/sqrt(20).
  EXPECT_NEAR(mean, 0.5 * f, 0.03 * f);
  EXPECT_NEAR(sd, f / std::sqrt(20.0), 0.02 * f);
  // A fading edge, not a plane of ends: P(x < 0.1 f) = 0.028 (a uniform spread has 0.1).
  EXPECT_LT(low, 60);
  EXPECT_LT(high, 60);
  const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
  EXPECT_LT(*lo, 0.15 * f);
  EXPECT_GT(*hi, 0.85 * f);
}

TEST(CutFeather, CurvedStrandsLoseTheirOwnOffsetOfArcLength) {
  const Strands before = test::hanging_strands(400, 40, 9);
  CutParams p;
  p.mode = CutMode::Plane;
  p.plane_point = {0, -6, 0};
  p.plane_normal = {0.2, 1, 0.1};
  Strands exact = before, feathered = before;
  ASSERT_TRUE(cut(exact, select_all(before), p));
  p.feather = 3.0;
  p.seed = 77;
  ASSERT_TRUE(cut(feathered, select_all(before), p));
  const glm::dvec3 n = glm::normalize(p.plane_normal);
  int cut_count = 0;
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    if (test::same_strand(before, i, exact, i)) {
      // Strands the plane does not reach are not feathered either.
      EXPECT_TRUE(test::same_strand(before, i, feathered, i)) << i;
      continue;
    }
    ++cut_count;
    const double l_exact = polyline_length(exact.strand_positions(i));
    const double l_feather = polyline_length(feathered.strand_positions(i));
    const double u = std::min(feather_offset(3.0, 77, i), 0.5 * l_exact);
    EXPECT_NEAR(l_exact - l_feather, u, 2e-3) << i;
    // Every point on the root's side of the plane (the roots are above it).
    for (const auto& q : feathered.strand_positions(i)) EXPECT_GE(glm::dot(glm::dvec3(q) - p.plane_point, n), -1e-4);
  }
  EXPECT_GT(cut_count, 200);
}

TEST(CutFeather, LengthGivesEachStrandItsOwnLength) {
  const Strands before = test::hanging_strands(400, 40, 5);  // 15..25 cm
  CutParams p;
  p.length = 20.0;
  p.feather = 4.0;
  p.seed = 8;
  Strands after = before;
  ASSERT_TRUE(cut(after, select_all(before), p));
  int shorter_than_length_but_cut = 0;
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    const double l0 = polyline_length(before.strand_positions(i));
    const double mine = 20.0 - feather_offset(4.0, 8, i);
    const double l1 = polyline_length(after.strand_positions(i));
    if (l0 <= mine) {
      EXPECT_TRUE(test::same_strand(before, i, after, i)) << i;
    } else {
      EXPECT_NEAR(l1, mine, 1e-3) << i;
      EXPECT_LE(l1, 20.0 + 1e-4);
      EXPECT_GE(l1, 16.0 - 1e-4);
      shorter_than_length_but_cut += l0 < 20.0;
    }
  }
  EXPECT_GT(shorter_than_length_but_cut, 5);
}

TEST(CutFeather, SphereCutsBeforeTheBall) {
  const Strands before = test::hanging_strands(300, 32);
  CutParams p;
  p.mode = CutMode::Sphere;
  p.center = {0, -5, 10};
  p.radius = 6;
  p.feather = 2.0;
  p.seed = 3;
  Strands after = before;
  ASSERT_TRUE(cut(after, select_all(before), p));
  int spread = 0;
  for (std::size_t i = 0; i < after.strand_count(); ++i) {
    if (test::same_strand(before, i, after, i)) continue;
    const double dist = glm::length(glm::dvec3(after.strand_positions(i).back()) - p.center);
    EXPECT_GE(dist, 6.0 - 1e-4) << i;   // outside the ball
    spread += dist > 6.5;
  }
  EXPECT_GT(spread, 10);
}

TEST(CutFeather, NeverTakesMoreThanHalfOfWhatTheCutKeeps) {
  // Plane 1 cm below the roots, feather 10 cm: every strand keeps at least 0.5 cm.
  const Strands before = test::straight_strands(200, 31, 30.0);
  CutParams p;
  p.mode = CutMode::Plane;
  p.plane_point = {0, -1, 0};
  p.feather = 10.0;
  p.seed = 1;
  Strands after = before;
  ASSERT_TRUE(cut(after, select_all(before), p));
  for (std::size_t i = 0; i < after.strand_count(); ++i) {
    const double l = polyline_length(after.strand_positions(i));
    EXPECT_GE(l, 0.5 - 1e-4) << i;
    EXPECT_LE(l, 1.0 + 1e-4) << i;
  }
}

TEST(CutFeather, DeterministicPerSeed) {
  const Strands s = test::hanging_strands(200, 24);
  CutParams p;
  p.mode = CutMode::Plane;
  p.plane_point = {0, -4, 0};
  p.feather = 2.5;
  p.seed = 1234;
  Strands a = s, b = s, c = s;
  ASSERT_TRUE(cut(a, select_all(s), p));
  ASSERT_TRUE(cut(b, select_all(s), p));
  EXPECT_TRUE(test::identical(a, b));
  p.seed = 1235;
  ASSERT_TRUE(cut(c, select_all(s), p));
  EXPECT_FALSE(test::identical(a, c));
  // The offsets are a function of (seed, strand) alone, in [0, feather].
  for (std::size_t i = 0; i < 1000; ++i) {
    const double u = feather_offset(2.5, 1234, i);
    ASSERT_GE(u, 0.0);
    ASSERT_LE(u, 2.5);
    ASSERT_EQ(u, feather_offset(2.5, 1234, i));
  }
  EXPECT_EQ(feather_offset(0.0, 1234, 5), 0.0);
}

TEST(CutFeather, BadValuesAreRejectedWithTheirPath) {
  const Strands s = test::hanging_strands(20, 8);
  for (double bad : {-0.5, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    CutParams p;
    p.feather = bad;
    Strands c = s;
    auto r = cut(c, select_all(s), p);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find("feather must be a finite number >= 0"), std::string::npos) << r.error().message;
    EXPECT_TRUE(test::identical(c, s));
  }
  project::StylingStep step;
  step.tool = "cut";
  step.params = {{"mode", std::string("plane")}, {"feather", -1.0}};
  auto r = prepare_step(step, 2, 0);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "styling[2].params.feather: expected a number >= 0, found -1");
  step.params = {{"feather", std::string("soft")}};
  r = prepare_step(step, 0, 0);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "styling[0].params.feather: expected a number >= 0, found \"soft\"");
  // A good value reaches the tool with the step's seed.
  step.params = {{"feather", 1.5}};
  r = prepare_step(step, 0, 99);
  ASSERT_TRUE(r);
  const auto& cp = std::get<CutParams>(r->call);
  EXPECT_EQ(cp.feather, 1.5);
  EXPECT_EQ(cp.seed, 99u);
}

}  // namespace
}  // namespace coif::styling
