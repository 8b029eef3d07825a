#include "coif/volume/voxelize.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "coif/volume/triangle_box.h"

namespace coif::volume {
namespace {

Volume empty_volume(glm::dvec3 lo, glm::dvec3 hi, double cell) {
  VolumeSpec spec{lo, hi, cell};
  auto v = make_volume(spec, nullptr);
  EXPECT_TRUE(v.has_value());
  return std::move(*v);
}

// A triangle in the plane z = 0.5 of a [0, 4]^3 box of 1 cm cells with corners (0.2, 0.2),
// (3.7, 0.2), (0.2, 3.7): cell [i, i+1] x [j, j+1] of layer k = 0 meets it iff
// max(i, 0.2) + max(j, 0.2) <= 3.9, i.e. i + j <= 3 (10 cells); no other layer holds z = 0.5.
TEST(Voxelize, KnownTriangleMarksExactlyTheCellsItOverlaps) {
  Volume v = empty_volume({0, 0, 0}, {4, 4, 4}, 1.0);
  const std::vector<glm::dvec3> p = {{0.2, 0.2, 0.5}, {3.7, 0.2, 0.5}, {0.2, 3.7, 0.5}};
  const std::vector<glm::ivec3> t = {{0, 1, 2}};
  const std::vector<glm::dvec3> f = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
  const SurfaceView s{p, t, f};
  auto stats = voxelize_surfaces(v, std::span(&s, 1));
  ASSERT_TRUE(stats.has_value()) << stats.error().message;
  int marked = 0;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const bool is_surface = v.kind[v.grid.index(i, j, k)] == CellKind::Surface;
        const bool expected = k == 0 && i + j <= 3;
        EXPECT_EQ(is_surface, expected) << i << " " << j << " " << k;
        marked += is_surface;
        if (is_surface) {
          EXPECT_NEAR(v.direction[v.grid.index(i, j, k)].x, 1.0f, 1e-6f);
        }
      }
  EXPECT_EQ(marked, 10);
  EXPECT_EQ(stats->cells, 10);
}

// Two triangles with different flows sharing a cell: the cell's flow is the clipped-area
// weighted mean, the cell entirely on one side takes that side's flow.
TEST(Voxelize, FlowIsTheClippedAreaWeightedMean) {
  Volume v = empty_volume({0, 0, 0}, {2, 1, 1}, 1.0);
  // In z = 0.5: A reaches 1/12 cm^2 into cell 1, B lies wholly in it (1/4 cm^2).
  const std::vector<glm::dvec3> p = {{0, 0, 0.5}, {1.5, 0, 0.5}, {0, 1, 0.5},   // A
                                     {1.5, 0, 0.5}, {2, 0, 0.5}, {2, 1, 0.5}};  // B
  const std::vector<glm::ivec3> t = {{0, 1, 2}, {3, 4, 5}};
  const std::vector<glm::dvec3> f = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0},
                                     {0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
  const SurfaceView s{p, t, f};
  ASSERT_TRUE(voxelize_surfaces(v, std::span(&s, 1)).has_value());
  const glm::dvec3 lo1(1, 0, 0), hi1(2, 1, 1);
  const double a_area = clipped_triangle_area(lo1, hi1, p[0], p[1], p[2], nullptr);
  const double b_area = clipped_triangle_area(lo1, hi1, p[3], p[4], p[5], nullptr);
  ASSERT_NEAR(a_area, 1.0 / 12, 1e-12);
  ASSERT_NEAR(b_area, 0.25, 1e-12);
  const glm::dvec3 expected = glm::normalize(glm::dvec3(a_area, b_area, 0));
  const glm::vec3 got = v.direction[v.grid.index(1, 0, 0)];
  EXPECT_NEAR(got.x, expected.x, 1e-6);
  EXPECT_NEAR(got.y, expected.y, 1e-6);
  // Cell 0 sees only triangle A (B starts at x = 1.5).
  EXPECT_NEAR(v.direction[v.grid.index(0, 0, 0)].x, 1.0f, 1e-6f);
}

TEST(Voxelize, SurfacesSkipBodyCellsAndKeepDeletedOnesUnderTheMark) {
  Volume v = empty_volume({0, 0, 0}, {3, 1, 1}, 1.0);
  v.kind[0] = CellKind::Body;
  v.marks[1] |= kDeleted;
  const std::vector<glm::dvec3> p = {{0, 0, 0.5}, {3, 0, 0.5}, {0, 1, 0.5}, {3, 1, 0.5}};
  const std::vector<glm::ivec3> t = {{0, 1, 2}, {1, 3, 2}};
  const std::vector<glm::dvec3> f(4, glm::dvec3(0, 0, 2));
  const SurfaceView s{p, t, f};
  auto stats = voxelize_surfaces(v, std::span(&s, 1));
  ASSERT_TRUE(stats.has_value());
  EXPECT_EQ(v.kind[0], CellKind::Body);
  EXPECT_EQ(v.kind[1], CellKind::Surface);
  EXPECT_TRUE(v.removed(1));
  EXPECT_FALSE(v.constrained(1));
  EXPECT_TRUE(v.constrained(2));
  EXPECT_EQ(stats->skipped_removed, 2);
}

TEST(Voxelize, RefusesBadSurfaces) {
  Volume v = empty_volume({0, 0, 0}, {2, 2, 2}, 1.0);
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::ivec3> bad_t = {{0, 1, 3}};
  const std::vector<glm::dvec3> f(3, glm::dvec3(1, 0, 0));
  SurfaceView s{p, bad_t, f};
  auto r = voxelize_surfaces(v, std::span(&s, 1));
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("triangle 0 names vertex 3"), std::string::npos)
      << r.error().message;
  const std::vector<glm::ivec3> t = {{0, 1, 2}};
  const std::vector<glm::dvec3> short_f(2, glm::dvec3(1, 0, 0));
  s = {p, t, short_f};
  r = voxelize_surfaces(v, std::span(&s, 1));
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("one vector per vertex"), std::string::npos);
  std::vector<glm::dvec3> nan_p = p;
  nan_p[1].y = NAN;
  s = {nan_p, t, f};
  EXPECT_FALSE(voxelize_surfaces(v, std::span(&s, 1)).has_value());
}

}  // namespace
}  // namespace coif::volume
