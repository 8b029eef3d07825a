#pragma once
// Small polyline helpers every styling tool shares: arc length, evaluation of a point attribute
// at an arc length, resampling by arc length, and the "patch" that rebuilds a Strands object in
// which some strands got a new point count while the others are copied bit for bit.
//
// Arc lengths are accumulated in double (a 64-point strand of floats loses ~1e-7 relative per
// step otherwise); positions stay float as in coif::Strands.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/growth/strands.h"

namespace coif::styling {

/// Cumulative arc length of a polyline: r_s.size() == points.size(), r_s[0] = 0,
/// r_s[k] = r_s[k-1] + |p_k - p_{k-1}| (cm).
void arc_lengths(std::span<const glm::vec3> points, std::vector<double>& r_s);
/// Total arc length of a polyline, cm.
double polyline_length(std::span<const glm::vec3> points);

/// Segment index k and fraction f in [0, 1] such that arc length `at` lies at
/// (1 - f) * s[k] + f * s[k+1]; `at` is clamped to [0, s.back()]. s: cumulative arc lengths of a
/// polyline with >= 2 points.
struct SegmentPos {
  std::size_t k;
  double f;
};
SegmentPos locate(std::span<const double> s, double at);

/// Piecewise-linear value of a per-point attribute at arc length `at` (clamped).
glm::dvec3 value_at(std::span<const glm::vec3> values, std::span<const double> s, double at);
double value_at(std::span<const float> values, std::span<const double> s, double at);

/// n >= 2 points evenly spaced by arc length along `points` (first and last points copied
/// exactly). A zero-length polyline gives n copies of its first point.
void resample_polyline(std::span<const glm::vec3> points, int n, std::vector<glm::vec3>& r_out);

/// New contents of one strand: positions (>= 2), radius (as many) and colour (as many, or empty
/// when the Strands have no colour).
struct StrandPatch {
  std::vector<glm::vec3> positions;
  std::vector<float> radius;
  std::vector<glm::vec3> color;
};

/// Re-samples the per-point attributes of strand `strand` of `in` (radius, colour) at the
/// normalised arc lengths t_k in [0, 1] of the new points (t = s / length): the root keeps its
/// radius and the tip its tip radius whatever the new length, which is what "tapered
/// consistently after cut / extend / curl" means throughout this library.
void retaper(const Strands& in, std::size_t strand, std::span<const double> t, StrandPatch& r_patch);

/// A Strands object equal to `in` except that every strand i with patches[i] non-empty
/// (positions non-empty) takes that patch's contents. patches.size() == in.strand_count().
/// Untouched strands are copied bit for bit.
Strands assemble(const Strands& in, const std::vector<StrandPatch>& patches);

}  // namespace coif::styling
