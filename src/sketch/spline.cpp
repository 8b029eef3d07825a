#include "coif/sketch/spline.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace coif::sketch {
namespace {

constexpr int kSub = 16;  // quadrature sub-intervals per segment

// 5-point Gauss-Legendre on [-1, 1].
constexpr double kGx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                           0.9061798459386640};
constexpr double kGw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                           0.4786286704993665, 0.2369268850561891};

template <class V>
V eval_segment(const CubicSpline<V>& c, std::size_t i, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * c.points[i] + (t3 - 2 * t2 + t) * c.out_tangents[i] +
         (-2 * t3 + 3 * t2) * c.points[i + 1] + (t3 - t2) * c.in_tangents[i];
}

template <class V>
V deriv_segment(const CubicSpline<V>& c, std::size_t i, double t) {
  const double t2 = t * t;
  return (6 * t2 - 6 * t) * c.points[i] + (3 * t2 - 4 * t + 1) * c.out_tangents[i] +
         (-6 * t2 + 6 * t) * c.points[i + 1] + (3 * t2 - 2 * t) * c.in_tangents[i];
}

template <class V>
double speed_integral(const CubicSpline<V>& c, std::size_t i, double t0, double t1) {
  const double h = 0.5 * (t1 - t0), m = 0.5 * (t1 + t0);
  double sum = 0;
  for (int k = 0; k < 5; ++k) sum += kGw[k] * glm::length(deriv_segment(c, i, m + h * kGx[k]));
  return sum * h;
}

template <class V>
void locate(const CubicSpline<V>& c, double s, std::size_t& i, double& t) {
  const double n = double(c.segments());
  s = std::clamp(s, 0.0, n);
  i = std::min(static_cast<std::size_t>(s), c.segments() - 1);
  t = s - double(i);
}

}  // namespace

template <class V>
V evaluate(const CubicSpline<V>& c, double s) {
  if (c.segments() == 0) return c.points.empty() ? V(0.0) : c.points[0];
  std::size_t i;
  double t;
  locate(c, s, i, t);
  return eval_segment(c, i, t);
}

template <class V>
V derivative(const CubicSpline<V>& c, double s) {
  if (c.segments() == 0) return V(0.0);
  std::size_t i;
  double t;
  locate(c, s, i, t);
  return deriv_segment(c, i, t);
}

template <class V>
std::vector<double> segment_lengths(const CubicSpline<V>& c) {
  std::vector<double> out(c.segments(), 0.0);
  for (std::size_t i = 0; i < c.segments(); ++i)
    for (int k = 0; k < kSub; ++k)
      out[i] += speed_integral(c, i, double(k) / kSub, double(k + 1) / kSub);
  return out;
}

template <class V>
double arc_length(const CubicSpline<V>& c) {
  double sum = 0;
  for (double l : segment_lengths(c)) sum += l;
  return sum;
}

template <class V>
ArcSamples<V> sample_by_arc_length(const CubicSpline<V>& c, int n) {
  n = std::max(n, 2);
  ArcSamples<V> out;
  const std::size_t segs = c.segments();
  if (segs == 0) {
    const V p = c.points.empty() ? V(0.0) : c.points[0];
    out.points.assign(n, p);
    out.tangents.assign(n, V(0.0));
    out.params.assign(n, 0.0);
    return out;
  }
  // Cumulative arc length at the sub-interval boundaries u_k = k / kSub of the global parameter.
  const std::size_t cells = segs * kSub;
  std::vector<double> cum(cells + 1, 0.0);
  for (std::size_t k = 0; k < cells; ++k) {
    const std::size_t i = k / kSub;
    const double t0 = double(k % kSub) / kSub;
    cum[k + 1] = cum[k] + speed_integral(c, i, t0, t0 + 1.0 / kSub);
  }
  out.length = cum.back();
  out.points.resize(n);
  out.tangents.resize(n);
  out.params.resize(n);
  for (int j = 0; j < n; ++j) {
    double s_target = out.length * double(j) / double(n - 1);
    double u;
    if (j == 0) {
      u = 0;
    } else if (j == n - 1 || out.length <= 0) {
      u = double(segs);
    } else {
      const std::size_t k = std::min<std::size_t>(
          cells - 1, std::upper_bound(cum.begin(), cum.end(), s_target) - cum.begin() - 1);
      const std::size_t i = k / kSub;
      const double t_lo = double(k % kSub) / kSub, t_hi = t_lo + 1.0 / kSub;
      const double need = s_target - cum[k];
      // Newton on g(t) = integral_{t_lo}^{t} |C'| - need, kept inside the bracket [lo, hi].
      double lo = t_lo, hi = t_hi;
      double t = t_lo + (t_hi - t_lo) * std::clamp(need / std::max(cum[k + 1] - cum[k], 1e-300),
                                                    0.0, 1.0);
      for (int it = 0; it < 20; ++it) {
        const double g = speed_integral(c, i, t_lo, t) - need;
        if (std::abs(g) <= 1e-12 * std::max(out.length, 1e-300)) break;
        if (g > 0) hi = t; else lo = t;
        const double sp = glm::length(deriv_segment(c, i, t));
        double next = sp > 0 ? t - g / sp : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        t = next;
      }
      u = double(i) + t;
    }
    out.params[j] = u;
    out.points[j] = evaluate(c, u);
  }
  for (int j = 0; j < n; ++j) {
    V d = derivative(c, out.params[j]);
    double len = glm::length(d);
    if (!(len > 1e-12 * std::max(out.length, 1e-300))) {
      d = out.points[std::min(j + 1, n - 1)] - out.points[std::max(j - 1, 0)];
      len = glm::length(d);
    }
    out.tangents[j] = len > 0 ? d / len : V(0.0);
  }
  return out;
}

template <class V>
std::vector<V> sample_by_parameter(const CubicSpline<V>& c, int per_segment) {
  per_segment = std::max(per_segment, 1);
  std::vector<V> out;
  const std::size_t segs = c.segments();
  if (segs == 0) return c.points;
  out.reserve(segs * per_segment + 1);
  for (std::size_t i = 0; i < segs; ++i)
    for (int k = 0; k < per_segment; ++k) out.push_back(eval_segment(c, i, double(k) / per_segment));
  out.push_back(c.points.back());
  return out;
}

template <class V>
CubicSpline<V> catmull_rom(std::span<const V> p, double alpha) {
  CubicSpline<V> c;
  c.points.assign(p.begin(), p.end());
  const std::size_t n = p.size();
  if (n < 2) return c;
  // Extended point list with mirrored phantoms at both ends.
  std::vector<V> q;
  q.reserve(n + 2);
  q.push_back(2.0 * p[0] - p[1]);
  q.insert(q.end(), p.begin(), p.end());
  q.push_back(2.0 * p[n - 1] - p[n - 2]);
  auto knot = [&](std::size_t a) {  // interval between q[a] and q[a + 1]
    return std::pow(glm::length(q[a + 1] - q[a]), alpha);
  };
  for (std::size_t i = 0; i < n - 1; ++i) {
    // Segment q[i+1] -> q[i+2] with neighbours q[i], q[i+3].
    const V& p0 = q[i];
    const V& p1 = q[i + 1];
    const V& p2 = q[i + 2];
    const V& p3 = q[i + 3];
    const double d0 = knot(i), d1 = knot(i + 1), d2 = knot(i + 2);
    // Tangents per unit of the global knot parameter (Barry-Goldman), then scaled by this
    // segment's interval d1 to the local t in [0, 1].
    const V m1 = (p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1;
    const V m2 = (p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2;
    c.out_tangents.push_back(m1 * d1);
    c.in_tangents.push_back(m2 * d1);
  }
  return c;
}

template <class V>
V catmull_rom_direction(std::span<const V> p, std::size_t i, double alpha) {
  const std::size_t n = p.size();
  if (n < 2) return V(0.0);
  V d;
  if (i == 0) {
    d = p[1] - p[0];
  } else if (i + 1 >= n) {
    d = p[n - 1] - p[n - 2];
  } else {
    const double d0 = std::pow(glm::length(p[i] - p[i - 1]), alpha);
    const double d1 = std::pow(glm::length(p[i + 1] - p[i]), alpha);
    d = (p[i] - p[i - 1]) / d0 - (p[i + 1] - p[i - 1]) / (d0 + d1) + (p[i + 1] - p[i]) / d1;
  }
  const double len = glm::length(d);
  return len > 0 ? d / len : V(0.0);
}

template <class V>
std::vector<std::size_t> remove_coincident_points(std::span<const V> points, double tolerance) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep.empty() || glm::length(points[i] - points[keep.back()]) > tolerance) keep.push_back(i);
  return keep;
}

template <class V>
bool is_finite(const CubicSpline<V>& c) {
  auto ok = [](const std::vector<V>& vs) {
    for (const V& v : vs)
      for (int k = 0; k < V::length(); ++k)
        if (!std::isfinite(v[k])) return false;
    return true;
  };
  return ok(c.points) && ok(c.out_tangents) && ok(c.in_tangents);
}

#define COIF_SPLINE_INSTANTIATE(V)                                                          \
  template V evaluate(const CubicSpline<V>&, double);                                       \
  template V derivative(const CubicSpline<V>&, double);                                     \
  template std::vector<double> segment_lengths(const CubicSpline<V>&);                      \
  template double arc_length(const CubicSpline<V>&);                                        \
  template ArcSamples<V> sample_by_arc_length(const CubicSpline<V>&, int);                  \
  template std::vector<V> sample_by_parameter(const CubicSpline<V>&, int);                  \
  template CubicSpline<V> catmull_rom(std::span<const V>, double);                          \
  template V catmull_rom_direction(std::span<const V>, std::size_t, double);                \
  template std::vector<std::size_t> remove_coincident_points(std::span<const V>, double);   \
  template bool is_finite(const CubicSpline<V>&);

COIF_SPLINE_INSTANTIATE(glm::dvec2)
COIF_SPLINE_INSTANTIATE(glm::dvec3)

}  // namespace coif::sketch
