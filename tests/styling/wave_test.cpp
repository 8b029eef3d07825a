#include "coif/styling/wave.h"

#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "coif/styling/strand_ops.h"
#include "fixtures.h"

namespace coif::styling {
namespace {

constexpr double kPi = std::numbers::pi;

// Strands hanging straight down (-y) from roots on an arc of radius 8 cm about the y axis (the
// back of a head seen from above), 0.3 cm apart, root heights rising and falling along the arc
// so strands in step by height are not in step by arc length.
Strands arc_strands(int count, double length) {
  Strands s;
  for (int i = 0; i < count; ++i) {
    const double a = -1.2 + 2.4 * i / (count - 1);
    const glm::dvec3 root(8.0 * std::sin(a), 2.0 * std::sin(3.0 * a), -8.0 * std::cos(a));
    std::vector<glm::vec3> pts;
    std::vector<float> rad;
    for (int k = 0; k < 64; ++k) {
      pts.emplace_back(root + glm::dvec3(0.0, -length * k / 63.0, 0.0));
      rad.push_back(float(0.006 - 0.004 * k / 63.0));
    }
    s.add_strand(pts, rad);
  }
  return s;
}

// The wave of a strand measured against its straight original: the signed horizontal offset
// across the sheet at each point, demodulated at the wave's frequency in world height, so the
// phase is that of sin(-2 pi y / P + phase) and |.| its amplitude. Points within `skip` cm of
// the root are left out (the root blend).
std::complex<double> demodulate(const Strands& before, const Strands& after, std::size_t i, double period,
                                double skip) {
  const glm::dvec3 root(before.strand_positions(i)[0]);
  // Across the sheet as the tool defines it: away from the mean root of the strands.
  glm::dvec3 centre(0.0);
  for (std::size_t j = 0; j < before.strand_count(); ++j) centre += glm::dvec3(before.strand_positions(j)[0]);
  centre /= double(before.strand_count());
  const glm::dvec3 out = glm::normalize(glm::dvec3(root.x - centre.x, 0.0, root.z - centre.z));
  const glm::dvec3 side = glm::cross(glm::dvec3(0, -1, 0), out);
  std::complex<double> c = 0.0;
  double count = 0.0;
  for (const glm::vec3& p : after.strand_positions(i)) {
    const glm::dvec3 d = glm::dvec3(p) - root;
    if (-d.y < skip) continue;
    const double o = glm::dot(d, side);
    const double ph = -2.0 * kPi * p.y / period;
    // o = A sin(ph + phi) = A (sin ph cos phi + cos ph sin phi)
    c += o * std::complex<double>(std::sin(ph), std::cos(ph));
    count += 1.0;
  }
  return c * (2.0 / count);
}

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

double mean_neighbour_phase_gap(const Strands& before, const Strands& after, double period) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < before.strand_count(); ++i)
    sum += std::abs(wrap(std::arg(demodulate(before, after, i, period, 2.0)) -
                         std::arg(demodulate(before, after, i + 1, period, 2.0))));
  return sum / double(before.strand_count() - 1);
}

TEST(Wave, NeighboursAreInStepAndCrestsLineUpByHeight) {
  const Strands before = arc_strands(40, 20.0);
  Strands after = before;
  const Mask all(before.strand_count(), true);
  WaveParams p;
  p.period = 4.0;
  p.amplitude = 0.5;
  p.spread = 0.0;
  ASSERT_TRUE(wave(after, all, p));
  test::expect_common(before, after, all);
  const double phase0 = std::arg(demodulate(before, after, 0, p.period, 2.0));
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    const auto c = demodulate(before, after, i, p.period, 2.0);
    // Roots differ in height by up to 4 cm (a whole period), yet the crests share heights.
    EXPECT_LT(std::abs(wrap(std::arg(c) - phase0)), 0.1) << "strand " << i;
    // The wave is there at its amplitude (demodulation over whole and part periods: 15%).
    EXPECT_NEAR(std::abs(c), p.amplitude, 0.15 * p.amplitude) << "strand " << i;
    // The hair keeps its length and hangs shorter.
    const double len = polyline_length(after.strand_positions(i));
    EXPECT_NEAR(len, 20.0, 0.2) << "strand " << i;
    EXPECT_GT(after.strand_positions(i).back().y, before.strand_positions(i).back().y + 1.0);
  }
  EXPECT_LT(mean_neighbour_phase_gap(before, after, p.period), 0.05);
}

TEST(Wave, SpreadWidensTheNeighboursPhaseGap) {
  const Strands before = arc_strands(60, 20.0);
  const Mask all(before.strand_count(), true);
  std::vector<double> gaps;
  for (double spread : {0.0, 0.1, 0.4, 1.0}) {
    Strands after = before;
    WaveParams p;
    p.spread = spread;
    p.seed = 7;
    ASSERT_TRUE(wave(after, all, p));
    gaps.push_back(mean_neighbour_phase_gap(before, after, p.period));
  }
  for (std::size_t k = 1; k < gaps.size(); ++k) EXPECT_GT(gaps[k], gaps[k - 1]) << "spread step " << k;
  // Spread 1: independent uniform phases, whose mean wrapped gap is pi / 2.
  EXPECT_GT(gaps.back(), 1.0);
  // Spread 0.1 (a tenth of a wave): the gap stays a small fraction of a wave.
  EXPECT_LT(gaps[1], 0.1 * 2.0 * kPi);
}

TEST(Wave, WithoutBandAxisStrandsAreInStepByArcLength) {
  const Strands before = arc_strands(40, 20.0);
  Strands after = before;
  const Mask all(before.strand_count(), true);
  WaveParams p;
  p.band_axis = glm::dvec3(0.0);
  ASSERT_TRUE(wave(after, all, p));
  // In step from the root: the phase by height moves with the root's height, 2 pi dy / P.
  for (std::size_t i = 1; i < before.strand_count(); ++i) {
    const double dy = double(before.strand_positions(i)[0].y) - double(before.strand_positions(0)[0].y);
    const double expected = 2.0 * kPi * dy / p.period;
    const double got = std::arg(demodulate(before, after, i, p.period, 2.0)) -
                       std::arg(demodulate(before, after, 0, p.period, 2.0));
    EXPECT_LT(std::abs(wrap(got - expected)), 0.1) << "strand " << i;
  }
}

TEST(Wave, SeededAndOnlySelectedStrands) {
  const Strands before = arc_strands(30, 15.0);
  const Mask half = test::half_mask(before);
  WaveParams p;
  p.spread = 0.5;
  p.seed = 3;
  Strands a = before, b = before, c = before;
  ASSERT_TRUE(wave(a, half, p));
  ASSERT_TRUE(wave(b, half, p));
  p.seed = 4;
  ASSERT_TRUE(wave(c, half, p));
  test::expect_common(before, a, half);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_NE(a.positions, c.positions);
  EXPECT_NE(wave_phase(p, glm::dvec3(0.0), 0), wave_phase(p, glm::dvec3(0.0), 2));
}

TEST(Wave, BadParametersAreRefusedByName) {
  WaveParams p;
  p.period = 0.0;
  auto s = check(p);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("period"), std::string::npos);
  p = WaveParams{};
  p.spread = 1.5;
  s = check(p);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("spread"), std::string::npos);
  p = WaveParams{};
  p.amplitude = 10.0;
  s = check(p);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("amplitude"), std::string::npos);
}

}  // namespace
}  // namespace coif::styling
