#pragma once
// Resampling a grown polyline to a fixed number of points, evenly spaced by arc length, and the
// radius taper from root to tip.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace coif::growth {

/// Arc length of a polyline (cm).
double polyline_length(std::span<const glm::dvec3> points);

/// `count` (>= 2) points along `points` (>= 2 points) at equal arc-length spacing, the first
/// and last exactly the polyline's ends; every point lies on a segment of the input, so a
/// resampled strand never leaves the space its polyline occupied. Points are appended to r_out.
void resample_polyline(std::span<const glm::dvec3> points, int count,
                       std::vector<glm::dvec3>& r_out);

/// Radius at arc-length fraction t in [0, 1] (0 root, 1 tip): linear from root to tip, so it is
/// monotone (non-increasing when tip <= root).
inline double taper_radius(double t, double root_radius, double tip_radius) {
  return root_radius + (tip_radius - root_radius) * t;
}

}  // namespace coif::growth
