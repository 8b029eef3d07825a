#pragma once
// Piecewise cubic Hermite curves in 2D (photo pixels or head-view cm) and 3D (world cm): the
// one representation every spline kind of the sketch stage is converted to (Hermite strokes
// with field tangents, centripetal Catmull-Rom, lifted 3D strokes), with evaluation, arc length
// and uniform arc-length resampling.
//
// Segment i (0 <= i < #P - 1) runs from points[i] to points[i + 1] over a local parameter
// t in [0, 1]:
//   C_i(t) = h00(t) P_i + h10(t) M_i + h01(t) P_{i+1} + h11(t) N_i
// with the cubic Hermite basis h00 = 2t^3 - 3t^2 + 1, h10 = t^3 - 2t^2 + t, h01 = -2t^3 + 3t^2,
// h11 = t^3 - t^2, where M_i = out_tangents[i] = C_i'(0) and N_i = in_tangents[i] = C_i'(1)
// (derivatives per unit of t, so in the points' own units). Keeping the two tangents of a knot
// separate lets non-uniform parameterisations (centripetal Catmull-Rom) be stored exactly; the
// curve is C1 where N_{i-1} = M_i, G1 where they are parallel.
//
// The global parameter s in [0, #P - 1] names segment floor(s) at t = s - floor(s).
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace coif::sketch {

template <class V>
struct CubicSpline {
  std::vector<V> points;        ///< #P >= 2 knots the curve passes through
  std::vector<V> out_tangents;  ///< #P - 1: C_i'(0) of segment i
  std::vector<V> in_tangents;   ///< #P - 1: C_i'(1) of segment i

  std::size_t segments() const { return points.size() < 2 ? 0 : points.size() - 1; }
};

using Spline2 = CubicSpline<glm::dvec2>;
using Spline3 = CubicSpline<glm::dvec3>;

/// C(s) for the global parameter s, clamped to [0, #P - 1].
template <class V> V evaluate(const CubicSpline<V>& c, double s);
/// dC/ds at s (per unit of the global parameter, i.e. of the local t).
template <class V> V derivative(const CubicSpline<V>& c, double s);

/// Arc length of each segment (#P - 1 values; Gauss-Legendre quadrature on 16 sub-intervals
/// per segment, relative error far below 1e-6 for the curves drawn here).
template <class V> std::vector<double> segment_lengths(const CubicSpline<V>& c);
template <class V> double arc_length(const CubicSpline<V>& c);

template <class V>
struct ArcSamples {
  std::vector<V> points;       ///< #N points, equally spaced in arc length; first and last are
                               ///< the curve's end points
  std::vector<V> tangents;     ///< #N unit tangents (direction of increasing s)
  std::vector<double> params;  ///< #N global parameters s of the samples
  double length = 0;           ///< total arc length
};

/// Resamples the curve to n >= 2 points uniformly spaced in arc length: sample k lies at arc
/// length k * L / (n - 1) (found by Newton steps on a quadrature table, error < 1e-9 L).
/// A tangent where the curve momentarily stops (a zero derivative) is the chord between the
/// neighbouring samples. n < 2 is treated as 2.
template <class V> ArcSamples<V> sample_by_arc_length(const CubicSpline<V>& c, int n);

/// `per_segment` evenly spaced parameter steps per segment (for drawing), #segments*k + 1 points.
template <class V> std::vector<V> sample_by_parameter(const CubicSpline<V>& c, int per_segment);

/// Centripetal Catmull-Rom through the points (Barry-Goldman pyramid with knot intervals
/// |P_{i+1} - P_i|^alpha, alpha = 0.5; Yuksel et al. 2011 show it never forms cusps or
/// self-intersections within a segment, unlike the uniform alpha = 0). Ends use a mirrored
/// phantom point, which makes the end tangent the end chord. Consecutive points must differ
/// (see remove_coincident_points); alpha = 0 gives uniform, 1 chordal Catmull-Rom.
template <class V> CubicSpline<V> catmull_rom(std::span<const V> points, double alpha = 0.5);

/// The tangent a centripetal Catmull-Rom would have at knot i, as a unit vector (used as the
/// fallback of field tangents where the photo's field is not confident).
template <class V> V catmull_rom_direction(std::span<const V> points, std::size_t i,
                                           double alpha = 0.5);

/// Drops points closer than `tolerance` to the previous kept point (a double click draws the
/// same point twice; a zero-length segment has no direction). Returns the kept indices.
template <class V> std::vector<std::size_t> remove_coincident_points(std::span<const V> points,
                                                                     double tolerance);

/// True when every point and tangent is finite.
template <class V> bool is_finite(const CubicSpline<V>& c);

}  // namespace coif::sketch
