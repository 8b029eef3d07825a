#pragma once
// Curls (paper Sec. 5): a helical offset around each selected strand, in a rotation-minimising
// frame (n1, n2) that travels along the strand's centreline (double reflection, Wang et al.
// 2008). At axial distance x from the root (arc length along the original strand):
//   P(x) = C(x) + b(x) r(x) (sin(phi(x) + theta) n1(x) + cos(phi(x) + theta) n2(x)),
//   phi(x) = integral_0^x w(x') dx'   (the phase; w is the local angular frequency, rad/cm),
// theta a random phase per strand, b(x) = smoothstep(0, root_blend, x) so the root stays put and
// the strand leaves the scalp along its own direction. Three models of r and w:
//   Constant:  r = radius, w = 2 pi / period.
//   Random:    per strand, r = radius (1 + radius_jitter u1), w = 2 pi / period (1 + period_jitter
//              u2), u1, u2 uniform in [-1, 1] from the seed.
//   Gravity:   the paper's stretched roller curl, derived here (the OCR of the paper garbles it).
//
// Derivation of the gravity model. The paper's helix about the tangent X is
// (x, r sin(w x + theta), r cos(w x + theta)), with speed |P'| = sqrt(1 + r^2 w^2).
// (1) A curl set on a roller of radius r_i winds 2 pi r_i of hair per turn, and stretching does
//     not change the hair's length, so one period keeps that length:
//       integral_0^{2 pi / w} sqrt(1 + r^2 w^2) dx = (2 pi / w) sqrt(1 + r^2 w^2) = 2 pi r_i
//       =>  sqrt(1 + r^2 w^2) = w r_i  =>  r = sqrt(r_i^2 - 1 / w^2).
//     Unstretched (w -> infinity) the curl has the roller's radius; at w = 1 / r_i it is pulled
//     straight (r = 0).
// (2) At x the curl carries the weight of the hair below it, proportional to that hair's length
//     integral_x^l sqrt(1 + r^2 w^2) dx' = integral_x^l w r_i dx', and resists with s / w (a
//     tighter curl pulls back harder; s is the curl stiffness). Taking w as locally constant
//     over the hair below (the paper's simplification, which gives its closed form):
//       (l - x) w r_i = s / w  =>  w(x) = sqrt(s / ((l - x) r_i)),
//       r(x) = sqrt(r_i^2 - 1 / w^2) = sqrt(r_i^2 - (l - x) r_i / s).
//     Here l is the strand's axial length, s is dimensionless and r_i in cm. Where
//     l - x >= s r_i the weight exceeds what the curl can hold and the hair is straight (r = 0,
//     w = 1 / r_i, continuous with the formula). Toward the tip w grows without bound (nothing
//     hangs below) but the phase converges:
//       phi(x) = 2 sqrt(s / r_i) (sqrt(l) - sqrt(l - x)).
//     The paper writes sin(w(x) x + theta); with a varying w that has the wrong local frequency
//     (d(w x)/dx != w), so the phase is integrated instead. w is clamped to 2 pi / min_period in
//     every model (closed form kept piecewise), or the tip would need infinitely many points.
//     Near the root the curl is stretched (small radius, long period), near the tip it is tight:
//     r -> r_i, period -> min_period.
//
// Length. The helix has arc length sqrt(1 + (r w)^2) per unit of axial length (dr/dx and the
// centreline's own curvature neglected); in the gravity model that is w r_i where the curl is
// not straight. With preserve_length (the default: curling does not grow hair) the axial length
// l_a is chosen so that integral_0^{l_a} sqrt(1 + (r w)^2) dx = L, the strand's length:
// L / sqrt(1 + (r w)^2) for the constant and random models; for the gravity model the integrand
// depends on l_a - x only, so the integral is increasing in l_a and solved by bisection on its
// closed form. The root blend shortens the first root_blend cm (smaller radius); l_a is then
// corrected by a few Newton steps on the blended length (Simpson's rule over the blend, the
// closed form beyond), see blended_length. The curled strand follows the first l_a cm of its
// centreline (a curly strand hangs shorter than a straight one, as real hair does) and its
// length matches L to the chords' error, about (2 pi / samples_per_turn)^2 / 24 of it
// (1.1% at 12 samples per turn, 0.3% at 24). Without
// preserve_length l_a = L and the strand grows by the factor.
//
// Sampling. The result has max(n, min(max_points, ceil(turns * samples_per_turn) + 1)) points,
// turns = phi(l_a) / 2 pi, evenly spaced in x for the constant and random models (whose curled
// length is proportional to x) and evenly spaced in curled length for the gravity model (each
// turn holds 2 pi r_i of hair, so every turn gets the same number of samples; even axial
// spacing would under-sample the tight turns at the tip and lose length to chords). Radius and
// colour are re-tapered (retaper). The head is not tested (offsets are at most the curl radius
// and vanish at the root).
#include <cstddef>
#include <cstdint>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/selection.h"

namespace coif::styling {

enum class CurlModel { Constant, Random, Gravity };

struct CurlParams {
  CurlModel model = CurlModel::Gravity;
  double radius = 0.5;           ///< Constant/Random: cm, > 0
  double period = 2.0;           ///< Constant/Random: cm per turn, > 0
  double radius_jitter = 0.3;    ///< Random: relative, [0, 1)
  double period_jitter = 0.3;    ///< Random: relative, [0, 1)
  double roller_radius = 0.5;    ///< Gravity: r_i, cm, > 0
  double stiffness = 80.0;       ///< Gravity: s, dimensionless, > 0
  double min_period = 0.5;       ///< every model: shortest period, cm, > 0
  double root_blend = 1.0;       ///< cm over which the offset grows from 0, >= 0
  bool preserve_length = true;
  int samples_per_turn = 12;     ///< 4..1000
  int max_points = 1024;         ///< 2..100000
  std::uint64_t seed = 1;
};

Status check(const CurlParams& params);

/// r(x), w(x) and phi(x) of one strand (x in cm from the root along the axis), as the tool uses
/// them; exposed so callers and tests can compare the curled shape against the model.
struct CurlProfile {
  CurlModel model = CurlModel::Constant;
  double axial_length = 0.0;  ///< l_a, cm
  double theta = 0.0;         ///< random phase, radians
  double r0 = 0.0;            ///< Constant/Random radius, cm; Gravity: r_i
  double w0 = 0.0;            ///< Constant/Random frequency; Gravity: unused
  double s = 0.0;             ///< Gravity stiffness
  double w_max = 0.0;         ///< 2 pi / min_period
  double radius(double x) const;
  double frequency(double x) const;
  double phase(double x) const;  ///< integral_0^x frequency
  /// integral_0^x sqrt(1 + (radius * frequency)^2): the curled arc length up to x, without
  /// the root blend
  double curled_length(double x) const;
};

/// Arc length of the curled strand of this profile with the root blend (cm): the closed form
/// beyond `blend` plus Simpson's rule inside it.
double blended_length(const CurlProfile& profile, double blend);

/// The profile the tool uses for strand `strand` of length `length` (cm).
CurlProfile curl_profile(const CurlParams& params, double length, std::size_t strand);

Status curl(Strands& strands, const Mask& mask, const CurlParams& params);

}  // namespace coif::styling
