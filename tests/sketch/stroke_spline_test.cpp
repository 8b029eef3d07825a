#include "coif/sketch/stroke_spline.h"

#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "field_support.h"

namespace coif::sketch {
namespace {

using test::make_field;

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

TEST(StrokeSpline, HermiteTangentsFollowTheField) {
  const auto field = make_field(400, 300, test::sine_angle);
  // A stroke drawn left to right, and the same points right to left.
  std::vector<glm::dvec2> p;
  for (double x = 40; x <= 360; x += 40) p.push_back({x, 150 + test::kA * std::sin(x / test::kB)});
  for (bool reversed : {false, true}) {
    auto q = p;
    if (reversed) std::reverse(q.begin(), q.end());
    const Spline2 c = hermite_from_field(q, field);
    for (std::size_t i = 0; i + 1 < q.size(); ++i) {
      const glm::dvec2 chord = q[i + 1] - q[i];
      for (auto [m, at] : {std::pair{c.out_tangents[i], q[i]}, std::pair{c.in_tangents[i], q[i + 1]}}) {
        const glm::dvec2 f = glm::dvec2(imaging::sample_direction(field, glm::vec2(at)));
        EXPECT_NEAR(cross2(glm::normalize(m), f), 0, 1e-6) << "segment " << i;  // parallel
        EXPECT_GT(glm::dot(m, chord), 0) << "segment " << i;  // follows the stroke
        EXPECT_NEAR(glm::length(m), glm::length(chord), 1e-9);  // scaled by the chord
      }
    }
    for (std::size_t i = 0; i < q.size(); ++i)
      EXPECT_NEAR(glm::length(evaluate(c, double(i)) - q[i]), 0, 1e-9);
  }
}

TEST(StrokeSpline, LowConfidenceFallsBackToCatmullRomDirections) {
  const auto field = make_field(200, 200, [](double, double) { return 0.0; }, 0.0f);
  const std::vector<glm::dvec2> p{{20, 20}, {60, 80}, {120, 90}, {180, 40}};
  const Spline2 c = hermite_from_field(p, field);
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    EXPECT_NEAR(cross2(glm::normalize(c.out_tangents[i]), catmull_rom_direction<glm::dvec2>(p, i)),
                0, 1e-9);
}

TEST(StrokeSpline, SnappedPointsLieBetterAlongTheStreamlines) {
  const auto field = make_field(400, 300, test::sine_angle);
  const double level = 150;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> off(4.0, 8.0);
  double before_total = 0, after_total = 0;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<glm::dvec2> p;
    for (double x = 40; x <= 360; x += 40) {
      double y = level + test::kA * std::sin(x / test::kB);
      if (x > 40 && x < 360) y += (rng() % 2 ? 1 : -1) * off(rng);
      p.push_back({x, y});
    }
    SnapOptions o;
    const auto s = snap_to_field(p, field, o);
    ASSERT_EQ(s.size(), p.size());
    EXPECT_EQ(s.front(), p.front());
    EXPECT_EQ(s.back(), p.back());
    double before = 0, after = 0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      before += std::abs(test::sine_level(p[i].x, p[i].y) - level);
      after += std::abs(test::sine_level(s[i].x, s[i].y) - level);
      EXPECT_LE(glm::length(s[i] - p[i]), o.max_distance + 1e-9);
    }
    before_total += before;
    after_total += after;
    EXPECT_LT(after, 0.25 * before) << "trial " << trial;
  }
  EXPECT_LT(after_total, 0.15 * before_total);
}

TEST(StrokeSpline, PointsAlreadyOnAStreamlineStayPut) {
  const auto field = make_field(400, 300, test::sine_angle);
  std::vector<glm::dvec2> p;
  for (double x = 50; x <= 350; x += 50) p.push_back({x, 120 + test::kA * std::sin(x / test::kB)});
  const auto s = snap_to_field(p, field);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT(glm::length(s[i] - p[i]), 0.3) << i;
}

TEST(StrokeSpline, TracedStreamlinesFollowTheField) {
  const auto field = make_field(400, 300, test::sine_angle);
  const auto line = trace_streamline(field, {20.5, 150 + test::kA * std::sin(20.5 / test::kB)},
                                     {1, 0}, 300, 0.5);
  ASSERT_GT(line.size(), 500u);
  for (const auto& q : line) ASSERT_NEAR(test::sine_level(q.x, q.y), 150, 0.5);
}

TEST(StrokeSpline, BuildsBothKindsAndReportsBadStrokes) {
  const auto field = make_field(200, 200, [](double, double) { return 0.5; });
  project::Stroke s;
  s.points = {{10, 10}, {60, 40}, {120, 70}};
  s.kind = project::SplineKind::CatmullRom;
  s.snap = false;
  EXPECT_FALSE(stroke_needs_field(s));
  auto cr = build_stroke_spline(s, nullptr);
  ASSERT_TRUE(cr) << cr.error().message;
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(glm::length(evaluate(cr->curve, double(i)) - s.points[i]), 0, 1e-9);

  s.kind = project::SplineKind::Hermite;
  auto missing = build_stroke_spline(s, nullptr, {}, "views[0].strokes[1]");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("views[0].strokes[1]"), std::string::npos);
  EXPECT_NE(missing.error().message.find("catmull-rom"), std::string::npos);
  ASSERT_TRUE(build_stroke_spline(s, &field));

  project::Stroke dup = s;
  dup.points = {{10, 10}, {10, 10}, {60, 40}};
  log::ScopedCapture capture;
  auto merged = build_stroke_spline(dup, &field);
  ASSERT_TRUE(merged);
  EXPECT_EQ(merged->control.size(), 2u);
  EXPECT_EQ(merged->source_index, (std::vector<int>{0, 2}));
  EXPECT_EQ(capture.count(log::Level::Warning), 1);

  project::Stroke same = s;
  same.points = {{5, 5}, {5, 5}};
  auto one = build_stroke_spline(same, &field, {}, "views[2].strokes[0]");
  ASSERT_FALSE(one);
  EXPECT_NE(one.error().message.find("views[2].strokes[0].points"), std::string::npos);

  project::Stroke nan = s;
  nan.points[1].y = std::nan("");
  auto bad = build_stroke_spline(nan, &field, {}, "views[0].strokes[0]");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("points[1]"), std::string::npos);
}

TEST(StrokeSpline, MapsTheProjectsImagingParameters) {
  project::ImagingParams p;  // window 4 px sigma, scales 1 2 4
  const auto o = orientation_params(p);
  EXPECT_EQ(o.window_x, 13);  // 4 * sqrt(12) = 13.9: the nearest odd box
  EXPECT_EQ(o.window_y, 13);
  EXPECT_FLOAT_EQ(o.gradient_sigma, 1.0f);
  EXPECT_EQ(o.scales, (std::vector<float>{1.0f, 2.0f, 4.0f}));
  EXPECT_TRUE(imaging::validate(o));
}

}  // namespace
}  // namespace coif::sketch
