#include "coif/styling/curl.h"

#include <numbers>

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

constexpr double kPi = std::numbers::pi;

// For straight strands hanging along -y from `root`: per curled point, axial x, distance from
// the axis and angle about it (unwrapped).
struct Measured {
  std::vector<double> x, r, angle;
};
Measured measure(const Strands& s, std::size_t i) {
  Measured m;
  const auto pts = s.strand_positions(i);
  const glm::dvec3 root(pts[0]);
  double prev = 0, offset = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const glm::dvec3 d = glm::dvec3(pts[k]) - root;
    m.x.push_back(-d.y);
    m.r.push_back(std::hypot(d.x, d.z));
    double a = std::atan2(d.z, d.x);
    if (k > 1) {
      while (a + offset - prev > kPi) offset -= 2 * kPi;
      while (a + offset - prev < -kPi) offset += 2 * kPi;
    }
    prev = a + offset;
    m.angle.push_back(prev);
  }
  return m;
}

TEST(Curl, ConstantRadiusAndFrequency) {
  const Strands before = test::straight_strands(20, 64, 20.0);
  Strands after = before;
  const Mask mask = test::half_mask(before);
  CurlParams p;
  p.model = CurlModel::Constant;
  p.radius = 0.4;
  p.period = 2.5;
  p.root_blend = 1.0;
  ASSERT_TRUE(curl(after, mask, p));
  test::expect_common(before, after, mask);
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    if (!mask[i]) continue;
    const CurlProfile prof = curl_profile(p, 20.0, i);
    const Measured m = measure(after, i);
    const double w = 2 * kPi / 2.5;
    // Without the blend l_a = L / sqrt(1 + (r w)^2); the blend's shorter first cm is won back.
    EXPECT_GT(prof.axial_length, 20.0 / std::sqrt(1 + 0.16 * w * w));
    EXPECT_NEAR(blended_length(prof, 1.0), 20.0, 1e-5);
    for (std::size_t k = 1; k < m.x.size(); ++k) {
      if (m.x[k] > 1.0) {
        EXPECT_NEAR(m.r[k], 0.4, 1e-4) << k;
      }
      if (m.x[k - 1] > 1.0) {
        EXPECT_NEAR(std::abs(m.angle[k] - m.angle[k - 1]) / (m.x[k] - m.x[k - 1]), w, 1e-3 * w);
      }
    }
    // Length preserved up to the chords' error, (2 pi / 12)^2 / 24 = 1.1% at 12 samples a turn.
    EXPECT_NEAR(polyline_length(after.strand_positions(i)), 20.0, 0.012 * 20.0);
    EXPECT_GE(after.points_in(i), std::size_t(std::ceil(prof.phase(prof.axial_length) / (2 * kPi) * 12)));
  }
}

TEST(Curl, GravityProfileMatchesDerivedFormula) {
  const Strands before = test::straight_strands(6, 16, 25.0);
  Strands after = before;
  CurlParams p;
  p.model = CurlModel::Gravity;
  p.roller_radius = 0.5;
  p.stiffness = 60.0;
  p.min_period = 0.3;
  p.samples_per_turn = 24;
  p.max_points = 4000;
  ASSERT_TRUE(curl(after, select_all(before), p));
  test::expect_common(before, after, select_all(before));
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    const CurlProfile prof = curl_profile(p, 25.0, i);
    const double l = prof.axial_length;
    ASSERT_GT(l, 5.0);
    ASSERT_LT(l, 25.0);
    // The formula: r = sqrt(ri^2 - (l-x) ri / s), w = sqrt(s / ((l-x) ri)).
    for (double x : {2.0, 0.5 * l, l - 1.0}) {
      const double d = l - x;
      EXPECT_NEAR(prof.radius(x), std::sqrt(std::max(0.0, 0.25 - d * 0.5 / 60.0)), 1e-12);
      if (std::sqrt(60.0 / (d * 0.5)) < 2 * kPi / 0.3) {
        EXPECT_NEAR(prof.frequency(x), std::sqrt(60.0 / (d * 0.5)), 1e-9);
      }
    }
    // Stretched near the root, tight near the tip.
    EXPECT_LT(prof.radius(2.0), prof.radius(l - 1.0));
    EXPECT_LT(prof.frequency(2.0), prof.frequency(l - 1.0));
    // Length: the model's curled length, root blend included, equals the strand's.
    EXPECT_NEAR(blended_length(prof, p.root_blend), 25.0, 1e-5);
    const Measured m = measure(after, i);
    double worst_r = 0, worst_w = 0;
    for (std::size_t k = 1; k + 1 < m.x.size(); ++k) {
      if (m.x[k] < 1.0) continue;  // root blend
      worst_r = std::max(worst_r, std::abs(m.r[k] - prof.radius(m.x[k])));
      if (prof.radius(m.x[k]) > 0.05 && prof.radius(m.x[k - 1]) > 0.05) {
        const double dphi = std::abs(m.angle[k] - m.angle[k - 1]);
        const double expected = prof.phase(m.x[k]) - prof.phase(m.x[k - 1]);
        worst_w = std::max(worst_w, std::abs(dphi - expected) / expected);
        // Phase advance per unit length vs w at the midpoint.
        const double xm = 0.5 * (m.x[k] + m.x[k - 1]);
        EXPECT_NEAR(dphi / (m.x[k] - m.x[k - 1]), prof.frequency(xm), 0.02 * prof.frequency(xm)) << "x " << xm;
      }
    }
    EXPECT_LT(worst_r, 2e-4);
    EXPECT_LT(worst_w, 1e-3);
    EXPECT_NEAR(polyline_length(after.strand_positions(i)), 25.0, 0.005 * 25.0);
  }
}

TEST(Curl, RandomModelVariesPerStrandAndIsDeterministic) {
  const Strands s = test::hanging_strands(50, 32);
  CurlParams p;
  p.model = CurlModel::Random;
  Strands a = s, b = s, c = s;
  ASSERT_TRUE(curl(a, select_all(s), p));
  ASSERT_TRUE(curl(b, select_all(s), p));
  EXPECT_TRUE(test::identical(a, b));
  test::expect_common(s, a, select_all(s));
  p.seed = 5;
  ASSERT_TRUE(curl(c, select_all(s), p));
  EXPECT_FALSE(test::identical(a, c));
  double lo = 1e9, hi = 0;
  for (std::size_t i = 0; i < 50; ++i) {
    const CurlProfile prof = curl_profile(p, 20.0, i);
    EXPECT_GE(prof.r0, 0.5 * 0.7 - 1e-12);
    EXPECT_LE(prof.r0, 0.5 * 1.3 + 1e-12);
    lo = std::min(lo, prof.r0);
    hi = std::max(hi, prof.r0);
  }
  EXPECT_GT(hi - lo, 0.1);
}

}  // namespace
}  // namespace coif::styling
