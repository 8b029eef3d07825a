#pragma once
// The analytic strand machinery every ground-truth groom of the fidelity suite is written with
// (issue #12 item 1). A groom is NOT grown by Coif's pipeline: each strand is a curve integrated
// here from a style's own steering rule, with a simple physical picture:
//
//   - a strand leaves its follicle and moves in steps of `step` cm in the direction the style
//     asks for (its "steer": usually a comb direction on the scalp plus gravity, -y), turning
//     toward it no faster than its bending length allows (stiff hair turns slowly);
//   - it never enters the body: the canonical head's signed distance (head/canonical_head.h,
//     the field the head mesh is polygonised from) must stay above the strand's clearance, which
//     grows with the distance travelled (a strand from the crown lies over the strands rooted
//     below it: the hair layer thickens with depth into it). Where the strand touches the
//     body the part of its step that points into the skin is removed, so it slides along it
//     (over the scalp, over the shoulders and off their edge) instead of stopping;
//   - an optional "shield" keeps the face clear: a region in front of the face that strands are
//     pushed out of sideways, as hair parts around a face.
//
// Everything is deterministic: the only randomness is the caller's, drawn from per-strand
// streams (growth::RandomStream) before calling drape().
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/growth/strands.h"

namespace coif::fidelity {

/// The canonical body's signed distance, cm (negative inside), and its outward unit normal
/// (central differences of the distance).
double body_distance(const glm::dvec3& p);
glm::dvec3 body_normal(const glm::dvec3& p);

/// A region in front of the face that hair parts around: for z > z_min and y in
/// [y_bottom, y_top], the ellipse (x / half_width)^2 + ((y - y_mid) / half_height)^2 < 1 with
/// y_mid/half_height spanning [y_bottom, y_top]. Points inside are moved to its edge along x.
struct FaceShield {
  bool enabled = true;
  double z_min = 1.0;       ///< cm: behind this the shield does not act (ears, back of head)
  double y_top = 8.0;       ///< cm: the brow or the hairline (bangs may cover what is above)
  double y_bottom = -16.0;  ///< cm: below the chin
  double half_width = 7.2;  ///< cm at the shield's widest
};

/// Moves p out of the shield along x, to the side of `from` (the strand's previous point, so a
/// strand never jumps across the face); unchanged outside it.
glm::dvec3 apply_shield(const FaceShield& shield, glm::dvec3 p, const glm::dvec3& from);

/// One strand to integrate. steer(p, s, prev) returns the direction (need not be unit) the
/// strand wants at point p after arc length s, given its previous unit direction.
struct DrapePlan {
  glm::dvec3 root{0.0};
  glm::dvec3 normal{0, 1, 0};  ///< scalp normal at the root (the first step leaves along it)
  double max_length = 30.0;    ///< cm, arc length at which the strand ends
  /// Stop early when the strand's point drops below this height (a cut at a height; -inf: none).
  double end_height = -1e30;
  /// cm: how far the strand travels to turn fully toward its steer (>= step).
  double bend_length = 2.0;
  /// Clearance above the skin at arc length s: c0 + min(gain * s, c_max - c0).
  double clearance_root = 0.15, clearance_gain = 0.08, clearance_max = 1.5;
  std::function<glm::dvec3(const glm::dvec3& p, double s, const glm::dvec3& prev)> steer;
  /// Optional end test after each step (e.g. a strand that reaches its tie); true stops.
  std::function<bool(const glm::dvec3& p, double s)> stop;
  FaceShield shield;
  double step = 0.5;           ///< cm
};

/// Integrates the plan: the polyline from the root (first point exactly 0.05 cm off the skin
/// along the normal) to its end, at most max_length / step + 1 points, every point at least
/// min(clearance, 0.1) cm outside the body.
std::vector<glm::dvec3> drape(const DrapePlan& plan);

/// Pushes p out of the body to at least `clearance` cm (along the normal, a few iterations).
glm::dvec3 push_out(glm::dvec3 p, double clearance);

/// Continues a polyline under the same rules (used for the second phase of gathered styles:
/// a ponytail's tail, a bun's coil is written explicitly). Appends to r_points.
void drape_from(const DrapePlan& plan, glm::dvec3 start, glm::dvec3 start_direction,
                double start_s, std::vector<glm::dvec3>& r_points);

/// Resamples a polyline to `points` points by arc length and appends it as a strand with a
/// radius tapering root -> tip (cm). Polylines shorter than 2 points are skipped.
void append_strand(Strands& r_strands, std::span<const glm::dvec3> polyline, int points,
                   double root_radius = 0.006, double tip_radius = 0.002);

/// Moves every point of every strand (except the first `keep_root` points) out of the body to
/// at least `clearance` cm: the last safety pass after clumping and curling bend strands.
void push_strands_out(Strands& r_strands, double clearance, int keep_root = 1);

}  // namespace coif::fidelity
