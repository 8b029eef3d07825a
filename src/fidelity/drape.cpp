#include "coif/fidelity/drape.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "coif/growth/resample.h"
#include "coif/head/canonical_head.h"

namespace coif::fidelity {

using glm::dvec3;

double body_distance(const dvec3& p) { return head::canonical_head_sdf(p); }

dvec3 body_normal(const dvec3& p) {
  constexpr double e = 0.02;
  const dvec3 g(head::canonical_head_sdf(p + dvec3(e, 0, 0)) - head::canonical_head_sdf(p - dvec3(e, 0, 0)),
                head::canonical_head_sdf(p + dvec3(0, e, 0)) - head::canonical_head_sdf(p - dvec3(0, e, 0)),
                head::canonical_head_sdf(p + dvec3(0, 0, e)) - head::canonical_head_sdf(p - dvec3(0, 0, e)));
  const double n = glm::length(g);
  return n > 1e-12 ? g / n : dvec3(0, 1, 0);
}

dvec3 push_out(dvec3 p, double clearance) {
  // The distance is a bound (|grad| <= 1), so one step along the normal may fall short where
  // primitives blend; a few iterations converge (more from deep inside).
  for (int it = 0; it < 16; ++it) {
    const double d = body_distance(p);
    if (d >= clearance) break;
    p += (clearance - d + 1e-3) * body_normal(p);
  }
  return p;
}

dvec3 apply_shield(const FaceShield& s, dvec3 p, const dvec3& from) {
  if (!s.enabled || p.z <= s.z_min || p.y > s.y_top || p.y < s.y_bottom) return p;
  const double mid = 0.5 * (s.y_top + s.y_bottom), half = 0.5 * (s.y_top - s.y_bottom);
  const double t = (p.y - mid) / half;
  // The shield is an ellipse in x-y, narrowed toward its top and bottom, at full width around
  // the cheekbones; a flat top (the brow) keeps bangs above it free.
  const double w = s.half_width * std::sqrt(std::max(0.0, 1.0 - t * t * t * t));
  if (std::abs(p.x) >= w) return p;
  p.x = from.x >= 0 ? w : -w;
  return p;
}

namespace {

// Horizontal, away from the vertical axis through the scalp centre, in the tangent plane.
dvec3 tangential_outward(const dvec3& p, const dvec3& n) {
  dvec3 out(p.x, 0.0, p.z + 0.75);
  if (glm::length(out) < 1e-6) out = dvec3(0, 0, -1);
  out -= glm::dot(out, n) * n;
  return glm::length(out) > 1e-9 ? glm::normalize(out) : dvec3(0, 0, -1);
}

double clearance_at(const DrapePlan& plan, double s) {
  return std::min(plan.clearance_max, plan.clearance_root + plan.clearance_gain * s);
}

}  // namespace

void drape_from(const DrapePlan& plan, dvec3 p, dvec3 dir, double s,
                std::vector<dvec3>& r_points) {
  const double alpha = std::clamp(plan.step / std::max(plan.bend_length, plan.step), 0.0, 1.0);
  const int max_steps = static_cast<int>(std::ceil((plan.max_length - s) / plan.step));
  for (int i = 0; i < max_steps; ++i) {
    const double clearance = clearance_at(plan, s);
    dvec3 want = plan.steer ? plan.steer(p, s, dir) : dvec3(0, -1, 0);
    if (glm::length(want) < 1e-12) want = dir;
    want = glm::normalize(want);
    // In contact with the body: drop the part of the wanted direction that points into it, so
    // the strand slides along the skin (over the scalp, over a shoulder and off its edge).
    const double d = body_distance(p);
    if (d < clearance + 0.3) {
      const dvec3 n = body_normal(p);
      const double into = glm::dot(want, n);
      if (into < 0) {
        dvec3 t = want - into * n;
        // Straight onto a horizontal surface (the crown): keep going the way the strand was
        // moving, or, with no such way, outward from the head's vertical axis (a whorl).
        if (glm::length(t) < 0.05) t = dir - glm::dot(dir, n) * n;
        if (glm::length(t) < 0.05) t = tangential_outward(p, n);
        if (glm::length(t) > 1e-9) want = glm::normalize(t);
      }
    }
    dvec3 next_dir = dir * (1.0 - alpha) + want * alpha;
    if (glm::length(next_dir) < 1e-9) next_dir = want;
    next_dir = glm::normalize(next_dir);
    dvec3 q = p + plan.step * next_dir;
    q = apply_shield(plan.shield, push_out(q, clearance), p);
    // Keep the segment length (pushing lengthens it), then make sure the point is still out.
    const dvec3 seg = q - p;
    if (glm::length(seg) > 1e-9) q = p + plan.step * glm::normalize(seg);
    q = apply_shield(plan.shield, push_out(q, std::min(clearance, 0.1)), p);
    dir = glm::length(q - p) > 1e-9 ? glm::normalize(q - p) : next_dir;
    p = q;
    s += plan.step;
    r_points.push_back(p);
    if (p.y < plan.end_height) break;
    if (plan.stop && plan.stop(p, s)) break;
  }
}

std::vector<dvec3> drape(const DrapePlan& plan) {
  std::vector<dvec3> points;
  points.reserve(static_cast<std::size_t>(plan.max_length / plan.step) + 2);
  const dvec3 n = glm::normalize(plan.normal);
  const dvec3 start = plan.root + 0.05 * n;
  points.push_back(start);
  // The strand leaves the follicle along the scalp in the way it is combed (a follicle is
  // inclined, not perpendicular to the skin), lifted a little off it.
  dvec3 dir = plan.steer ? plan.steer(start, 0.0, n) : dvec3(0, -1, 0);
  dir -= glm::dot(dir, n) * n;
  if (glm::length(dir) < 0.05) dir = tangential_outward(start, n);
  dir = glm::normalize(glm::normalize(dir) + 0.3 * n);
  drape_from(plan, start, dir, 0.0, points);
  return points;
}

void append_strand(Strands& r_strands, std::span<const dvec3> polyline, int points,
                   double root_radius, double tip_radius) {
  if (polyline.size() < 2) return;
  std::vector<dvec3> resampled;
  growth::resample_polyline(polyline, points, resampled);
  std::vector<glm::vec3> p(resampled.size());
  std::vector<float> r(resampled.size());
  for (std::size_t i = 0; i < resampled.size(); ++i) {
    p[i] = glm::vec3(resampled[i]);
    const double t = resampled.size() > 1 ? double(i) / double(resampled.size() - 1) : 0.0;
    r[i] = static_cast<float>(growth::taper_radius(t, root_radius, tip_radius));
  }
  r_strands.add_strand(p, r);
}

void push_strands_out(Strands& r_strands, double clearance, int keep_root) {
  for (std::size_t s = 0; s < r_strands.strand_count(); ++s) {
    auto pts = r_strands.strand_positions(s);
    for (std::size_t i = static_cast<std::size_t>(keep_root); i < pts.size(); ++i)
      pts[i] = glm::vec3(push_out(dvec3(pts[i]), clearance));
  }
}

}  // namespace coif::fidelity
