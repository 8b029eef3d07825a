// The canonical body as a signed-distance bound. Every primitive is Lipschitz 1 (exact distances,
// or ellipsoid bounds (|q/r| - 1) min(r)), and the polynomial smooth min/max keeps that, so the
// whole function never overestimates the distance: marching_tetrahedra relies on it to skip
// empty blocks, and the relaxation step uses its gradient to pull vertices back to the surface.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "coif/head/canonical_head.h"

namespace coif::head {
namespace {

using glm::dvec3;

double sphere(const dvec3& p, const dvec3& c, double r) { return glm::length(p - c) - r; }

// A bound, not the exact distance: zero on the ellipsoid and Lipschitz 1.
double ellipsoid(const dvec3& p, const dvec3& c, const dvec3& r) {
  return (glm::length((p - c) / r) - 1.0) * std::min({r.x, r.y, r.z});
}

// Ellipsoid turned by `angle` about +y (rotation keeps the Lipschitz bound).
double ellipsoid_yaw(const dvec3& p, const dvec3& c, const dvec3& r, double angle) {
  const dvec3 q = p - c;
  const double ca = std::cos(angle), sa = std::sin(angle);
  const dvec3 local(ca * q.x - sa * q.z, q.y, sa * q.x + ca * q.z);
  return (glm::length(local / r) - 1.0) * std::min({r.x, r.y, r.z});
}

double capsule(const dvec3& p, const dvec3& a, const dvec3& b, double r) {
  const dvec3 pa = p - a, ba = b - a;
  const double h = std::clamp(glm::dot(pa, ba) / glm::dot(ba, ba), 0.0, 1.0);
  return glm::length(pa - ba * h) - r;
}

// Exact distance to a cone with spherical caps of radii r1 (at a) and r2 (at b) (I. Quilez).
double round_cone(const dvec3& p, const dvec3& a, const dvec3& b, double r1, double r2) {
  const dvec3 ba = b - a;
  const double l2 = glm::dot(ba, ba);
  const double rr = r1 - r2;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const dvec3 pa = p - a;
  const double y = glm::dot(pa, ba);
  const double z = y - l2;
  const dvec3 xv = pa * l2 - ba * y;
  const double x2 = glm::dot(xv, xv);
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr > 0 ? 1.0 : (rr < 0 ? -1.0 : 0.0)) * rr * rr * x2;
  const double sz = z > 0 ? 1.0 : (z < 0 ? -1.0 : 0.0);
  const double sy = y > 0 ? 1.0 : (y < 0 ? -1.0 : 0.0);
  if (sz * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - r2;
  if (sy * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - r1;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

double round_box(const dvec3& p, const dvec3& half, double r) {
  const dvec3 q = glm::abs(p) - half;
  return glm::length(glm::max(q, dvec3(0.0))) + std::min(std::max({q.x, q.y, q.z}), 0.0) - r;
}

// Polynomial smooth minimum: a convex blend of the two gradients, so Lipschitz 1 is preserved.
double smin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
double smax(double a, double b, double k) { return -smin(-a, -b, k); }

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

double canonical_head_sdf(const glm::dvec3& p) {
  // Mirrored point for the paired features (eyes, cheeks, ears, jaw angles, trapezius).
  const dvec3 m(std::abs(p.x), p.y, p.z);

  // Cranium: crown y = 11, forehead z = 9, back z = -10.5, width 15.2.
  double head = ellipsoid(p, {0.0, 1.0, -0.75}, {7.6, 10.0, 9.75});
  head = smin(head, ellipsoid(p, {0.0, 3.1, 7.55}, {5.4, 1.25, 1.6}), 1.2);  // brow ridge

  // Lower face: jaw, chin (y = -12), angles of the jaw.
  double jaw = ellipsoid(p, {0.0, -5.0, 2.2}, {5.5, 6.0, 6.3});
  jaw = smin(jaw, ellipsoid(p, {0.0, -10.0, 6.0}, {2.4, 2.0, 2.3}), 1.5);
  jaw = smin(jaw, ellipsoid(m, {4.9, -7.6, 0.6}, {1.4, 2.0, 2.2}), 1.5);
  head = smin(head, jaw, 2.0);
  head = smin(head, ellipsoid(m, {4.2, -0.6, 5.6}, {1.8, 1.3, 1.7}), 1.5);  // cheekbones

  // Eyes: sockets carved under the brow, eyeballs set into them.
  head = smax(head, -sphere(m, {3.1, 1.5, 8.7}, 1.35), 1.0);
  head = smin(head, sphere(m, {3.1, 1.3, 7.05}, 1.2), 0.6);

  // Nose (bridge to tip), its wings, lips.
  head = smin(head, round_cone(p, {0.0, 1.6, 8.5}, {0.0, -2.0, 10.0}, 0.55, 0.9), 0.8);
  head = smin(head, sphere(m, {1.15, -2.3, 9.0}, 0.75), 0.5);
  head = smin(head, ellipsoid(p, {0.0, -4.65, 8.2}, {2.2, 0.65, 0.9}), 0.7);
  head = smin(head, ellipsoid(p, {0.0, -5.85, 8.0}, {2.0, 0.7, 0.85}), 0.7);

  // Ears: flat ellipsoids turned so the back edge stands off the head, with a shallow hollow
  // (concha). Thinner ears or a deeper hollow let a 0.6 cm lattice tunnel through them (genus 1);
  // these keep the topology right for lattices up to 0.7 cm.
  double ear = ellipsoid_yaw(m, {7.8, -0.3, -0.9}, {1.0, 3.0, 1.8}, 20.0 * kDeg);
  ear = smax(ear, -sphere(m, {9.1, -0.6, -0.6}, 0.9), 0.4);
  head = smin(head, ear, 0.5);

  // Neck, leaning slightly forward at its base.
  double body = smin(head, capsule(p, {0.0, -4.0, -2.2}, {0.0, -19.0, -1.0}, 5.6), 2.5);

  // Torso: chest box, shoulder bar (x = +-20), trapezius slopes from neck to shoulder.
  double torso = round_box(p - dvec3(0.0, -35.0, -0.8), {11.0, 9.0, 4.0}, 6.0);
  torso = smin(torso, capsule(p, {-15.5, -22.5, -1.2}, {15.5, -22.5, -1.2}, 4.5), 4.0);
  torso = smin(torso, capsule(m, {2.5, -15.5, -2.5}, {14.0, -20.5, -2.0}, 3.2), 3.0);
  body = smin(body, torso, 3.0);

  // Flat bottom at y = -40 with a rounded rim.
  return smax(body, -40.0 - p.y, 2.0);
}

glm::dvec3 canonical_scalp_center() { return {0.0, 1.0, -0.75}; }

}  // namespace coif::head
