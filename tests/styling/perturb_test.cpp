#include "coif/styling/perturb.h"

#include "coif/styling/head_occupancy.h"

#include <numbers>

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

void expect_segments_kept(const Strands& a, const Strands& b) {
  for (std::size_t i = 0; i < a.strand_count(); ++i) {
    const auto p = a.strand_positions(i), q = b.strand_positions(i);
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      const double l0 = glm::length(glm::dvec3(p[k + 1]) - glm::dvec3(p[k]));
      const double l1 = glm::length(glm::dvec3(q[k + 1]) - glm::dvec3(q[k]));
      ASSERT_NEAR(l1, l0, 1e-4 * l0 + 1e-6) << "strand " << i << " segment " << k;
    }
  }
}

TEST(Perturb, WindBendsKeepsSegmentsAndSelection) {
  const Strands before = test::hanging_strands(300, 32);
  Strands after = before;
  const Mask mask = test::half_mask(before);
  PerturbParams p;
  p.wind = {0.0, 0.0, 2.0};
  p.stiffness = 2000;
  auto r = perturb(after, mask, p, ToolContext{});
  ASSERT_TRUE(r);
  test::expect_common(before, after, mask);
  expect_segments_kept(before, after);
  // The tips move downwind.
  for (std::size_t i = 0; i < before.strand_count(); ++i)
    if (mask[i]) {
      EXPECT_GT(after.strand_positions(i).back().z, before.strand_positions(i).back().z + 0.1f);
    }
}

TEST(Perturb, ZeroForceChangesNothing) {
  const Strands before = test::hanging_strands(100, 32);
  Strands after = before;
  PerturbParams p;
  p.wind = {0, 0, 0};
  ASSERT_TRUE(perturb(after, select_all(before), p, ToolContext{}));
  EXPECT_TRUE(test::identical(before, after));
  p.kind = ForceKind::Noise;
  p.amplitude = 0;
  ASSERT_TRUE(perturb(after, select_all(before), p, ToolContext{}));
  EXPECT_TRUE(test::identical(before, after));
}

// Euler-Bernoulli cantilever under a small uniform load q perpendicular to it: tip rotation
// q L^3 / (6 EI).
TEST(Perturb, SmallLoadMatchesCantileverTipAngle) {
  Strands s;
  const int n = 201;
  const double L = 20.0;
  std::vector<glm::vec3> pts;
  for (int k = 0; k < n; ++k) pts.push_back(glm::vec3(float(L * k / (n - 1)), 0.0f, 0.0f));
  s.add_strand(pts, std::vector<float>(std::size_t(n), 0.005f));
  PerturbParams p;
  p.wind = {0.0, -1e-3, 0.0};
  p.stiffness = 100.0;
  ASSERT_TRUE(perturb(s, select_all(s), p, ToolContext{}));
  const auto q = s.strand_positions(0);
  const glm::dvec3 tip = glm::dvec3(q[n - 1]) - glm::dvec3(q[n - 2]);
  const double angle = std::atan2(-tip.y, tip.x);
  const double expected = 1e-3 * L * L * L / (6.0 * 100.0);
  EXPECT_NEAR(angle, expected, 0.03 * expected);
}

TEST(Perturb, NoiseIsSmoothDeterministicAndSeeded) {
  const Strands s = test::hanging_strands(200, 32);
  PerturbParams p;
  p.kind = ForceKind::Noise;
  p.amplitude = 3.0;
  p.stiffness = 1000;
  Strands a = s, b = s, c = s;
  ASSERT_TRUE(perturb(a, select_all(s), p, ToolContext{}));
  ASSERT_TRUE(perturb(b, select_all(s), p, ToolContext{}));
  EXPECT_TRUE(test::identical(a, b));
  expect_segments_kept(s, a);
  test::expect_common(s, a, select_all(s));
  p.seed = 2;
  ASSERT_TRUE(perturb(c, select_all(s), p, ToolContext{}));
  EXPECT_FALSE(test::identical(a, c));
  // Smooth: nearby points feel nearly the same force.
  p.seed = 1;
  const glm::dvec3 f0 = force_at(p, {1, 2, 3}), f1 = force_at(p, {1.01, 2, 3});
  EXPECT_LT(glm::length(f1 - f0), 0.05 * p.amplitude);
}

TEST(Perturb, NoPointEntersTheHead) {
  const head::HeadModel& h = test::canonical_head();
  const Strands before = test::head_strands(400, 32, 20.0);
  std::vector<std::uint8_t> was_inside(before.point_count());
  for (std::size_t k = 0; k < before.point_count(); ++k) was_inside[k] = h.inside(glm::dvec3(before.positions[k]));
  for (const glm::dvec3 wind : {glm::dvec3(0, 0, -3), glm::dvec3(3, 0, 0), glm::dvec3(0, -3, 0)}) {
    Strands after = before;
    PerturbParams p;
    p.wind = wind;
    p.stiffness = 300;
    auto r = perturb(after, select_all(before), p, ToolContext{&h, nullptr});
    ASSERT_TRUE(r);
    test::expect_common(before, after, select_all(before));
    expect_segments_kept(before, after);
    std::size_t entered = 0;
    for (std::size_t k = 0; k < after.point_count(); ++k)
      entered += !was_inside[k] && h.inside(glm::dvec3(after.positions[k]));
    EXPECT_EQ(entered, 0u) << "wind " << wind.x << " " << wind.y << " " << wind.z
                           << ", hinges reduced " << r->hinges_reduced;
    EXPECT_EQ(r->points_left_inside, 0u);
  }
}

}  // namespace
}  // namespace coif::styling

namespace coif::styling {
namespace {

TEST(HeadOccupancy, AgreesWithExactInsideTest) {
  const head::HeadModel& h = test::canonical_head();
  const HeadOccupancy occ(h);
  const glm::dvec3 lo = h.bounds_min() - 2.0, hi = h.bounds_max() + 2.0;
  int inside = 0;
  for (int i = 0; i < 200000; ++i) {
    const glm::dvec3 p(lo.x + (hi.x - lo.x) * uniform01(11, i, 0), lo.y + (hi.y - lo.y) * uniform01(11, i, 1),
                       lo.z + (hi.z - lo.z) * uniform01(11, i, 2));
    const bool exact = h.inside(p);
    ASSERT_EQ(occ.inside(p), exact) << p.x << " " << p.y << " " << p.z;
    inside += exact;
  }
  EXPECT_GT(inside, 1000);
}

}  // namespace
}  // namespace coif::styling
