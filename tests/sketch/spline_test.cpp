#include "coif/sketch/spline.h"

#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace coif::sketch {
namespace {

std::vector<glm::dvec2> random_points(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> step(2.0, 60.0), turn(-1.2, 1.2);
  std::vector<glm::dvec2> p{{100, 100}};
  double heading = 0.3;
  for (int i = 1; i < n; ++i) {
    heading += turn(rng);
    p.push_back(p.back() + step(rng) * glm::dvec2{std::cos(heading), std::sin(heading)});
  }
  return p;
}

// Arc length between two parameters by a fine polyline (independent of the quadrature).
template <class V>
double polyline_length(const CubicSpline<V>& c, double s0, double s1, int steps = 2000) {
  double len = 0;
  V prev = evaluate(c, s0);
  for (int k = 1; k <= steps; ++k) {
    const V q = evaluate(c, s0 + (s1 - s0) * k / steps);
    len += glm::length(q - prev);
    prev = q;
  }
  return len;
}

TEST(Spline, CatmullRomInterpolatesItsControlPoints) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const auto p = random_points(rng, 2 + trial % 9);
    const Spline2 c = catmull_rom<glm::dvec2>(p);
    ASSERT_EQ(c.segments(), p.size() - 1);
    ASSERT_TRUE(is_finite(c));
    for (std::size_t i = 0; i < p.size(); ++i)
      ASSERT_NEAR(glm::length(evaluate(c, double(i)) - p[i]), 0, 1e-9)
          << "trial " << trial << " point " << i;
    // C1 at interior knots: both sides of a knot have parallel tangents.
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const glm::dvec2 a = glm::normalize(c.in_tangents[i - 1]), b = glm::normalize(c.out_tangents[i]);
      ASSERT_GT(glm::dot(a, b), 1 - 1e-9) << "trial " << trial << " knot " << i;
    }
  }
}

TEST(Spline, StraightLineHasExactLength) {
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 2, 2}, {2, 4, 4}, {5, 10, 10}};
  const Spline3 c = catmull_rom<glm::dvec3>(p);
  EXPECT_NEAR(arc_length(c), 15.0, 1e-9);
}

TEST(Spline, ArcLengthSamplesAreUniform) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const Spline2 c = catmull_rom<glm::dvec2>(random_points(rng, 3 + trial % 6));
    const int n = 5 + trial * 3;
    const auto s = sample_by_arc_length(c, n);
    ASSERT_EQ(s.points.size(), std::size_t(n));
    EXPECT_NEAR(glm::length(s.points.front() - c.points.front()), 0, 1e-12);
    EXPECT_NEAR(glm::length(s.points.back() - c.points.back()), 0, 1e-12);
    const double total = polyline_length(c, 0, double(c.segments()), 20000);
    EXPECT_NEAR(s.length, total, 1e-5 * total);
    for (int j = 0; j + 1 < n; ++j) {
      const double piece = polyline_length(c, s.params[j], s.params[j + 1]);
      ASSERT_NEAR(piece, total / (n - 1), 1e-4 * total / (n - 1))
          << "trial " << trial << " piece " << j;
      ASSERT_NEAR(glm::length(s.tangents[j]), 1.0, 1e-12);
    }
  }
}

TEST(Spline, TangentsOfSamplesPointAlongTheCurve) {
  const Spline2 c = catmull_rom<glm::dvec2>(std::vector<glm::dvec2>{{0, 0}, {10, 5}, {20, 0}});
  const auto s = sample_by_arc_length(c, 41);
  for (int j = 1; j + 1 < 41; ++j) {
    const glm::dvec2 chord = glm::normalize(s.points[j + 1] - s.points[j - 1]);
    EXPECT_GT(glm::dot(chord, s.tangents[j]), 0.99);
  }
}

TEST(Spline, RemovesCoincidentPoints) {
  const std::vector<glm::dvec2> p{{0, 0}, {0, 0}, {1, 0}, {1, 1e-9}, {2, 0}};
  const auto keep = remove_coincident_points<glm::dvec2>(p, 1e-6);
  EXPECT_EQ(keep, (std::vector<std::size_t>{0, 2, 4}));
}

}  // namespace
}  // namespace coif::sketch
