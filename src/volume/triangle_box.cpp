#include "coif/volume/triangle_box.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace coif::volume {
namespace {

// Projections of the three (box-centred) vertices onto an axis against the box's projection
// radius: separated when the intervals are disjoint. Closed intervals, so touching overlaps.
inline bool separated(double p0, double p1, double p2, double radius) {
  const double lo = std::min({p0, p1, p2});
  const double hi = std::max({p0, p1, p2});
  return lo > radius || hi < -radius;
}

}  // namespace

bool triangle_box_overlap(const glm::dvec3& center, const glm::dvec3& h, const glm::dvec3& a,
                          const glm::dvec3& b, const glm::dvec3& c) {
  // Box-centred coordinates make the box symmetric, so each axis test is |projection| <= radius.
  const glm::dvec3 v0 = a - center, v1 = b - center, v2 = c - center;
  const glm::dvec3 e0 = v1 - v0, e1 = v2 - v1, e2 = v0 - v2;

  // 9 axes: box axis x triangle edge. For axis X x e = (0, -e.z, e.y) and so on; two of the three
  // projections coincide for each edge, which the min/max handles.
  const glm::dvec3 edges[3] = {e0, e1, e2};
  for (const glm::dvec3& e : edges) {
    // X x e = (0, -ez, ey)
    {
      const double p0 = -e.z * v0.y + e.y * v0.z, p1 = -e.z * v1.y + e.y * v1.z,
                   p2 = -e.z * v2.y + e.y * v2.z;
      const double r = h.y * std::abs(e.z) + h.z * std::abs(e.y);
      if (separated(p0, p1, p2, r)) return false;
    }
    // Y x e = (ez, 0, -ex)
    {
      const double p0 = e.z * v0.x - e.x * v0.z, p1 = e.z * v1.x - e.x * v1.z,
                   p2 = e.z * v2.x - e.x * v2.z;
      const double r = h.x * std::abs(e.z) + h.z * std::abs(e.x);
      if (separated(p0, p1, p2, r)) return false;
    }
    // Z x e = (-ey, ex, 0)
    {
      const double p0 = -e.y * v0.x + e.x * v0.y, p1 = -e.y * v1.x + e.x * v1.y,
                   p2 = -e.y * v2.x + e.x * v2.y;
      const double r = h.x * std::abs(e.y) + h.y * std::abs(e.x);
      if (separated(p0, p1, p2, r)) return false;
    }
  }
  // 3 axes: the box normals, i.e. the triangle's bounding box against the box.
  for (int d = 0; d < 3; ++d)
    if (separated(v0[d], v1[d], v2[d], h[d])) return false;
  // 1 axis: the triangle normal (plane / box overlap). A zero normal (degenerate triangle)
  // separates nothing, and the edge axes above already decide a segment.
  const glm::dvec3 n = glm::cross(e0, e1);
  const double dist = glm::dot(n, v0);
  const double r = h.x * std::abs(n.x) + h.y * std::abs(n.y) + h.z * std::abs(n.z);
  if (std::abs(dist) > r) return false;
  return true;
}

double clipped_triangle_area(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& a,
                             const glm::dvec3& b, const glm::dvec3& c, glm::dvec3* r_centroid) {
  // A triangle clipped by 6 half-spaces has at most 9 vertices.
  glm::dvec3 buf[2][12];
  int count = 3;
  buf[0][0] = a; buf[0][1] = b; buf[0][2] = c;
  int cur = 0;
  for (int plane = 0; plane < 6 && count > 0; ++plane) {
    const int axis = plane >> 1;
    const bool upper = plane & 1;
    const double bound = upper ? hi[axis] : lo[axis];
    auto inside = [&](const glm::dvec3& p) { return upper ? p[axis] <= bound : p[axis] >= bound; };
    const glm::dvec3* in = buf[cur];
    glm::dvec3* out = buf[cur ^ 1];
    int n_out = 0;
    for (int i = 0; i < count; ++i) {
      const glm::dvec3& p = in[i];
      const glm::dvec3& q = in[(i + 1) % count];
      const bool pin = inside(p), qin = inside(q);
      if (pin) out[n_out++] = p;
      if (pin != qin) {
        const double t = (bound - p[axis]) / (q[axis] - p[axis]);
        glm::dvec3 x = p + t * (q - p);
        x[axis] = bound;  // exactly on the plane despite rounding
        out[n_out++] = x;
      }
    }
    count = n_out;
    cur ^= 1;
  }
  if (count < 3) return 0.0;
  // Fan triangulation from the first vertex: area and area-weighted centroid.
  const glm::dvec3* poly = buf[cur];
  double area = 0.0;
  glm::dvec3 centroid(0.0);
  for (int i = 1; i + 1 < count; ++i) {
    const double t = 0.5 * glm::length(glm::cross(poly[i] - poly[0], poly[i + 1] - poly[0]));
    area += t;
    centroid += t * (poly[0] + poly[i] + poly[i + 1]) / 3.0;
  }
  if (r_centroid != nullptr && area > 0) *r_centroid = centroid / area;
  return area;
}

}  // namespace coif::volume
