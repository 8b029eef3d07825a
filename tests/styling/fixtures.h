#pragma once
// Strands for the styling tests, made without the growth stage: analytic strands hanging from a
// sphere, straight strands hanging from a plane, and strands grown by the growth stage's rule
// (growth::StrandGrower) on the canonical head through a synthetic "hair falls outwards then
// down" field instead of a solved one.
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/field/orientation_field.h"
#include "coif/growth/strands.h"
#include "coif/head/head_model.h"
#include "coif/growth/grow.h"
#include "coif/volume/head_body.h"
#include "coif/volume/volume.h"
#include "coif/styling/context.h"
#include "coif/styling/random.h"
#include "coif/styling/selection.h"
#include "coif/styling/strand_ops.h"

namespace coif::test {

/// `count` smooth strands of `points` points rooted on the upper half of a sphere (centre 0,
/// radius 10 cm): they leave along the normal and bend down under "gravity" over ~3 cm, with
/// lengths 15..25 cm.
inline Strands hanging_strands(int count, int points, std::uint64_t seed = 7, bool color = false) {
  Strands s;
  for (int i = 0; i < count; ++i) {
    const double z = 0.1 + 0.85 * styling::uniform01(seed, std::uint64_t(i), 0);  // cos(polar)
    const double phi = 2.0 * std::numbers::pi * styling::uniform01(seed, std::uint64_t(i), 1);
    const double rr = std::sqrt(1.0 - z * z);
    const glm::dvec3 n(rr * std::cos(phi), z, rr * std::sin(phi));
    const double length = 15.0 + 10.0 * styling::uniform01(seed, std::uint64_t(i), 2);
    std::vector<glm::vec3> path;
    glm::dvec3 p = 10.0 * n;
    path.push_back(glm::vec3(p));
    const int steps = 400;
    for (int k = 1; k <= steps; ++k) {
      const double sarc = length * (k - 0.5) / steps;
      const double a = std::exp(-sarc / 3.0);
      const glm::dvec3 d = glm::normalize(n * a + glm::dvec3(0.0, -1.0, 0.0) * (1.0 - a));
      p += d * (length / steps);
      path.push_back(glm::vec3(p));
    }
    std::vector<glm::vec3> pts;
    styling::resample_polyline(path, points, pts);
    std::vector<float> rad(static_cast<std::size_t>(points));
    std::vector<glm::vec3> col;
    for (int k = 0; k < points; ++k) {
      rad[std::size_t(k)] = float(0.006 - 0.004 * k / (points - 1));
      if (color) col.push_back(glm::vec3(float(k) / float(points - 1), 0.5f, float(i % 7) / 7.0f));
    }
    s.add_strand(pts, rad, col);
  }
  return s;
}

/// Straight strands hanging down (-y) from roots on a 1 cm grid in the plane y = 0.
inline Strands straight_strands(int count, int points, double length) {
  Strands s;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 root(float(i % 10), 0.0f, float(i / 10));
    std::vector<glm::vec3> pts;
    std::vector<float> rad;
    for (int k = 0; k < points; ++k) {
      pts.push_back(root + glm::vec3(0.0f, -float(length * k / (points - 1)), 0.0f));
      rad.push_back(float(0.006 - 0.004 * k / (points - 1)));
    }
    s.add_strand(pts, rad);
  }
  return s;
}

inline const head::HeadModel& canonical_head() {
  static std::unique_ptr<head::HeadModel> h = [] {
    auto r = head::HeadModel::canonical();
    if (!r) throw std::runtime_error(r.error().message);
    return std::make_unique<head::HeadModel>(std::move(*r));
  }();
  return *h;
}

/// The canonical head's volume: its box + 5 cm, 1 cm cells, cells inside the head removed.
inline const volume::Volume& head_volume() {
  static std::unique_ptr<volume::Volume> v = [] {
    const head::HeadModel& h = canonical_head();
    volume::VolumeSpec spec;
    spec.box_min = h.bounds_min() - 5.0;
    spec.box_max = h.bounds_max() + 5.0;
    spec.cell_size = 1.0;
    const volume::HeadBody body(h);
    auto r = volume::make_volume(spec, &body);
    if (!r) throw std::runtime_error(r.error().message);
    return std::make_unique<volume::Volume>(std::move(*r));
  }();
  return *v;
}

/// A field on head_volume()'s grid: outwards from the scalp centre near the head, turning to
/// straight down ~4 cm out.
inline const field::OrientationField& head_field() {
  static std::unique_ptr<field::OrientationField> f = [] {
    const head::HeadModel& h = canonical_head();
    auto out = std::make_unique<field::OrientationField>();
    out->grid = head_volume().grid;
    const glm::dvec3 c = h.scalp_center();
    out->direction.resize(std::size_t(out->grid.count()));
    out->own.assign(std::size_t(out->grid.count()), 1);
    for (std::int64_t i = 0; i < out->grid.count(); ++i) {
      const glm::dvec3 p = out->grid.center(out->grid.coords(i));
      const glm::dvec3 d = p - c;
      const double r = glm::length(d);
      const double a = 3.0 * std::exp(-std::max(0.0, r - 10.0) / 2.0);
      const glm::dvec3 v = (r > 1e-9 ? d / r : glm::dvec3(0, 1, 0)) * a + glm::dvec3(0.0, -1.0, 0.0);
      out->direction[std::size_t(i)] = glm::vec3(glm::normalize(v + glm::dvec3(1e-3, 0, 0)));
    }
    return out;
  }();
  return *f;
}

/// The context the tools get in the pipeline, on the test head, volume and field.
inline styling::ToolContext head_context() {
  styling::ToolContext ctx;
  ctx.head = &canonical_head();
  ctx.field = &head_field();
  ctx.volume = &head_volume();
  return ctx;
}

/// Strands grown on the canonical head from a jittered uv grid (about `count` of them).
inline Strands head_strands(int count, int points, double length = 20.0) {
  const head::HeadModel& h = canonical_head();
  Strands s;
  const int side = int(std::ceil(std::sqrt(double(count))));
  growth::GrowOptions g;
  g.length = length;
  g.points_per_strand = points;
  g.sampling = growth::FieldSampling::Trilinear;
  auto grower = growth::StrandGrower::create(h, head_volume(), head_field(), g);
  if (!grower) throw std::runtime_error(grower.error().message);
  for (int i = 0; i < side * side && int(s.strand_count()) < count; ++i) {
    const glm::dvec2 uv((i % side + 0.5 + 0.4 * (styling::uniform01(3, i, 0) - 0.5)) / side,
                        (i / side + 0.5 + 0.4 * (styling::uniform01(3, i, 1) - 0.5)) / side * 0.95);
    const auto sp = h.uv_to_scalp(uv);
    if (!sp) continue;
    const auto st = grower->grow(growth::Follicle{uv, sp->point, sp->normal}, length);
    if (st) s.add_strand(st->points, st->radius);
  }
  return s;
}

inline bool same_strand(const Strands& a, std::size_t i, const Strands& b, std::size_t j) {
  if (a.points_in(i) != b.points_in(j)) return false;
  const std::size_t n = a.points_in(i);
  if (std::memcmp(a.positions.data() + a.offsets[i], b.positions.data() + b.offsets[j], n * sizeof(glm::vec3)) != 0)
    return false;
  if (std::memcmp(a.radius.data() + a.offsets[i], b.radius.data() + b.offsets[j], n * sizeof(float)) != 0) return false;
  if (!a.color.empty() &&
      std::memcmp(a.color.data() + a.offsets[i], b.color.data() + b.offsets[j], n * sizeof(glm::vec3)) != 0)
    return false;
  return true;
}

inline bool identical(const Strands& a, const Strands& b) {
  return a.offsets == b.offsets && a.positions == b.positions && a.radius == b.radius && a.color == b.color;
}

/// Checks shared by every tool that keeps the strand count: valid, finite, roots fixed,
/// unselected strands bit for bit.
inline void expect_common(const Strands& before, const Strands& after, const styling::Mask& mask) {
  ASSERT_TRUE(validate(after)) << validate(after).error().message;
  ASSERT_EQ(before.strand_count(), after.strand_count());
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    EXPECT_EQ(before.positions[before.offsets[i]], after.positions[after.offsets[i]]) << "root of strand " << i;
    if (!mask[i]) {
      EXPECT_TRUE(same_strand(before, i, after, i)) << "unselected strand " << i << " changed";
    }
  }
}

/// Every other strand.
inline styling::Mask half_mask(const Strands& s) {
  styling::Mask m(s.strand_count());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = i % 2 == 0;
  return m;
}

}  // namespace coif::test
