#include "coif/surfaces/weave.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"

namespace coif::surfaces {
namespace {

using glm::dvec3;
using sketch::Spline3;

Spline3 curve(std::vector<dvec3> p) { return sketch::catmull_rom<dvec3>(p); }

// Hair falling down a curved sheet: splines at x = offsets, bulging in z.
std::vector<Spline3> sheet(std::vector<double> xs) {
  std::vector<Spline3> out;
  for (double x : xs)
    out.push_back(curve({{x, 10, 0.3 * x}, {x + 0.5, 5, 2 + 0.1 * x * x}, {x, 0, 3}, {x - 0.5, -5, 2}}));
  return out;
}

double tri_area(const GuideSurface& s, const glm::ivec3& t) {
  return 0.5 * glm::length(glm::cross(s.vertices[t.y] - s.vertices[t.x],
                                      s.vertices[t.z] - s.vertices[t.x]));
}

TEST(Weave, FlowIsUnitAndAgreesWithTheSplineTangents) {
  const auto splines = sheet({-4, -1, 1.5, 4});
  WeaveOptions o;
  o.samples = 12;
  auto s = weave_surface(splines, o, "surfaces[0]");
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_TRUE(check_surface(*s)) << check_surface(*s).error().message;
  EXPECT_EQ(s->rows, 12);
  EXPECT_EQ(s->vertices.size(), std::size_t(s->rows) * s->columns);
  // Columns of the splines: 0, then after each gap's subdivisions. Find them by position.
  for (std::size_t k = 0; k < splines.size(); ++k) {
    const auto samples = sketch::sample_by_arc_length(splines[k], 12);
    int column = -1;
    for (int c = 0; c < s->columns && column < 0; ++c)
      if (glm::length(s->vertices[c] - samples.points[0]) < 1e-9) column = c;
    ASSERT_GE(column, 0) << "spline " << k;
    for (int j = 0; j < 12; ++j) {
      const std::size_t v = std::size_t(j) * s->columns + column;
      EXPECT_NEAR(glm::length(s->vertices[v] - samples.points[j]), 0, 1e-9);
      EXPECT_NEAR(glm::length(s->flow[v] - samples.tangents[j]), 0, 1e-9);
    }
  }
  for (const auto& f : s->flow) EXPECT_NEAR(glm::length(f), 1.0, 1e-12);
  // Between the splines the flow stays close to the tangent of the rows (the surface's along
  // direction): the surface and its flow agree.
  for (int j = 1; j + 1 < s->rows; ++j)
    for (int c = 0; c < s->columns; ++c) {
      const dvec3 along = glm::normalize(s->vertices[(j + 1) * s->columns + c] -
                                         s->vertices[(j - 1) * s->columns + c]);
      EXPECT_GT(glm::dot(along, s->flow[j * s->columns + c]), 0.95);
    }
  for (const auto& t : s->triangles) EXPECT_GT(tri_area(*s, t), 1e-9);
  EXPECT_EQ(s->triangles.size(), std::size_t(2 * (s->rows - 1) * (s->columns - 1)));
}

TEST(Weave, ReversesAStrokeDrawnTheOtherWay) {
  auto splines = sheet({-2, 2});
  const auto forward = weave_surface(splines, {});
  ASSERT_TRUE(forward);
  std::reverse(splines[1].points.begin(), splines[1].points.end());
  auto rev = splines[1];
  splines[1] = curve(rev.points);
  log::ScopedCapture capture;
  auto s = weave_surface(splines, {});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(capture.count(log::Level::Warning), 1);
  ASSERT_EQ(s->vertices.size(), forward->vertices.size());
  for (std::size_t i = 0; i < s->vertices.size(); ++i)
    EXPECT_GT(glm::dot(s->flow[i], forward->flow[i]), 0.99);
}

TEST(Weave, SplinesMeetingAtOneEndMakeAFanWithoutDegenerateTriangles) {
  std::vector<Spline3> splines;
  for (double x : {-3.0, 0.0, 3.0}) splines.push_back(curve({{0, 10, 0}, {x * 0.5, 5, 1}, {x, 0, 2}}));
  auto s = weave_surface(splines, {});
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_TRUE(check_surface(*s));
  for (const auto& t : s->triangles) EXPECT_GT(tri_area(*s, t), 0);
  for (const auto& p : s->vertices) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
}

TEST(Weave, RefusesDegenerateInput) {
  const auto two = sheet({-2, 2});
  auto one = weave_surface(std::span(two).first(1), {}, "surfaces[3]");
  ASSERT_FALSE(one);
  EXPECT_NE(one.error().message.find("surfaces[3]"), std::string::npos);
  EXPECT_NE(one.error().message.find("at least 2"), std::string::npos);

  WeaveOptions bad_samples;
  bad_samples.samples = 1;
  EXPECT_FALSE(weave_surface(two, bad_samples));

  auto zero = two;
  zero[1].points = {{1, 1, 1}, {1, 1, 1}};
  zero[1].out_tangents = {dvec3(0.0)};
  zero[1].in_tangents = {dvec3(0.0)};
  const std::vector<std::string> names{"views[0].strokes[0]", "views[0].strokes[1]"};
  auto z = weave_surface(zero, {}, "surfaces[0]", names);
  ASSERT_FALSE(z);
  EXPECT_NE(z.error().message.find("views[0].strokes[1] has zero length"), std::string::npos);

  auto nan = two;
  nan[0].points[1].y = std::nan("");
  EXPECT_FALSE(weave_surface(nan, {}));

  const std::vector<Spline3> same{two[0], two[0]};
  auto c = weave_surface(same, {});
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("coincide"), std::string::npos);

  // An X: the two splines swap sides halfway down.
  const std::vector<Spline3> cross{curve({{-2, 10, 0}, {0, 5, 0}, {2, 0, 0}}),
                                   curve({{2, 10, 0}, {0, 5.2, 0}, {-2, 0, 0}})};
  auto x = weave_surface(cross, {});
  ASSERT_FALSE(x);
  EXPECT_NE(x.error().message.find("cross"), std::string::npos);
}

}  // namespace
}  // namespace coif::surfaces
