#pragma once
// Branch-free sine for the styling tools' inner loops (private): range reduction to [-pi, pi],
// fold to [0, pi/2] by min(|x|, pi - |x|), odd Taylor polynomial to degree 11 (error < 1e-7 on
// the fold), sign restored. Plain arithmetic that vectorises, and the same on every machine;
// libm's sin/cos dominated the noise force and the curl offsets.
#include <cmath>
#include <numbers>

namespace coif::styling::detail {

template <class T>
inline T fast_sin(T x) {
  constexpr T kPi = T(std::numbers::pi), kTwoPi = T(2.0 * std::numbers::pi), kInvTwoPi = T(0.5 / std::numbers::pi);
  x -= kTwoPi * std::floor(x * kInvTwoPi + T(0.5));
  const T a = std::abs(x);
  const T u = std::min(a, kPi - a);
  const T u2 = u * u;
  const T s = u * (T(1) + u2 * (T(-1.0 / 6) + u2 * (T(1.0 / 120) + u2 * (T(-1.0 / 5040) + u2 * (T(1.0 / 362880) + u2 * T(-1.0 / 39916800))))));
  return std::copysign(s, x);
}

template <class T>
inline T fast_cos(T x) {
  return fast_sin(x + T(0.5 * std::numbers::pi));
}

}  // namespace coif::styling::detail
