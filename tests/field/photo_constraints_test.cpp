// The photos' targets on the visible layer (field/photo_constraints.h), on a synthetic hull: a
// sphere of hair (cells outside it carved) whose known field swirls about a tilted axis, seen by
// orthographic cameras whose "photos" are that field projected, pixel by pixel, from the sphere's
// visible surface.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include "coif/field/photo_constraints.h"

namespace coif::field {
namespace {

using volume::Volume;

constexpr double kRadius = 10.0;
constexpr double kPxPerCm = 10.0;
constexpr int kPhoto = 300;   // 30 cm at 10 px/cm

glm::dvec3 known_direction(const glm::dvec3& p) {
  // Tangent to spheres about the origin (cross with the position), never zero on the surface
  // away from the axis' two poles, which the tilt keeps off the views' centres.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 1.0, 0.4));
  const glm::dvec3 d = glm::cross(axis, p);
  const double l = glm::length(d);
  return l > 1e-9 ? d / l : glm::dvec3(0.0);
}

Volume sphere_volume() {
  auto v = volume::make_volume({glm::dvec3(-15.0), glm::dvec3(15.0), 1.0}, nullptr);
  EXPECT_TRUE(v.has_value());
  Volume out = std::move(*v);
  for (std::int64_t i = 0; i < out.grid.count(); ++i)
    if (glm::length(out.grid.center(out.grid.coords(i))) > kRadius)
      out.marks[i] |= volume::kCarved;
  return out;
}

struct Photo {
  PhotoView view;
  std::vector<float> angle, confidence;
  std::vector<std::uint8_t> mask;
};

// An orthographic camera with image right `right`, up `up` and toward = right x up: pixel
// (x, y) = (kPxPerCm * u + kPhoto / 2, -kPxPerCm * v + kPhoto / 2).
Photo make_photo(const glm::dvec3& right, const glm::dvec3& up, float confidence = 0.8f) {
  Photo ph;
  PhotoView& pv = ph.view;
  pv.to_x = kPxPerCm * right;
  pv.to_y = -kPxPerCm * up;
  pv.offset = glm::dvec2(kPhoto / 2.0);
  pv.toward = glm::cross(right, up);
  pv.width = pv.height = kPhoto;
  const size_t n = size_t(kPhoto) * kPhoto;
  ph.angle.assign(n, 0.0f);
  ph.confidence.assign(n, 0.0f);
  ph.mask.assign(n, 0);
  for (int y = 0; y < kPhoto; ++y)
    for (int x = 0; x < kPhoto; ++x) {
      const double u = (x + 0.5 - kPhoto / 2.0) / kPxPerCm, v = -(y + 0.5 - kPhoto / 2.0) / kPxPerCm;
      const double rr = u * u + v * v;
      if (rr >= kRadius * kRadius) continue;
      const glm::dvec3 p = u * right + v * up + std::sqrt(kRadius * kRadius - rr) * pv.toward;
      const glm::dvec3 d = known_direction(p);
      const double dx = glm::dot(pv.to_x, d), dy = glm::dot(pv.to_y, d);
      if (std::hypot(dx, dy) < 1e-6) continue;
      double a = std::atan2(dy, dx);
      if (a < 0) a += std::numbers::pi;
      if (a >= std::numbers::pi) a -= std::numbers::pi;
      const size_t i = size_t(y) * kPhoto + size_t(x);
      ph.angle[i] = float(a);
      ph.confidence[i] = confidence;
      ph.mask[i] = 1;
    }
  pv.angle = ph.angle;
  pv.confidence = ph.confidence;
  pv.mask = ph.mask;
  pv.name = "test view";
  return ph;
}

// Sign-free angle between the image projections of two world directions, degrees.
double image_angle_deg(const PhotoView& pv, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec2 pa(glm::dot(pv.to_x, a), glm::dot(pv.to_y, a));
  const glm::dvec2 pb(glm::dot(pv.to_x, b), glm::dot(pv.to_y, b));
  const double c = std::abs(glm::dot(pa, pb)) / (glm::length(pa) * glm::length(pb));
  return std::acos(std::min(1.0, c)) * 180.0 / std::numbers::pi;
}

TEST(PhotoConstraints, TargetsProjectOntoThePhotosOrientationOnTheVisibleLayer) {
  const Volume v = sphere_volume();
  const Photo front = make_photo({1, 0, 0}, {0, 1, 0});
  PhotoConstraintStats st;
  auto t = photo_constraints(v, std::span(&front.view, 1), nullptr, {}, &st);
  ASSERT_TRUE(t.has_value()) << t.error().message;
  ASSERT_GT(t->size(), 200u);   // about pi 10^2 cells face the camera
  EXPECT_EQ(st.cells, std::int64_t(t->size()));
  double sum = 0, tangent = 0;
  int counted = 0;
  for (size_t q = 0; q < t->size(); ++q) {
    const glm::ivec3 c = v.grid.coords(t->cells[q]);
    const glm::dvec3 p = v.grid.center(c);
    ASSERT_TRUE(v.unknown(t->cells[q]));
    // The layer the camera sees: on the near half, next to a carved cell on the camera side.
    EXPECT_GT(p.z, 0.0) << "cell " << c.x << "," << c.y << "," << c.z;
    EXPECT_TRUE(v.wall(v.grid.index(c + glm::ivec3(0, 0, 1))));
    const glm::dvec3 d(t->direction[q]);
    ASSERT_NEAR(glm::length(d), 1.0, 1e-5);
    EXPECT_GT(t->weight[q], 0.0f);
    EXPECT_LE(t->weight[q], 0.8f + 1e-6f);   // confidence 0.8 times weight 1
    const glm::dvec3 truth = known_direction(p);
    if (glm::length(glm::dvec2(truth.x, truth.y)) < 0.3) continue;   // nearly along the view
    sum += image_angle_deg(front.view, d, truth);
    // In the sphere's tangent plane (the voxel normal is a 26-neighbour estimate).
    tangent += std::abs(glm::dot(d, glm::normalize(p)));
    ++counted;
  }
  ASSERT_GT(counted, 100);
  EXPECT_LT(sum / counted, 4.0) << "mean image-angle error, degrees";
  EXPECT_LT(tangent / counted, 0.3) << "mean |cos| to the sphere's normal";
  // Without a prior the sign follows gravity where the line is clearly not level.
  for (const glm::vec3& d : t->direction) {
    if (std::abs(d.y) >= 0.5f) EXPECT_LT(d.y, 0.0f);
  }
  // Where gravity cannot tell (level lines), the sign is carried across the layer: neighbouring
  // targets do not flip against each other (the swirl turns smoothly; a flip would cancel).
  std::map<std::int64_t, glm::vec3> by_cell;
  for (size_t q = 0; q < t->size(); ++q) by_cell[t->cells[q]] = t->direction[q];
  int pairs = 0, flips = 0;
  for (const auto& [cell, d] : by_cell)
    for (std::int64_t o : {std::int64_t(1), std::int64_t(v.grid.dims.x)}) {
      const auto it = by_cell.find(cell + o);
      if (it == by_cell.end()) continue;
      ++pairs;
      if (glm::dot(d, it->second) < -0.2f) ++flips;
    }
  ASSERT_GT(pairs, 200);
  EXPECT_LE(flips, pairs / 50) << flips << " of " << pairs << " neighbouring targets flip";
}

TEST(PhotoConstraints, SignFollowsThePriorAndTwoViewsCombine) {
  const Volume v = sphere_volume();
  const Photo photos[2] = {make_photo({1, 0, 0}, {0, 1, 0}), make_photo({0, 0, -1}, {0, 1, 0})};
  const PhotoView views[2] = {photos[0].view, photos[1].view};
  OrientationField prior;
  prior.grid = v.grid;
  prior.direction.resize(size_t(v.grid.count()));
  prior.own.assign(size_t(v.grid.count()), 1);
  for (std::int64_t i = 0; i < v.grid.count(); ++i)
    prior.direction[size_t(i)] = glm::vec3(known_direction(v.grid.center(v.grid.coords(i))));
  PhotoConstraintStats st;
  auto t = photo_constraints(v, views, &prior, {}, &st);
  ASSERT_TRUE(t.has_value()) << t.error().message;
  ASSERT_EQ(st.per_view_cells.size(), 2u);
  EXPECT_GT(st.per_view_cells[0], 200);
  EXPECT_GT(st.per_view_cells[1], 200);
  EXPECT_GT(st.shared, 10) << "cells near x = z > 0 are seen from the front and the left";
  EXPECT_LT(st.cells, st.per_view_cells[0] + st.per_view_cells[1]);
  int agree = 0, shared_heavier = 0;
  for (size_t q = 0; q < t->size(); ++q) {
    const glm::dvec3 truth = known_direction(v.grid.center(v.grid.coords(t->cells[q])));
    if (glm::dot(glm::dvec3(t->direction[q]), truth) > 0) ++agree;
    if (t->weight[q] > 0.8f + 1e-5f) ++shared_heavier;
  }
  EXPECT_EQ(agree, int(t->size())) << "every target takes the prior's sign";
  EXPECT_GT(shared_heavier, 0) << "two agreeing views weigh more than one";
}

TEST(PhotoConstraints, WeightZeroLowConfidenceAndBadViews) {
  const Volume v = sphere_volume();
  Photo p = make_photo({1, 0, 0}, {0, 1, 0});
  p.view.weight = 0;
  auto none = photo_constraints(v, std::span(&p.view, 1), nullptr);
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->empty());
  // Weight scales every target's weight.
  p.view.weight = 2.5;
  auto heavy = photo_constraints(v, std::span(&p.view, 1), nullptr);
  p.view.weight = 1.0;
  auto light = photo_constraints(v, std::span(&p.view, 1), nullptr);
  ASSERT_TRUE(heavy.has_value() && light.has_value());
  ASSERT_EQ(heavy->size(), light->size());
  for (size_t q = 0; q < heavy->size(); ++q)
    EXPECT_NEAR(heavy->weight[q], 2.5f * light->weight[q], 1e-5f);
  // Below the confidence threshold the photo says nothing.
  const Photo dim = make_photo({1, 0, 0}, {0, 1, 0}, 0.1f);
  auto low = photo_constraints(v, std::span(&dim.view, 1), nullptr);
  ASSERT_TRUE(low.has_value());
  EXPECT_TRUE(low->empty());
  // Arrays of the wrong size are refused, naming the view.
  PhotoView bad = p.view;
  bad.mask = bad.mask.subspan(1);
  auto r = photo_constraints(v, std::span(&bad, 1), nullptr);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("test view"), std::string::npos) << r.error().message;
  bad = p.view;
  bad.weight = -1;
  EXPECT_FALSE(photo_constraints(v, std::span(&bad, 1), nullptr).has_value());
}

// End to end on the hull: the photo's targets turn the solved field toward the known one on the
// visible layer, more with a larger photo weight.
TEST(PhotoConstraints, ScreenedSolveFollowsThePhotoOnTheVisibleLayer) {
  Volume v = sphere_volume();
  // A "scalp" of hard data: a cap of cells at the top held straight down.
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const glm::dvec3 c = v.grid.center(v.grid.coords(i));
    if (v.unknown(i) && c.y > 7.0) {
      v.kind[i] = volume::CellKind::Scalp;
      v.direction[i] = glm::vec3(0, -1, 0);
    }
  }
  const Photo front = make_photo({1, 0, 0}, {0, 1, 0});
  auto error_at_targets = [&](double weight) {
    PhotoView pv = front.view;
    pv.weight = weight;
    auto t = photo_constraints(v, std::span(&pv, 1), nullptr);
    EXPECT_TRUE(t.has_value());
    auto f = solve_field(v, &*t);
    EXPECT_TRUE(f.has_value());
    double sum = 0;
    int n = 0;
    auto probe = photo_constraints(v, std::span(&front.view, 1), nullptr);
    for (std::int64_t cell : probe->cells) {
      const glm::dvec3 p = v.grid.center(v.grid.coords(cell));
      const glm::dvec3 truth = known_direction(p);
      if (glm::length(glm::dvec2(truth.x, truth.y)) < 0.3) continue;
      sum += image_angle_deg(front.view, glm::dvec3(f->direction[size_t(cell)]), truth);
      ++n;
    }
    return sum / n;
  };
  const double none = error_at_targets(0.0), some = error_at_targets(0.5),
               strong = error_at_targets(4.0);
  EXPECT_GT(none, 20.0) << "the cap alone points everything down";
  EXPECT_LT(some, none);
  EXPECT_LT(strong, some);
  EXPECT_LT(strong, 8.0);
}

}  // namespace
}  // namespace coif::field
