#include "coif/styling/curl.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "coif/core/parallel.h"
#include "coif/styling/random.h"
#include "coif/styling/strand_ops.h"
#include "fast_math.h"

namespace coif::styling {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

bool positive(double v) { return v > 0.0 && std::isfinite(v); }
}  // namespace

Status check(const CurlParams& p) {
  auto need = [](bool ok, std::string_view name, std::string_view what, double v) -> Status {
    if (ok) return {};
    return bad_input(fmt::format("curl: {} must be {}, found {}", name, what, v));
  };
  COIF_TRY(need(positive(p.radius), "radius", "a finite number > 0 cm", p.radius));
  COIF_TRY(need(positive(p.period), "period", "a finite number > 0 cm", p.period));
  COIF_TRY(need(p.radius_jitter >= 0.0 && p.radius_jitter < 1.0, "radius_jitter", "in [0, 1)", p.radius_jitter));
  COIF_TRY(need(p.period_jitter >= 0.0 && p.period_jitter < 1.0, "period_jitter", "in [0, 1)", p.period_jitter));
  COIF_TRY(need(positive(p.roller_radius), "roller_radius", "a finite number > 0 cm", p.roller_radius));
  COIF_TRY(need(positive(p.stiffness), "stiffness", "a finite number > 0", p.stiffness));
  COIF_TRY(need(positive(p.min_period), "min_period", "a finite number > 0 cm", p.min_period));
  COIF_TRY(need(p.root_blend >= 0.0 && std::isfinite(p.root_blend), "root_blend", "a finite number >= 0 cm", p.root_blend));
  COIF_TRY(need(p.samples_per_turn >= 4 && p.samples_per_turn <= 1000, "samples_per_turn", "an integer in [4, 1000]",
                p.samples_per_turn));
  COIF_TRY(need(p.max_points >= 2 && p.max_points <= 100000, "max_points", "an integer in [2, 100000]", p.max_points));
  return {};
}

// ---- profile ------------------------------------------------------------------------------
// Gravity: everything is a function of d = l - x (distance to the tip along the axis).
namespace {

struct Gravity {
  double ri, s, wmax;
  double d_straight() const { return s * ri; }             // r = 0 beyond
  double d_clamp() const { return s / (ri * wmax * wmax); }  // w = wmax below
  double w(double d) const { return d <= d_clamp() ? wmax : std::sqrt(s / (d * ri)); }
  double r(double d) const { return std::sqrt(std::max(0.0, ri * ri - d * ri / s)); }
  // W(d) = integral_0^d w
  double W(double d) const {
    const double dc = d_clamp();
    if (d <= dc) return wmax * d;
    return wmax * dc + 2.0 * std::sqrt(s / ri) * (std::sqrt(d) - std::sqrt(dc));
  }
  // G(d) = integral_0^d sqrt(1 + r^2 w^2)
  double G(double d) const {
    const double ds = d_straight();
    const double a = std::min(d_clamp(), ds);
    const double A = 1.0 + wmax * wmax * ri * ri, B = wmax * wmax * ri / s;
    auto clamped = [&](double e) {
      const double y = std::max(0.0, A - B * e);
      return (2.0 / (3.0 * B)) * (A * std::sqrt(A) - y * std::sqrt(y));
    };
    if (d <= a) return clamped(d);
    double g = clamped(a);
    if (d <= ds) return g + 2.0 * std::sqrt(s * ri) * (std::sqrt(d) - std::sqrt(a));
    g += 2.0 * std::sqrt(s * ri) * (std::sqrt(ds) - std::sqrt(a));
    return g + (d - ds);
  }
  // The inverse of G, piece by piece (each piece of G is monotone with a closed-form inverse).
  double G_inverse(double g) const {
    const double ds = d_straight();
    const double a = std::min(d_clamp(), ds);
    const double A = 1.0 + wmax * wmax * ri * ri, B = wmax * wmax * ri / s;
    const double Ga = G(a), Gs = G(ds);
    if (g <= Ga) {
      const double y = std::max(0.0, A * std::sqrt(A) - 1.5 * B * g);
      return std::clamp((A - std::cbrt(y * y)) / B, 0.0, a);
    }
    if (g <= Gs) {
      const double r = std::sqrt(a) + (g - Ga) / (2.0 * std::sqrt(s * ri));
      return std::clamp(r * r, a, ds);
    }
    return ds + (g - Gs);
  }
};

Gravity gravity(const CurlProfile& p) { return {p.r0, p.s, p.w_max}; }

}  // namespace

double CurlProfile::radius(double x) const {
  if (model != CurlModel::Gravity) return r0;
  return gravity(*this).r(std::max(0.0, axial_length - x));
}

double CurlProfile::frequency(double x) const {
  if (model != CurlModel::Gravity) return std::min(w0, w_max);
  return gravity(*this).w(std::max(0.0, axial_length - x));
}

double CurlProfile::phase(double x) const {
  if (model != CurlModel::Gravity) return std::min(w0, w_max) * x;
  const Gravity g = gravity(*this);
  return g.W(axial_length) - g.W(std::max(0.0, axial_length - x));
}

double CurlProfile::curled_length(double x) const {
  if (model != CurlModel::Gravity) {
    const double rw = r0 * std::min(w0, w_max);
    return x * std::sqrt(1.0 + rw * rw);
  }
  const Gravity g = gravity(*this);
  return g.G(axial_length) - g.G(std::max(0.0, axial_length - x));
}

double blended_length(const CurlProfile& prof, double blend) {
  const double la = prof.axial_length;
  const double xb = std::min(blend, la);
  // Beyond the blend the closed form; inside it Simpson's rule on |P'| with the ramped radius
  // rho = b r: sqrt(1 + rho'^2 + (rho w)^2).
  double total = prof.curled_length(la) - prof.curled_length(xb);
  if (xb <= 0.0) return total;
  auto rho = [&](double x) {
    const double u = std::clamp(x / blend, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u) * prof.radius(x);
  };
  const int n = 16;
  const double h = xb / n, e = 1e-4 * xb;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = k * h;
    const double d = (rho(std::min(x + e, la)) - rho(std::max(x - e, 0.0))) / (std::min(x + e, la) - std::max(x - e, 0.0));
    const double rw = rho(x) * prof.frequency(x);
    const double f = std::sqrt(1.0 + d * d + rw * rw);
    sum += f * (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  return total + sum * h / 3.0;
}

CurlProfile curl_profile(const CurlParams& p, double length, std::size_t strand) {
  CurlProfile c;
  c.model = p.model;
  c.w_max = kTwoPi / p.min_period;
  c.theta = kTwoPi * uniform01(p.seed, strand, 1);
  switch (p.model) {
    case CurlModel::Constant:
      c.r0 = p.radius;
      c.w0 = kTwoPi / p.period;
      break;
    case CurlModel::Random:
      c.r0 = p.radius * (1.0 + p.radius_jitter * (2.0 * uniform01(p.seed, strand, 2) - 1.0));
      c.w0 = kTwoPi / (p.period * (1.0 + p.period_jitter * (2.0 * uniform01(p.seed, strand, 3) - 1.0)));
      break;
    case CurlModel::Gravity:
      c.r0 = p.roller_radius;
      c.s = p.stiffness;
      break;
  }
  c.axial_length = length;
  if (p.preserve_length && length > 0.0) {
    if (p.model != CurlModel::Gravity) {
      c.axial_length = length / std::sqrt(1.0 + std::pow(c.r0 * std::min(c.w0, c.w_max), 2));
    } else {
      // G(l_a) = length; G(d) >= d, so l_a is in [0, length]. G is increasing: bisection.
      const Gravity g = gravity(c);
      double lo = 0.0, hi = length;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (g.G(mid) < length ? lo : hi) = mid;
      }
      c.axial_length = 0.5 * (lo + hi);
    }
    // The root blend shortens the first root_blend cm; a few Newton steps on the blended length
    // (finite-difference slope; the length is smooth and increasing in l_a) win it back.
    if (p.root_blend > 0.0) {
      auto total = [&](double la) {
        CurlProfile q = c;
        q.axial_length = la;
        return blended_length(q, p.root_blend);
      };
      double la = c.axial_length;
      for (int it = 0; it < 4; ++it) {
        const double f = total(la) - length;
        if (std::abs(f) < 1e-7 * length) break;
        const double h = 1e-4 * std::max(la, 1e-3);
        const double slope = (total(la + h) - total(la)) / h;
        if (!(slope > 0.0)) break;
        la = std::clamp(la - f / slope, 1e-6, length);
      }
      c.axial_length = la;
    }
  }
  return c;
}

// ---- the tool -----------------------------------------------------------------------------

Status curl(Strands& strands, const Mask& mask, const CurlParams& params) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "curl"));
  const std::size_t n = strands.strand_count();
  std::vector<StrandPatch> patches(n);
  std::atomic<std::size_t> capped{0};
  parallel_for_dynamic(0, std::int64_t(n), [&](std::int64_t si) {
    const std::size_t i = std::size_t(si);
    if (!mask[i]) return;
    const auto pts = strands.strand_positions(i);
    std::vector<double> s;
    arc_lengths(pts, s);
    const double L = s.back();
    if (!(L > 0.0)) return;
    const CurlProfile prof = curl_profile(params, L, i);
    const double la = prof.axial_length;
    const double turns = prof.phase(la) / kTwoPi;
    const double wanted = std::ceil(turns * params.samples_per_turn) + 1.0;
    if (wanted > params.max_points) ++capped;
    const std::size_t N = std::max<std::size_t>(pts.size(), std::size_t(std::min<double>(params.max_points, wanted)));

    std::vector<glm::dvec3> C(N), T(N);
    std::vector<double> x(N);
    if (prof.model == CurlModel::Gravity) {
      // Points evenly spaced along the curled hair, not along the axis: a turn holds 2 pi r_i
      // of hair wherever the curl is not straight (eq. 1), so this gives every turn the same
      // number of samples, where even axial spacing would starve the tight turns at the tip.
      // x(c) = l_a - G^-1(G(l_a) - c), G in closed form (Gravity).
      const Gravity g = gravity(prof);
      const double Gl = g.G(la);
      for (std::size_t k = 0; k < N; ++k)
        x[k] = std::clamp(la - g.G_inverse(Gl - Gl * double(k) / double(N - 1)), 0.0, la);
      x[0] = 0.0;
      x[N - 1] = la;
    } else {
      for (std::size_t k = 0; k < N; ++k) x[k] = la * double(k) / double(N - 1);
    }
    for (std::size_t k = 0; k < N; ++k) C[k] = value_at(pts, s, x[k]);
    // Tangents by central differences; a zero-length difference keeps the previous tangent.
    glm::dvec3 last = glm::dvec3(pts[1]) - glm::dvec3(pts[0]);
    last = glm::length(last) > 0.0 ? glm::normalize(last) : glm::dvec3(0.0, -1.0, 0.0);
    for (std::size_t k = 0; k < N; ++k) {
      const glm::dvec3 d = C[std::min(k + 1, N - 1)] - C[k > 0 ? k - 1 : 0];
      if (glm::length(d) > 1e-12) last = glm::normalize(d);
      T[k] = last;
    }
    // Rotation-minimising frame by double reflection (Wang, Juettler, Zheng, Liu 2008).
    const glm::dvec3 t0 = T[0];
    const glm::dvec3 helper = std::abs(t0.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 r = glm::normalize(glm::cross(t0, helper));
    StrandPatch& patch = patches[i];
    patch.positions.resize(N);
    const double blend = params.root_blend;
    for (std::size_t k = 0; k < N; ++k) {
      if (k > 0) {
        const glm::dvec3 v1 = C[k] - C[k - 1];
        const double c1 = glm::dot(v1, v1);
        if (c1 > 0.0) {
          const glm::dvec3 rl = r - (2.0 / c1) * glm::dot(v1, r) * v1;
          const glm::dvec3 tl = T[k - 1] - (2.0 / c1) * glm::dot(v1, T[k - 1]) * v1;
          const glm::dvec3 v2 = T[k] - tl;
          const double c2 = glm::dot(v2, v2);
          r = c2 > 1e-24 ? rl - (2.0 / c2) * glm::dot(v2, rl) * v2 : rl;
          // Re-orthonormalise against drift.
          r = glm::normalize(r - glm::dot(r, T[k]) * T[k]);
        }
      }
      const glm::dvec3 b = glm::cross(T[k], r);
      double ramp = 1.0;
      if (blend > 0.0 && x[k] < blend) {
        const double u = x[k] / blend;
        ramp = u * u * (3.0 - 2.0 * u);
      }
      const double ph = prof.phase(x[k]) + prof.theta;
      const double rad = prof.radius(x[k]) * ramp;
      patch.positions[k] = glm::vec3(C[k] + rad * (detail::fast_sin(ph) * r + detail::fast_cos(ph) * b));
    }
    patch.positions[0] = pts[0];  // the root stays exactly
    std::vector<double> t(N);
    for (std::size_t k = 0; k < N; ++k) t[k] = double(k) / double(N - 1);
    retaper(strands, i, t, patch);
  });
  if (capped)
    log::warning("curl: {} strands would need more than max_points = {} points for {} samples "
                 "per turn; their tightest turns are under-sampled (raise max_points or min_period)",
                 std::size_t(capped), params.max_points, params.samples_per_turn);
  strands = assemble(strands, patches);
  return {};
}

}  // namespace coif::styling
