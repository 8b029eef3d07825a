#include "coif/field/orientation_field.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace coif::field {
namespace {

// 4 x 1 x 1 cells of 1 cm from the origin: +x, +y, +y, -z.
OrientationField strip() {
  OrientationField f;
  f.grid.origin = glm::dvec3(0.0);
  f.grid.cell = 1.0;
  f.grid.dims = {4, 1, 1};
  f.direction = {{1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, -1}};
  f.own = {1, 1, 0, 1};
  return f;
}

TEST(OrientationField, TrilinearSampleInterpolatesBetweenCentres) {
  const OrientationField f = strip();
  // At a centre: that cell's vector.
  const glm::dvec3 a = sample(f, {0.5, 0.5, 0.5});
  EXPECT_NEAR(a.x, 1.0, 1e-12);
  // Halfway between cells 0 and 1: their normalised mean.
  const glm::dvec3 b = sample(f, {1.0, 0.5, 0.5});
  EXPECT_NEAR(b.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(b.y, std::sqrt(0.5), 1e-12);
  // A quarter of the way: weights 3/4, 1/4 before normalising.
  const glm::dvec3 c = sample(f, {0.75, 0.5, 0.5});
  EXPECT_NEAR(c.y / c.x, 1.0 / 3.0, 1e-12);
  // Outside the box: clamped to the nearest centres.
  const glm::dvec3 d = sample(f, {-5.0, 7.0, -3.0});
  EXPECT_NEAR(d.x, 1.0, 1e-12);
  const glm::dvec3 e = sample(f, {10.0, 0.5, 0.5});
  EXPECT_NEAR(e.z, -1.0, 1e-12);
  EXPECT_NEAR(glm::length(sample(f, {2.2, 0.3, 0.9})), 1.0, 1e-12);
}

TEST(OrientationField, OpposedVectorsFallBackToTheContainingCell) {
  OrientationField f = strip();
  f.direction[1] = {-1, 0, 0};
  const glm::dvec3 s = sample(f, {1.0, 0.5, 0.5});  // the sum cancels exactly
  EXPECT_NEAR(glm::length(s), 1.0, 1e-12);
  EXPECT_NEAR(s.x, -1.0, 1e-12);                    // cell_of(1.0) is cell 1
}

TEST(OrientationField, NeighbourhoodAverageUsesOnlyOwnDirectionsWithGaussianWeights) {
  const OrientationField f = strip();
  // Around cell 1: cells 0, 1, 3 are own... cell 2 is not (filled), cell 3 is two cells away.
  const glm::dvec3 p(1.5, 0.5, 0.5);
  const glm::dvec3 s = sample_neighbourhood(f, p);
  const double w0 = std::exp(-1.0), w1 = 1.0;  // distances 1 and 0 (cells 0 and 1)
  const glm::dvec3 want = glm::normalize(glm::dvec3(w0, w1, 0));
  EXPECT_NEAR(s.x, want.x, 1e-12);
  EXPECT_NEAR(s.y, want.y, 1e-12);
  EXPECT_NEAR(s.z, 0.0, 1e-12);
  // Around cell 2 (not own): cells 1 and 3 at distance 1 each.
  const glm::dvec3 t = sample_neighbourhood(f, {2.5, 0.5, 0.5});
  EXPECT_NEAR(t.y, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(t.z, -std::sqrt(0.5), 1e-12);
}

}  // namespace
}  // namespace coif::field
