#include "coif/head/head_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "coif/core/parallel.h"
#include "test_support.h"

namespace coif::head {
namespace {

using testing::canonical_model;
using testing::G;

TEST(HeadModel, UvSquareLandsOnScalpFacesAndRoundTrips) {
  const HeadModel& m = canonical_model();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 4000; ++i) {
    const glm::dvec2 uv(unit(rng), unit(rng));
    const auto s = m.uv_to_scalp(uv);
    ASSERT_TRUE(s.has_value()) << "uv " << uv.x << " " << uv.y;
    ASSERT_EQ(m.face_part(s->face), BodyPart::Scalp) << "uv " << uv.x << " " << uv.y;
    ASSERT_TRUE(m.is_scalp_face(s->face));
    const auto back = m.scalp_to_uv(s->point);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->y, uv.y, 1e-7);
    if (uv.y > 1e-3) {
      EXPECT_NEAR(back->x, uv.x, 1e-7);
    }
    EXPECT_NEAR(glm::length(s->normal), 1.0, 1e-9);
  }
  // The corners and edges of the square too (crown, hairline, seam).
  for (const glm::dvec2 uv : {glm::dvec2(0, 0), glm::dvec2(1, 1), glm::dvec2(0.5, 1), glm::dvec2(0, 1)}) {
    const auto s = m.uv_to_scalp(uv);
    ASSERT_TRUE(s.has_value()) << uv.x << " " << uv.y;
  }
  EXPECT_FALSE(m.uv_to_scalp({0.5, 1.2}).has_value());
  EXPECT_FALSE(m.uv_to_scalp({-0.3, 0.5}).has_value());
}

TEST(HeadModel, EveryScalpVertexMapsIntoTheUnitSquareAndBack) {
  const HeadModel& m = canonical_model();
  int scalp_vertices = 0;
  for (auto v : m.mesh().vertices()) {
    if (m.vertex_part(v.idx()) != BodyPart::Scalp) continue;
    ++scalp_vertices;
    const glm::dvec3 p = G(m.mesh().point(v));
    const auto uv = m.scalp_to_uv(p);
    ASSERT_TRUE(uv.has_value()) << "vertex " << v.idx();
    ASSERT_GE(uv->x, 0.0);
    ASSERT_LE(uv->x, 1.0);
    ASSERT_GE(uv->y, 0.0);
    ASSERT_LE(uv->y, 1.0);
    const auto s = m.uv_to_scalp(*uv);
    ASSERT_TRUE(s.has_value()) << "vertex " << v.idx();
    EXPECT_LT(glm::length(s->point - p), 1e-5) << "vertex " << v.idx();
  }
  EXPECT_GT(scalp_vertices, 1000);
  // Vertices well away from the hairline are outside the uv square.
  EXPECT_FALSE(m.scalp_to_uv({0.0, -3.0, 10.0}).has_value());  // nose
  EXPECT_FALSE(m.scalp_to_uv({0.0, -30.0, 0.0}).has_value());  // torso
}

TEST(HeadModel, AreaElementIntegratesToScalpArea) {
  const HeadModel& m = canonical_model();
  // Stratified midpoint rule over uv; the density is smooth except at the hairline kinks.
  const int n = 160;
  double integral = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) integral += m.scalp_area_density({(i + 0.5) / n, (j + 0.5) / n});
  integral /= n * n;
  std::printf("[ info ] scalp area %.1f cm^2, integral of the uv area element %.1f cm^2\n",
              m.scalp_area(), integral);
  EXPECT_GT(m.scalp_area(), 300.0);
  EXPECT_LT(m.scalp_area(), 750.0);
  EXPECT_NEAR(integral / m.scalp_area(), 1.0, 0.02);
}

TEST(HeadModel, BodyPartsWherePeopleExpectThem) {
  const HeadModel& m = canonical_model();
  EXPECT_EQ(m.part_near({0.0, 13.0, -1.0}), BodyPart::Scalp);    // crown
  EXPECT_EQ(m.part_near({0.0, 2.0, -12.0}), BodyPart::Scalp);    // back of the head
  EXPECT_EQ(m.part_near({9.0, 7.0, -1.0}), BodyPart::Scalp);     // above the ear
  EXPECT_EQ(m.part_near({0.0, 5.0, 11.0}), BodyPart::Face);      // forehead
  EXPECT_EQ(m.part_near({0.0, -1.8, 12.0}), BodyPart::Face);     // nose
  EXPECT_EQ(m.part_near({0.0, -11.0, 9.0}), BodyPart::Face);     // chin
  EXPECT_EQ(m.part_near({9.5, -0.5, -0.9}), BodyPart::Face);     // ear
  EXPECT_EQ(m.part_near({7.5, -14.0, -1.5}), BodyPart::Neck);    // side of the neck
  EXPECT_EQ(m.part_near({0.0, -14.0, -9.5}), BodyPart::Neck);    // back of the neck
  EXPECT_EQ(m.part_near({21.0, -22.0, -1.0}), BodyPart::Torso);  // shoulder
  EXPECT_EQ(m.part_near({0.0, -30.0, 12.0}), BodyPart::Torso);   // chest
}

// Every crossing of the surface along a ray, by repeated casts from the last hit.
std::vector<double> crossings(const HeadModel& m, const glm::dvec3& o, const glm::dvec3& d) {
  std::vector<double> ts;
  double t = 0.0;
  while (ts.size() < 64) {
    const auto hit = m.ray_cast(o + t * d, d);
    if (!hit) break;
    t += hit->distance;
    ts.push_back(t);
  }
  return ts;
}

TEST(HeadModel, RayCastsAgreeWithInsideTest) {
  const HeadModel& m = canonical_model();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int rays_hitting = 0;
  for (int i = 0; i < 300; ++i) {
    glm::dvec3 o(unit(rng), unit(rng), unit(rng));
    o = glm::dvec3(0, -14, 0) + 70.0 * glm::normalize(o);
    const glm::dvec3 target(22 * unit(rng), -14 + 27 * unit(rng), 12 * unit(rng));
    const glm::dvec3 d = glm::normalize(target - o);
    ASSERT_FALSE(m.inside(o));
    const std::vector<double> ts = crossings(m, o, d);
    ASSERT_EQ(ts.size() % 2, 0u) << "ray " << i << " crosses the closed surface an odd number of times";
    if (ts.empty()) continue;
    ++rays_hitting;
    EXPECT_FALSE(m.inside(o + (ts[0] - 1e-3) * d)) << "just before the first hit";
    EXPECT_FALSE(m.inside(o + 0.5 * ts[0] * d));
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      const bool in = m.inside(o + 0.5 * (ts[k] + ts[k + 1]) * d);
      EXPECT_EQ(in, k % 2 == 0) << "ray " << i << " segment " << k;
    }
    EXPECT_FALSE(m.inside(o + (ts.back() + 1e-3) * d));
    // The hit normal faces the incoming ray at an entry.
    const auto first = m.ray_cast(o, d);
    EXPECT_LT(glm::dot(first->normal, d), 0.3);
  }
  EXPECT_GT(rays_hitting, 150);
  EXPECT_TRUE(m.inside({0, 0, 0}));
  EXPECT_TRUE(m.inside({0, -30, 0}));
  EXPECT_FALSE(m.inside({0, 20, 0}));
  EXPECT_FALSE(m.ray_cast({0, 30, 0}, {0, 1, 0}).has_value());
  EXPECT_FALSE(m.ray_cast({0, 30, 0}, {0, -1, 0}, 5.0).has_value()) << "max_distance";
}

// A short cast (max_distance below the model's size: the growth stage's steps) is answered from
// a segment query; it must find exactly what the unbounded ray finds within that distance,
// including hits right at max_distance and steps that start on the surface.
TEST(HeadModel, ShortCastsAgreeWithTheRay) {
  const HeadModel& m = canonical_model();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), len(0.05, 3.0);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    // Points near the surface, where strands slide along the skin.
    const glm::dvec3 a = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    const auto near = m.closest(glm::dvec3(0, -8, 0) + 25.0 * a);
    const glm::dvec3 o = near.point + 1.5 * unit(rng) * near.normal;
    const glm::dvec3 d = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    const double h = len(rng);
    const auto ray = m.ray_cast(o, d);
    const auto cast = m.ray_cast(o, d, h);
    const bool ray_within = ray && ray->distance <= h;
    ASSERT_EQ(cast.has_value(), ray_within) << "cast " << i << " h " << h
                                            << " ray distance " << (ray ? ray->distance : -1);
    ASSERT_EQ(m.segment_hits(o, o + h * d), ray_within) << "segment " << i;
    if (!cast) continue;
    ++hits;
    EXPECT_NEAR(cast->distance, ray->distance, 1e-9) << "cast " << i;
    EXPECT_EQ(cast->face, ray->face) << "cast " << i;
    // Exactly at max_distance still counts.
    const auto at_end = m.ray_cast(o, d, ray->distance);
    ASSERT_TRUE(at_end) << "cast " << i;
    EXPECT_EQ(at_end->face, ray->face);
    // Starting on the hit point, the cast leaves it (t > 1e-7) like the ray.
    const auto from_hit = m.ray_cast(ray->point, d, 1.0);
    const auto from_hit_ray = m.ray_cast(ray->point, d);
    EXPECT_EQ(from_hit.has_value(), from_hit_ray && from_hit_ray->distance <= 1.0) << "cast " << i;
  }
  EXPECT_GT(hits, 2000);
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
glm::dvec3 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

TEST(HeadModel, ClosestPointMatchesBruteForce) {
  const HeadModel& m = canonical_model();
  const TriMesh& mesh = m.mesh();
  std::vector<std::array<glm::dvec3, 3>> tris;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec3, 3> t;
    int k = 0;
    for (auto v : mesh.fv_range(f)) t[static_cast<std::size_t>(k++)] = G(mesh.point(v));
    tris.push_back(t);
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 150; ++i) {
    const glm::dvec3 p(25 * unit(rng), -15 + 30 * unit(rng), 15 * unit(rng));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : tris) best = std::min(best, glm::length(p - closest_on_triangle(p, t[0], t[1], t[2])));
    const SurfacePoint s = m.closest(p);
    EXPECT_NEAR(s.distance, best, 1e-9 * (1 + best)) << "point " << i;
    EXPECT_NEAR(glm::length(s.point - p), s.distance, 1e-12);
    EXPECT_NEAR(glm::length(s.normal), 1.0, 1e-9);
    const auto& t = tris[static_cast<std::size_t>(s.face)];
    EXPECT_NEAR(glm::length(closest_on_triangle(p, t[0], t[1], t[2]) - s.point), 0.0, 1e-9) << "face " << s.face;
  }
}

TEST(HeadModel, QueriesFromManyThreadsMatchSerialOnes) {
  const HeadModel& m = canonical_model();
  const int n = 2000;
  std::vector<glm::dvec3> points(n);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (auto& p : points) p = glm::dvec3(20 * unit(rng), -14 + 26 * unit(rng), 12 * unit(rng));
  std::vector<double> serial(n), parallel(n);
  std::vector<int> serial_in(n), parallel_in(n);
  for (int i = 0; i < n; ++i) {
    serial[i] = m.closest(points[i]).distance;
    serial_in[i] = m.inside(points[i]);
  }
  coif::parallel_for(0, n, [&](std::int64_t i) {
    parallel[i] = m.closest(points[i]).distance;
    parallel_in[i] = m.inside(points[i]);
  });
  EXPECT_EQ(serial, parallel);
  EXPECT_EQ(serial_in, parallel_in);
}

}  // namespace
}  // namespace coif::head
