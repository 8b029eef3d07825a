#pragma once
// Analytic orientation fields for the sketch tests (no photo needed).
#include <cmath>
#include <functional>
#include <numbers>

#include "coif/imaging/orientation_field.h"

namespace coif::sketch::test {

/// A field whose angle at each pixel centre is angle_at(x + 0.5, y + 0.5) (wrapped to [0, pi)).
inline imaging::OrientationField make_field(int w, int h,
                                            const std::function<double(double, double)>& angle_at,
                                            float confidence = 1.0f) {
  imaging::OrientationField f;
  f.width = w;
  f.height = h;
  f.angle.resize(static_cast<std::size_t>(w) * h);
  f.confidence.assign(f.angle.size(), confidence);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      f.angle[f.index(x, y)] = imaging::wrap_angle(static_cast<float>(angle_at(x + 0.5, y + 0.5)));
  return f;
}

/// Streamlines y = kA sin(x / kB) + c (image coordinates): the field's angle is the slope's.
inline constexpr double kA = 20.0, kB = 40.0;
inline double sine_angle(double x, double) { return std::atan((kA / kB) * std::cos(x / kB)); }
/// Which streamline a point is on.
inline double sine_level(double x, double y) { return y - kA * std::sin(x / kB); }

}  // namespace coif::sketch::test
