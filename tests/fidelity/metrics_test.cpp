// Fidelity metrics against answers known by construction: identical inputs, a rotated angle
// field, wrap-around, rectangles of known overlap, shifted and subset strand sets, crossing
// strands, exact cell counts, the exact distance against brute force, and bad input.
#include "coif/fidelity/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <omp.h>

#include "coif/fidelity/cell_occupancy.h"
#include "coif/fidelity/strand_distance.h"

namespace coif::fidelity {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;

// ---- 2D ------------------------------------------------------------------------------------

struct Aov {
  int w, h;
  std::vector<float> data;
  Aov(int width, int height) : w(width), h(height), data(std::size_t(width) * height * 2, 0.0f) {}
  float& angle(int x, int y) { return data[(std::size_t(y) * w + x) * 2]; }
  float& coverage(int x, int y) { return data[(std::size_t(y) * w + x) * 2 + 1]; }
  void rect(int x0, int y0, int x1, int y1, float angle_rad, float cov = 1.0f) {  // [x0,x1)x[y0,y1)
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        angle(x, y) = angle_rad;
        coverage(x, y) = cov;
      }
  }
};

ViewMetrics views(const Aov& t, const Aov& r, const ViewCompareParams& p = {}) {
  auto m = compare_views(t.data, r.data, t.w, t.h, p);
  EXPECT_TRUE(m) << m.error().message;
  return m ? *m : ViewMetrics{};
}

// A smoothly varying angle field over the whole image, covering [0, pi) several times.
Aov swirl(int w, int h) {
  Aov a(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      a.angle(x, y) = float(std::fmod(0.07 * x + 0.031 * y * y / h + 0.2, kPi));
      a.coverage(x, y) = 1.0f;
    }
  return a;
}

TEST(CompareViews, IdenticalViewsHaveNoErrorAndFullOverlap) {
  Aov a = swirl(64, 48);
  a.rect(0, 0, 10, 48, 0.0f, 0.0f);  // some background
  const ViewMetrics m = views(a, a);
  EXPECT_EQ(m.direction_error_deg, 0.0);
  EXPECT_EQ(m.iou, 1.0);
  EXPECT_EQ(m.compared, 54 * 48);
  EXPECT_EQ(m.truth_pixels, m.rebuilt_pixels);
  EXPECT_EQ(m.intersection, m.truth_pixels);
}

TEST(CompareViews, FieldRotatedBy30DegreesGives30) {
  const Aov t = swirl(80, 60);
  for (double deg : {30.0, -30.0, 150.0}) {  // 150 is -30 modulo 180: the same line turn
    Aov r = t;
    for (int y = 0; y < t.h; ++y)
      for (int x = 0; x < t.w; ++x) {
        double a = std::fmod(double(t.data[(std::size_t(y) * t.w + x) * 2]) + deg * kRad, kPi);
        if (a < 0) a += kPi;
        r.angle(x, y) = float(a);
      }
    const ViewMetrics m = views(t, r);
    EXPECT_NEAR(m.direction_error_deg, 30.0, 1e-4) << "rotated by " << deg;
    EXPECT_EQ(m.compared, 80 * 60);
  }
}

TEST(CompareViews, AngleDifferenceWrapsAroundPi) {
  Aov t(4, 4), r(4, 4);
  t.rect(0, 0, 4, 4, float(179.0 * kRad));
  r.rect(0, 0, 4, 4, float(1.0 * kRad));
  EXPECT_NEAR(views(t, r).direction_error_deg, 2.0, 1e-4);
  // Perpendicular is the largest error there is.
  r.rect(0, 0, 4, 4, float(89.0 * kRad));
  EXPECT_NEAR(views(t, r).direction_error_deg, 90.0, 1e-4);
  // Mixed pixels average: two at 2 degrees, two at 10.
  r.rect(0, 0, 4, 2, float(1.0 * kRad));
  r.rect(0, 2, 4, 4, float(9.0 * kRad));
  EXPECT_NEAR(views(t, r).direction_error_deg, 6.0, 1e-4);
}

TEST(CompareViews, OnlyPixelsCoveredInBothAreCompared) {
  Aov t(20, 10), r(20, 10);
  t.rect(0, 0, 12, 10, 0.0f, 0.9f);
  r.rect(8, 0, 20, 10, float(45 * kRad), 0.6f);
  r.rect(10, 0, 11, 10, float(45 * kRad), 0.4f);  // below the 0.5 threshold: not compared
  const ViewMetrics m = views(t, r);
  EXPECT_EQ(m.compared, 3 * 10);  // columns 8, 9, 11
  EXPECT_NEAR(m.direction_error_deg, 45.0, 1e-4);
  ViewCompareParams strict;
  strict.coverage = 0.7f;
  EXPECT_EQ(views(t, r, strict).compared, 0);
  EXPECT_TRUE(std::isnan(views(t, r, strict).direction_error_deg));
}

TEST(CompareViews, RectanglesOfKnownOverlapGiveTheExactIoU) {
  Aov t(64, 64), r(64, 64);
  t.rect(10, 10, 30, 30, 0.0f);  // 400 px
  r.rect(20, 10, 40, 30, 0.0f);  // 400 px, 200 shared
  for (int radius : {0, 3}) {    // closing leaves convex shapes as they are
    ViewCompareParams p;
    p.close_radius = radius;
    const ViewMetrics m = views(t, r, p);
    EXPECT_EQ(m.truth_pixels, 400) << "radius " << radius;
    EXPECT_EQ(m.rebuilt_pixels, 400);
    EXPECT_EQ(m.intersection, 200);
    EXPECT_DOUBLE_EQ(m.iou, 200.0 / 600.0);
  }
  // Hair cut by the frame is not eroded by the close.
  Aov edge(64, 64);
  edge.rect(0, 0, 20, 64, 0.0f);
  EXPECT_EQ(views(edge, edge).truth_pixels, 20 * 64);
  // Disjoint silhouettes, and a silhouette inside the other.
  Aov far(64, 64);
  far.rect(40, 40, 50, 50, 0.0f);
  EXPECT_EQ(views(t, far).iou, 0.0);
  Aov inner(64, 64);
  inner.rect(15, 15, 25, 25, 0.0f);
  EXPECT_DOUBLE_EQ(views(t, inner).iou, 100.0 / 400.0);
}

TEST(CompareViews, SilhouetteThresholdCountsFaintHair) {
  Aov t(32, 32), r(32, 32);
  t.rect(4, 4, 20, 20, 0.0f, 1.0f);
  r.rect(4, 4, 20, 20, 0.0f, 0.2f);  // faint: in the silhouette at 0.1, not at 0.3
  EXPECT_EQ(views(t, r).iou, 1.0);
  ViewCompareParams p;
  p.silhouette_coverage = 0.3f;
  EXPECT_EQ(views(t, r, p).iou, 0.0);
}

TEST(CompareViews, CloseFillsTheGapsBetweenStrands) {
  Aov solid(48, 48), holes(48, 48);
  solid.rect(8, 8, 40, 40, 0.0f);
  holes.rect(8, 8, 40, 40, 0.0f);
  int removed = 0;
  for (int y = 10; y < 38; y += 3)
    for (int x = 9 + (y % 2); x < 39; x += 2) {
      holes.coverage(x, y) = 0.0f;
      ++removed;
    }
  ViewCompareParams raw;
  raw.close_radius = 0;
  EXPECT_DOUBLE_EQ(views(solid, holes, raw).iou, double(32 * 32 - removed) / (32 * 32));
  const ViewMetrics closed = views(solid, holes);
  EXPECT_EQ(closed.rebuilt_pixels, 32 * 32);
  EXPECT_EQ(closed.iou, 1.0);
}

TEST(CompareViews, EmptyViewsHaveNoIoU) {
  const Aov t(8, 8);
  const ViewMetrics m = views(t, t);
  EXPECT_TRUE(std::isnan(m.iou));
  EXPECT_TRUE(std::isnan(m.direction_error_deg));
  EXPECT_EQ(m.truth_pixels, 0);
}

TEST(CompareViews, BadInputNamesTheProblem) {
  const Aov t(8, 8);
  const Aov small(8, 7);
  auto expect_bad = [](const Result<ViewMetrics>& m, const std::string& word) {
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().kind, ErrorKind::BadInput);
    EXPECT_NE(m.error().message.find(word), std::string::npos) << m.error().message;
  };
  expect_bad(compare_views(t.data, small.data, 8, 8), "rebuilt");
  expect_bad(compare_views(small.data, t.data, 8, 8), "truth");
  expect_bad(compare_views(t.data, t.data, 0, 8), "size");
  expect_bad(compare_views(t.data, t.data, 8, -8), "size");
  ViewCompareParams p;
  p.coverage = 1.5f;
  expect_bad(compare_views(t.data, t.data, 8, 8, p), "coverage");
  p = {};
  p.silhouette_coverage = 0.0f;
  expect_bad(compare_views(t.data, t.data, 8, 8, p), "silhouette_coverage");
  p = {};
  p.close_radius = -1;
  expect_bad(compare_views(t.data, t.data, 8, 8, p), "close_radius");
  Aov nan(8, 8);
  nan.coverage(3, 3) = std::numeric_limits<float>::quiet_NaN();
  expect_bad(compare_views(nan.data, t.data, 8, 8), "truth");
  Aov covered(8, 8), bad_angle(8, 8);
  covered.rect(0, 0, 8, 8, 0.5f);
  bad_angle.rect(0, 0, 8, 8, std::numeric_limits<float>::infinity());
  expect_bad(compare_views(covered.data, bad_angle.data, 8, 8), "angle");
  // An angle where nothing is compared is not read.
  EXPECT_TRUE(compare_views(t.data, bad_angle.data, 8, 8));
}

// ---- 3D ------------------------------------------------------------------------------------

Strands line_strand(const glm::dvec3& a, const glm::dvec3& b, int points, Strands s = {}) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < points; ++i) p.emplace_back(a + (b - a) * (double(i) / (points - 1)));
  const std::vector<float> radius(p.size(), 0.004f);
  s.add_strand(p, radius);
  return s;
}

// Vertical strands (along +y, 32 points over 31 cm) on a rows x cols lattice in the xz plane.
Strands curtain(int rows, int cols, double spacing, glm::dvec3 offset = glm::dvec3(0.0)) {
  Strands s;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const glm::dvec3 root = offset + glm::dvec3(0.37 + j * spacing, 0.21, 0.43 + i * spacing);
      s = line_strand(root, root + glm::dvec3(0, 31, 0), 32, std::move(s));
    }
  return s;
}

VolumeMetrics strands(const Strands& t, const Strands& r, const VolumeCompareParams& p = {}) {
  auto m = compare_strands(t, r, p);
  EXPECT_TRUE(m) << m.error().message;
  return m ? *m : VolumeMetrics{};
}

// Hair-like random curves (a random walk with a downward pull), deterministic for a seed.
Strands random_hair(int count, int points, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Strands s;
  for (int i = 0; i < count; ++i) {
    glm::dvec3 p(u(rng) * 8, 10 + u(rng) * 3, u(rng) * 8);
    glm::dvec3 d = glm::normalize(glm::dvec3(u(rng), 0.5, u(rng)));
    std::vector<glm::vec3> pts;
    for (int k = 0; k < points; ++k) {
      pts.emplace_back(p);
      d = glm::normalize(d + glm::dvec3(u(rng), u(rng), u(rng)) * 0.3 + glm::dvec3(0, -0.25, 0));
      p += d * (0.3 + 0.7 * (u(rng) + 1));  // 0.3 to 1.7 cm steps
    }
    s.add_strand(pts, std::vector<float>(pts.size(), 0.004f));
  }
  return s;
}

TEST(CompareStrands, IdenticalSetsAgreeExactly) {
  const Strands h = random_hair(300, 24, 7);
  const VolumeMetrics m = strands(h, h);
  EXPECT_EQ(m.occupancy_iou, 1.0);
  EXPECT_EQ(m.truth_cells, m.rebuilt_cells);
  EXPECT_EQ(m.both_cells, m.truth_cells);
  EXPECT_GT(m.truth_cells, 100);
  EXPECT_NEAR(m.direction_error_deg, 0.0, 1e-3);
  EXPECT_NEAR(m.truth_to_rebuilt_cm, 0.0, 1e-5);
  EXPECT_NEAR(m.rebuilt_to_truth_cm, 0.0, 1e-5);
}

TEST(CompareStrands, ShiftedByHalfACentimetreIsHalfACentimetreAwayBothWays) {
  const Strands t = curtain(6, 6, 3.0);
  for (glm::dvec3 shift : {glm::dvec3(0.5, 0, 0), glm::dvec3(0.3, 0, -0.4)}) {
    const Strands r = curtain(6, 6, 3.0, shift);
    const VolumeMetrics m = strands(t, r);
    EXPECT_NEAR(m.truth_to_rebuilt_cm, 0.5, 1e-5);
    EXPECT_NEAR(m.rebuilt_to_truth_cm, 0.5, 1e-5);
    EXPECT_NEAR(m.truth_to_rebuilt_p90_cm, 0.5, 1e-5);
    EXPECT_NEAR(m.rebuilt_to_truth_p90_cm, 0.5, 1e-5);
    EXPECT_NEAR(m.direction_error_deg, 0.0, 1e-3);  // parallel wherever they share a cell
  }
}

TEST(CompareStrands, SubsetIsOnTheTruthButMissesSomeOfIt) {
  const Strands t = curtain(1, 10, 3.0);  // one row, 3 cm apart
  Strands r;
  for (std::size_t s = 0; s < t.strand_count(); s += 2)  // every other strand
    r.add_strand(t.strand_positions(s), t.strand_radius(s));
  const VolumeMetrics m = strands(t, r);
  EXPECT_NEAR(m.rebuilt_to_truth_cm, 0.0, 1e-5);
  // Half the truth (by length) is on a kept strand, half 3 cm from the nearest kept one.
  EXPECT_NEAR(m.truth_to_rebuilt_cm, 1.5, 0.1);
  EXPECT_NEAR(m.truth_to_rebuilt_p90_cm, 3.0, 1e-5);  // the missing half is all 3 cm away
  EXPECT_NEAR(m.rebuilt_to_truth_p90_cm, 0.0, 1e-5);
  EXPECT_EQ(m.both_cells, m.rebuilt_cells);
  EXPECT_EQ(m.rebuilt_cells * 2, m.truth_cells);
  EXPECT_DOUBLE_EQ(m.occupancy_iou, 0.5);
}

TEST(CompareStrands, CrossingStrandsAreNinetyDegreesApart) {
  // Along x in a 10 x 5 x 10 block of cells, and along z through the very same cells.
  Strands t, r;
  for (int j = 0; j < 5; ++j)
    for (int k = 0; k < 10; ++k)
      t = line_strand({0.5, j + 0.5, k + 0.5}, {9.5, j + 0.5, k + 0.5}, 10, std::move(t));
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j)
      r = line_strand({i + 0.5, j + 0.5, 0.5}, {i + 0.5, j + 0.5, 9.5}, 10, std::move(r));
  const VolumeMetrics m = strands(t, r);
  EXPECT_EQ(m.truth_cells, 500);
  EXPECT_EQ(m.rebuilt_cells, 500);
  EXPECT_EQ(m.occupancy_iou, 1.0);
  EXPECT_NEAR(m.direction_error_deg, 90.0, 1e-3);
  // Reversing every strand changes nothing: directions are lines, not arrows.
  Strands rev = t;
  for (std::size_t s = 0; s < rev.strand_count(); ++s) {
    auto p = rev.strand_positions(s);
    std::reverse(p.begin(), p.end());
  }
  EXPECT_NEAR(strands(t, rev).direction_error_deg, 0.0, 1e-3);
}

TEST(CompareStrands, StrandTiltedBy30DegreesIsThirtyDegreesOff) {
  // Two long strands through the origin in the xy plane, 30 degrees apart: they share the cells
  // near the origin, and there the error is the angle between them.
  const glm::dvec3 a(1, 0, 0), b(std::cos(30 * kRad), std::sin(30 * kRad), 0);
  const glm::dvec3 o(0.5, 0.5, 0.5);
  const Strands t = line_strand(o, o + 20.0 * a, 40);
  const Strands r = line_strand(o, o + 20.0 * b, 40);
  const VolumeMetrics m = strands(t, r);
  EXPECT_GE(m.both_cells, 1);
  EXPECT_NEAR(m.direction_error_deg, 30.0, 1e-3);
}

TEST(CellOccupancy, StraightStrandAlongAnAxisFillsExactlyItsCells) {
  for (int points : {2, 5, 32}) {
    auto o = occupy(line_strand({0.25, 0.5, 0.5}, {9.75, 0.5, 0.5}, points), 1.0, "test");
    ASSERT_TRUE(o) << o.error().message;
    EXPECT_EQ(o->size(), 10u) << points << " points";
    auto half = occupy(line_strand({0.25, 0.5, 0.5}, {9.75, 0.5, 0.5}, points), 0.5, "test");
    EXPECT_EQ(half->size(), 20u);  // cells 0..19 of 0.5 cm
    // Negative coordinates: from -3.5 to 2.5 along y is cells -4 .. 2.
    auto neg = occupy(line_strand({0.1, -3.5, 0.1}, {0.1, 2.5, 0.1}, points), 1.0, "test");
    ASSERT_EQ(neg->size(), 7u);
    EXPECT_EQ(unpack_cell(neg->keys.front()), (std::array<std::int64_t, 3>{0, -4, 0}));
    EXPECT_EQ(unpack_cell(neg->keys.back()), (std::array<std::int64_t, 3>{0, 2, 0}));
    for (const auto& t : neg->tensor) {
      EXPECT_GT(t[1], 0.0f);  // all weight on yy
      EXPECT_EQ(t[0], 0.0f);
      EXPECT_EQ(t[3], 0.0f);
    }
  }
  // Through compare_strands: the counts are the same.
  const Strands s = line_strand({0.25, 0.5, 0.5}, {9.75, 0.5, 0.5}, 7);
  EXPECT_EQ(strands(s, s).truth_cells, 10);
}

TEST(CellOccupancy, DenseAndSortedMergesAgreeBitForBit) {
  const Strands h = random_hair(400, 20, 21);
  for (double cell : {1.0, 0.3}) {
    auto dense = occupy(h, cell, "test");
    auto sorted = occupy(h, cell, "test", /*max_dense_cells=*/0);
    ASSERT_TRUE(dense && sorted);
    ASSERT_GT(dense->size(), 50u);
    EXPECT_EQ(dense->keys, sorted->keys);
    EXPECT_EQ(dense->tensor, sorted->tensor);
    EXPECT_TRUE(std::is_sorted(dense->keys.begin(), dense->keys.end()));
    EXPECT_EQ(std::adjacent_find(dense->keys.begin(), dense->keys.end()), dense->keys.end());
  }
}

TEST(CompareStrands, SameNumbersForAnyThreadCount) {
  const Strands t = random_hair(500, 16, 31), r = random_hair(500, 16, 32);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const VolumeMetrics one = strands(t, r);
  // 2 threads prepare the two sets side by side, 4 one after the other: the same numbers.
  for (int n : {2, 4}) {
    omp_set_num_threads(n);
    const VolumeMetrics m = strands(t, r);
    EXPECT_EQ(one.occupancy_iou, m.occupancy_iou) << n << " threads";
    EXPECT_EQ(one.direction_error_deg, m.direction_error_deg);
    EXPECT_EQ(one.truth_to_rebuilt_cm, m.truth_to_rebuilt_cm);
    EXPECT_EQ(one.rebuilt_to_truth_cm, m.rebuilt_to_truth_cm);
    EXPECT_EQ(one.truth_to_rebuilt_p90_cm, m.truth_to_rebuilt_p90_cm);
  }
  omp_set_num_threads(threads);
}

TEST(CellOccupancy, PackedKeysRoundTripAndSortLikeTheirCells) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<std::int64_t> u(-kMaxCellIndex, kMaxCellIndex);
  for (int n = 0; n < 1000; ++n) {
    const std::array<std::int64_t, 3> a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
    EXPECT_EQ(unpack_cell(pack_cell(a[0], a[1], a[2])), a);
    EXPECT_EQ(pack_cell(a[0], a[1], a[2]) < pack_cell(b[0], b[1], b[2]), a < b);
  }
}

TEST(CellOccupancy, PrincipalAxisOfRandomTensorsIsTheLargestEigenvector) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    // An orthonormal basis (Gram-Schmidt) and eigenvalues l0 > l1 > l2 >= 0.
    glm::dvec3 e0 = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    glm::dvec3 e1 = glm::dvec3(g(rng), g(rng), g(rng));
    e1 = glm::normalize(e1 - glm::dot(e1, e0) * e0);
    const glm::dvec3 e2 = glm::cross(e0, e1);
    const double l2 = u(rng), l1 = l2 + 0.05 + u(rng), l0 = l1 + 0.05 + u(rng);
    std::array<float, 6> t{};
    const auto add = [&](const glm::dvec3& e, double l) {
      t[0] += float(l * e.x * e.x); t[1] += float(l * e.y * e.y); t[2] += float(l * e.z * e.z);
      t[3] += float(l * e.x * e.y); t[4] += float(l * e.x * e.z); t[5] += float(l * e.y * e.z);
    };
    add(e0, l0);
    add(e1, l1);
    add(e2, l2);
    const glm::dvec3 p = principal_axis(t);
    EXPECT_NEAR(glm::length(p), 1.0, 1e-9);
    EXPECT_GT(std::abs(glm::dot(p, e0)), 1.0 - 1e-5)
        << "n " << n << " eigenvalues " << l0 << " " << l1 << " " << l2;
  }
  EXPECT_EQ(principal_axis({}), glm::dvec3(1, 0, 0));
}

TEST(StrandDistance, IndexIsExactAgainstBruteForce) {
  Strands s = random_hair(150, 12, 5);
  // A very long segment and a zero-length one: neither may break the search bound.
  s = line_strand({-30, 0, 0}, {30, 25, 5}, 2, std::move(s));
  s.add_strand(std::vector<glm::vec3>{{3, 3, 3}, {3, 3, 3}}, std::vector<float>{0.01f, 0.01f});
  ASSERT_TRUE(validate(s));
  const SegmentIndex index = SegmentIndex::build(s);
  EXPECT_EQ(index.segment_count(), 150u * 11 + 2);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 3000; ++n) {
    const double reach = n < 2000 ? 20.0 : 200.0;  // inside the strands' box, and far outside
    const glm::dvec3 q(u(rng) * reach, 5 + u(rng) * reach, u(rng) * reach);
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < s.strand_count(); ++k) {
      const auto p = s.strand_positions(k);
      for (std::size_t i = 0; i + 1 < p.size(); ++i)
        brute = std::min(brute, point_segment_distance(q, glm::dvec3(p[i]), glm::dvec3(p[i + 1])));
    }
    ASSERT_EQ(index.distance(q), brute) << "query " << n << " at " << q.x << " " << q.y << " " << q.z;
  }
}

TEST(StrandDistance, ExactOnBucketFacesEdgesAndCorners) {
  // Axis-aligned strands on integer lattice lines, and queries exactly on bucket faces, edges
  // and corners (and a hair either side): where rounding decides which bucket a point is in.
  Strands s;
  for (int y = 0; y <= 6; y += 2)
    for (int z = 0; z <= 6; z += 3) s = line_strand({0, y, z}, {9, y, z}, 10, std::move(s));
  for (int x = 0; x <= 9; x += 3) s = line_strand({x, 0, 0}, {x, 6, 6}, 7, std::move(s));
  const SegmentIndex index = SegmentIndex::build(s, 2.0);
  const double h = index.bucket_size();
  const auto brute = [&](const glm::dvec3& q) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < s.strand_count(); ++k) {
      const auto p = s.strand_positions(k);
      for (std::size_t i = 0; i + 1 < p.size(); ++i)
        best = std::min(best, point_segment_distance(q, glm::dvec3(p[i]), glm::dvec3(p[i + 1])));
    }
    return best;
  };
  int n = 0;
  for (int i = -2; i <= int(9 / h) + 2; ++i)
    for (int j = -2; j <= int(6 / h) + 2; ++j)
      for (int k = -2; k <= int(6 / h) + 2; k += 2)
        for (double eps : {0.0, 1e-12, -1e-12}) {
          const glm::dvec3 q = glm::dvec3(i, j, k) * h + eps;
          ASSERT_EQ(index.distance(q), brute(q)) << q.x << " " << q.y << " " << q.z;
          ++n;
        }
  EXPECT_GT(n, 300);
}

TEST(StrandDistance, PointSegmentDistanceClampsToTheEnds) {
  const glm::dvec3 a(0, 0, 0), b(2, 0, 0);
  EXPECT_DOUBLE_EQ(point_segment_distance({1, 3, 0}, a, b), 3.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({-3, 4, 0}, a, b), 5.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({5, 0, 4}, a, b), 5.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({1, 1, 0}, a, a), std::sqrt(2.0));
}

TEST(StrandDistance, SamplesLieOnTheStrandsUniformlyByLength) {
  Strands s = line_strand({0, 0, 0}, {1, 0, 0}, 3);        // 1 cm
  s = line_strand({0, 5, 0}, {0, 5, 3}, 4, std::move(s));   // 3 cm
  const auto pts = sample_on_strands(s, 20000, 42);
  ASSERT_EQ(pts.size(), 20000u);
  int on_long = 0;
  for (const glm::dvec3& p : pts) {
    const bool first = p.y == 0.0 && p.z == 0.0 && p.x >= 0.0 && p.x <= 1.0;
    const bool second = p.x == 0.0 && p.y == 5.0 && p.z >= 0.0 && p.z <= 3.0;
    ASSERT_TRUE(first || second) << p.x << " " << p.y << " " << p.z;
    on_long += second ? 1 : 0;
  }
  EXPECT_NEAR(on_long / 20000.0, 0.75, 0.015);
  EXPECT_EQ(sample_on_strands(s, 100, 42), sample_on_strands(s, 100, 42));
  EXPECT_NE(sample_on_strands(s, 100, 42), sample_on_strands(s, 100, 43));
}

TEST(CompareStrands, SameSeedSameNumbers) {
  const Strands t = random_hair(200, 16, 1), r = random_hair(200, 16, 2);
  const VolumeMetrics a = strands(t, r), b = strands(t, r);
  EXPECT_EQ(a.truth_to_rebuilt_cm, b.truth_to_rebuilt_cm);
  EXPECT_EQ(a.rebuilt_to_truth_cm, b.rebuilt_to_truth_cm);
  EXPECT_EQ(a.direction_error_deg, b.direction_error_deg);
  VolumeCompareParams other;
  other.seed = 99;
  const VolumeMetrics c = strands(t, r, other);
  EXPECT_NE(a.truth_to_rebuilt_cm, c.truth_to_rebuilt_cm);
  EXPECT_NEAR(a.truth_to_rebuilt_cm, c.truth_to_rebuilt_cm, 0.05 * a.truth_to_rebuilt_cm);
  EXPECT_EQ(a.occupancy_iou, c.occupancy_iou);  // occupancy does not sample
}

TEST(CompareStrands, BadInputNamesTheProblem) {
  const Strands ok = curtain(2, 2, 3.0);
  const auto expect_bad = [](const Result<VolumeMetrics>& m, const std::string& word) {
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().kind, ErrorKind::BadInput);
    EXPECT_NE(m.error().message.find(word), std::string::npos) << m.error().message;
  };
  expect_bad(compare_strands(Strands{}, ok), "truth");
  expect_bad(compare_strands(ok, Strands{}), "rebuilt");
  Strands one_point = ok;
  one_point.add_strand(std::vector<glm::vec3>{{0, 0, 0}}, std::vector<float>{0.01f});
  expect_bad(compare_strands(ok, one_point), "rebuilt");
  Strands nan = ok;
  nan.positions[3].y = std::numeric_limits<float>::quiet_NaN();
  expect_bad(compare_strands(nan, ok), "truth");
  Strands short_positions = ok;
  short_positions.positions.pop_back();
  expect_bad(compare_strands(ok, short_positions), "offsets");
  // Radii are not read: a set without them is compared.
  Strands no_radius = ok;
  no_radius.radius.clear();
  EXPECT_TRUE(compare_strands(no_radius, ok));
  for (double cell : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    VolumeCompareParams p;
    p.cell = cell;
    expect_bad(compare_strands(ok, ok, p), "cell");
  }
  VolumeCompareParams p;
  p.distance_samples = 0;
  expect_bad(compare_strands(ok, ok, p), "distance_samples");
  p = {};
  p.cell = 1e-9;  // a lattice too fine to index the strands
  expect_bad(compare_strands(ok, ok, p), "cell");
}

}  // namespace
}  // namespace coif::fidelity
