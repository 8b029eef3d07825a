#include "coif/volume/triangle_box.h"

#include <gtest/gtest.h>

#include <random>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace coif::volume {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

bool cgal_overlap(const glm::dvec3& c, const glm::dvec3& h, const glm::dvec3& a,
                  const glm::dvec3& b, const glm::dvec3& d) {
  const K::Triangle_3 t(K::Point_3(a.x, a.y, a.z), K::Point_3(b.x, b.y, b.z),
                        K::Point_3(d.x, d.y, d.z));
  const CGAL::Bbox_3 box(c.x - h.x, c.y - h.y, c.z - h.z, c.x + h.x, c.y + h.y, c.z + h.z);
  return CGAL::do_intersect(t, box);
}

// Random triangles of all sizes around a box: CGAL's exact predicate is the reference. Where the
// answers differ the triangle must be within eps of touching: growing the box by eps makes both
// say "overlap" and shrinking it makes both say "apart".
TEST(TriangleBox, AgreesWithCgalOnRandomTriangles) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> coord(-2.0, 2.0), scale(0.01, 3.0);
  const glm::dvec3 c(0.1, -0.2, 0.3), h(0.5, 0.7, 0.4);
  const double eps = 1e-9;
  int overlaps = 0, disagreements = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const glm::dvec3 base(coord(rng), coord(rng), coord(rng));
    const double s = scale(rng);
    const glm::dvec3 a = base + s * glm::dvec3(coord(rng), coord(rng), coord(rng));
    const glm::dvec3 b = base + s * glm::dvec3(coord(rng), coord(rng), coord(rng));
    const glm::dvec3 d = base + s * glm::dvec3(coord(rng), coord(rng), coord(rng));
    const bool mine = triangle_box_overlap(c, h, a, b, d);
    const bool ref = cgal_overlap(c, h, a, b, d);
    overlaps += ref;
    if (mine != ref) {
      ++disagreements;
      ASSERT_TRUE(cgal_overlap(c, h + eps, a, b, d) && triangle_box_overlap(c, h + eps, a, b, d))
          << "triangle " << i << " disagrees and is not within eps of touching";
      ASSERT_FALSE(cgal_overlap(c, h - eps, a, b, d) || triangle_box_overlap(c, h - eps, a, b, d))
          << "triangle " << i << " disagrees and is not within eps of touching";
    }
  }
  // Both outcomes well represented, and disagreements (touching cases only) are rare.
  EXPECT_GT(overlaps, n / 10);
  EXPECT_LT(overlaps, n * 9 / 10);
  EXPECT_LT(disagreements, n / 10000);
}

// Vertices on a coarse dyadic lattice make touching (vertex on a face, edge along a face) common;
// all arithmetic is then exact in double, so the answers must agree exactly.
TEST(TriangleBox, AgreesWithCgalOnTouchingTriangles) {
  std::mt19937_64 rng(777);
  std::uniform_int_distribution<int> q(-12, 12);
  const glm::dvec3 c(0.0), h(1.0);
  int overlaps = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    auto p = [&] { return glm::dvec3(q(rng), q(rng), q(rng)) * 0.25; };
    const glm::dvec3 a = p(), b = p(), d = p();
    const bool ref = cgal_overlap(c, h, a, b, d);
    overlaps += ref;
    ASSERT_EQ(triangle_box_overlap(c, h, a, b, d), ref)
        << "triangle " << i << " (" << a.x << "," << a.y << "," << a.z << ") (" << b.x << ","
        << b.y << "," << b.z << ") (" << d.x << "," << d.y << "," << d.z << ")";
  }
  EXPECT_GT(overlaps, n / 20);
}

TEST(TriangleBox, DegenerateTrianglesAreSegmentsAndPoints) {
  const glm::dvec3 c(0.0), h(1.0);
  // A segment through the box and one beside it.
  EXPECT_TRUE(triangle_box_overlap(c, h, {-3, 0, 0}, {3, 0, 0}, {0, 0, 0}));
  EXPECT_FALSE(triangle_box_overlap(c, h, {-3, 2.5, 0}, {3, 2.5, 0}, {0, 2.5, 0}));
  // A diagonal segment (x + z = 2.1) passing the box's edge x = z = 1: its bounding box overlaps
  // the box and its normal is zero, so only the edge cross-product axes separate it.
  const glm::dvec3 s0(2.5, 0, -0.4), s1(-0.4, 0, 2.5), sm = 0.5 * (s0 + s1);
  EXPECT_FALSE(triangle_box_overlap(c, h, s0, s1, sm));
  EXPECT_FALSE(cgal_overlap(c, h, s0, s1, sm));
  const glm::dvec3 t0(2.5, 0, -0.6), t1(-0.6, 0, 2.5), tm = 0.5 * (t0 + t1);  // x + z = 1.9
  EXPECT_TRUE(triangle_box_overlap(c, h, t0, t1, tm));
  // A point inside and outside.
  EXPECT_TRUE(triangle_box_overlap(c, h, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}));
  EXPECT_FALSE(triangle_box_overlap(c, h, {1.5, 0.5, 0.5}, {1.5, 0.5, 0.5}, {1.5, 0.5, 0.5}));
}

TEST(TriangleBox, ClippedAreaOfKnownTriangles) {
  const glm::dvec3 lo(0.0), hi(1.0);
  glm::dvec3 centroid;
  // Entirely inside: the full area and centroid.
  EXPECT_NEAR(clipped_triangle_area(lo, hi, {0.1, 0.1, 0.5}, {0.9, 0.1, 0.5}, {0.1, 0.9, 0.5},
                                    &centroid), 0.32, 1e-12);
  EXPECT_NEAR(centroid.x, 1.1 / 3, 1e-12);
  // A big triangle covering the slab z = 0.5: the clip is the unit square.
  EXPECT_NEAR(clipped_triangle_area(lo, hi, {-5, -5, 0.5}, {10, -5, 0.5}, {-5, 10, 0.5},
                                    &centroid), 1.0, 1e-12);
  EXPECT_NEAR(centroid.x, 0.5, 1e-12);
  EXPECT_NEAR(centroid.y, 0.5, 1e-12);
  // Half of the unit square's diagonal cut: the triangle (0,0)-(2,0)-(0,2) clipped is the square
  // minus nothing (x + y <= 2 covers it), (0,0)-(1,0)-(0,1) is half the square.
  EXPECT_NEAR(clipped_triangle_area(lo, hi, {0, 0, 0.3}, {1, 0, 0.3}, {0, 1, 0.3}, nullptr), 0.5,
              1e-12);
  // Outside: no area.
  EXPECT_EQ(clipped_triangle_area(lo, hi, {2, 2, 2}, {3, 2, 2}, {2, 3, 2}, nullptr), 0.0);
}

}  // namespace
}  // namespace coif::volume
