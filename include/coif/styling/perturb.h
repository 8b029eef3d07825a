#pragma once
// Perturbation (paper Sec. 5): a force field bends every selected strand, modelled as rigid
// segments joined by elastic hinges at its points (Daldegan et al.'s moment model), processed
// from the root to the tip.
//
// Forces. f(x) is a force per centimetre of hair (a load density; its unit, say dyn/cm, only
// has to agree with the stiffness'): either a constant wind vector, or smooth noise: a sum of
// `noise_terms` random sinusoids a_k sin(w_k . x + phi_k) with unit random directions a_k, random
// wave vectors of length (2 pi / noise_scale) * [0.5, 1.5] and random phases, scaled by
// amplitude * sqrt(2 / noise_terms) (RMS ~ amplitude), all drawn from the seed. Point j carries
// the load F_j = f(q_j) * w_j, where q_j is its rest (input) position and w_j its tributary
// length (half of each adjacent segment). Sampling the field at the rest positions is the usual
// small-deflection simplification; it is exact for a wind and lets the hinge moments come from
// suffix sums (below), so a strand costs O(points).
//
// Hinges. At hinge i (points 0 .. n-2, root first), with the rest of the strand already moved
// by the hinges before it (a rigid motion p = R q + t), the moment of the loads beyond it is
//   M_i = sum_{j > i} (p_j - p_i) x F_j = R sum_{j > i} (q_j - q_i) x (R^T F_j),
// and sum_j q_j x (R^T F_j) is linear in R^T, so it is read off suffix sums of q_j F_j^T and of
// F_j. The hinge turns by theta_i = min(|M_i| h_i / stiffness, max_angle) about M_i / |M_i|
// through p_i (Rodrigues), h_i the tributary length at the hinge: the beam's curvature
// kappa = M / EI integrated over the length the hinge stands for, so the result does not depend
// on how finely the strand is sampled (stiffness = EI, force * cm^2). For small loads a straight
// cantilever under a uniform load q perpendicular to it bends to a tip angle of q L^3 / (6 EI).
// Segment lengths are preserved (rigid motions; positions stay within float rounding).
//
// The head. With ctx.head, a point that was outside the head at rest and would end inside is
// avoided at the hinge just before it (every point that moves is tested once, when its hinge is
// processed, through a HeadOccupancy grid so that most tests skip the AABB tree): the angle is
// halved up to 6 times, then set to 0; if the point is still inside
// (earlier hinges already turned the segment into the skin), the hinge instead tilts the
// segment toward the outward normal of the skin nearest the hinge, 15 degrees at a time, up to
// 180. A point still inside after that is left there and counted in the result (not seen in the
// tests). These corrections are rotations too, so segment lengths stay exact. Roots never move,
// and a zero force changes nothing, bit for bit.
#include <cstdint>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/context.h"
#include "coif/styling/selection.h"

namespace coif::styling {

enum class ForceKind {
  Wind,   ///< constant vector `wind`
  Noise,  ///< smooth random field (amplitude, noise_scale, noise_terms, seed)
};

struct PerturbParams {
  ForceKind kind = ForceKind::Wind;
  glm::dvec3 wind{0.0, 0.0, 1.0};  ///< force per cm of hair (Wind)
  double amplitude = 1.0;          ///< RMS force per cm (Noise), >= 0
  double noise_scale = 5.0;        ///< typical wavelength, cm, > 0 (Noise)
  int noise_terms = 16;            ///< 1..256 sinusoids (Noise)
  double stiffness = 1000.0;       ///< bending stiffness EI, force * cm^2, > 0
  double max_angle = 30.0;         ///< degrees per hinge, (0, 180]
  std::uint64_t seed = 1;
};

struct PerturbResult {
  /// Points that could not be kept out of the head (see the header comment); 0 normally.
  std::size_t points_left_inside = 0;
  /// Hinges whose angle was reduced to keep a point outside.
  std::size_t hinges_reduced = 0;
};

Status check(const PerturbParams& params);

/// The force per cm of hair at x (cm), as the tool sees it.
glm::dvec3 force_at(const PerturbParams& params, const glm::dvec3& x);

Result<PerturbResult> perturb(Strands& strands, const Mask& mask, const PerturbParams& params,
                              const ToolContext& ctx);

}  // namespace coif::styling
