// Builds the canonical head: SDF -> marching tetrahedra on a coarse lattice (always a closed
// manifold of the right genus) -> adaptive isotropic remeshing projected onto the SDF (detail
// and triangle quality; OpenMesh's quadric decimater was 50x too slow for the ~100k-triangle
// lattice output) -> cut along the analytic hairline so the scalp is an exact union of faces.
#include "coif/head/canonical_head.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/head/marching_tetrahedra.h"
#include "coif/head/remesh.h"

namespace coif::head {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

dvec3 to_glm(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
OpenMesh::Vec3d to_om(const dvec3& p) { return {p.x, p.y, p.z}; }

// Lattice coordinates from lo to hi: spacing `fine` inside [fine_lo, fine_hi], growing linearly
// to `coarse` over `ramp` cm outside it (the torso needs no fine lattice).
std::vector<double> graded_axis(double lo, double hi, double fine_lo, double fine_hi, double fine,
                                double coarse, double ramp) {
  auto spacing = [&](double x) {
    const double outside = std::max({fine_lo - x, x - fine_hi, 0.0});
    return fine + (coarse - fine) * std::min(outside / ramp, 1.0);
  };
  std::vector<double> xs{lo};
  while (xs.back() < hi) {
    const double x = xs.back();
    const double step = spacing(x + 0.5 * spacing(x));
    if (hi - x < 1.5 * step) {
      if (hi - x > 0.75 * step) xs.push_back(0.5 * (x + hi));  // split the remainder evenly
      xs.push_back(hi);
      break;
    }
    xs.push_back(x + step);
  }
  return xs;
}

TriMesh to_trimesh(const std::vector<dvec3>& points, const std::vector<std::array<int, 3>>& tris) {
  TriMesh mesh;
  mesh.reserve(points.size(), points.size() * 3, tris.size());
  std::vector<TriMesh::VertexHandle> vh;
  vh.reserve(points.size());
  for (const dvec3& p : points) vh.push_back(mesh.add_vertex(to_om(p)));
  for (const auto& t : tris) mesh.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
  return mesh;
}

// Forward differences: the SDF is the expensive part of remeshing and f(p) is already known.
dvec3 sdf_gradient(const dvec3& p, double f) {
  constexpr double e = 1e-5;
  return dvec3(canonical_head_sdf(p + dvec3(e, 0, 0)) - f, canonical_head_sdf(p + dvec3(0, e, 0)) - f,
               canonical_head_sdf(p + dvec3(0, 0, e)) - f) /
         e;
}

// Newton steps along the gradient back onto the zero level set.
dvec3 project_to_surface(dvec3 p) {
  for (int it = 0; it < 4; ++it) {
    const double f = canonical_head_sdf(p);
    if (std::abs(f) < 1e-6) break;
    const dvec3 g = sdf_gradient(p, f);
    const double g2 = glm::dot(g, g);
    if (g2 < 1e-12) break;
    p -= (f / g2) * g;
  }
  return p;
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Target edge length (cm): fine where the face and ears carry detail, coarser on the cranium,
// coarse on the torso, which later stages only use as an obstacle.
double target_edge_length(const dvec3& p, double scale) {
  const double torso = smoothstep(-14.0, -20.0, p.y);        // 0 on the head, 1 on the torso
  double length = 0.5 + 0.2 * smoothstep(-9.0, -13.0, p.y) + 0.5 * torso;
  const double face = smoothstep(1.5, 4.5, p.z) * smoothstep(6.5, 5.0, std::abs(p.x)) *
                      smoothstep(-14.0, -12.0, p.y) * smoothstep(6.0, 4.5, p.y);
  const double ear = smoothstep(6.0, 7.0, std::abs(p.x)) * smoothstep(-4.5, -3.5, p.y) *
                     smoothstep(3.8, 2.8, p.y) * smoothstep(-3.8, -2.8, p.z) *
                     smoothstep(1.8, 0.8, p.z) * (1.0 - torso);
  length -= 0.2 * std::max(face, ear);
  return length * scale;
}

}  // namespace

double canonical_hairline_polar_angle(double azimuth) {
  // Polar angle of the hairline every 15 degrees of azimuth from the front (0) to the nape
  // (180), mirrored for the subject's right; a periodic Catmull-Rom spline in between.
  static constexpr double kKnots[13] = {49, 50, 53, 60, 70, 74, 73, 76, 92, 112, 124, 130, 132};
  const double deg = std::abs(std::remainder(azimuth, 2 * kPi)) / kDeg;  // 0..180
  auto knot = [](int i) {
    i = ((i % 24) + 24) % 24;          // 24 knots around the full circle
    return kKnots[i <= 12 ? i : 24 - i];
  };
  const double s = deg / 15.0;
  const int i = std::min(11, static_cast<int>(std::floor(s)));
  const double t = s - i;
  const double p0 = knot(i - 1), p1 = knot(i), p2 = knot(i + 1), p3 = knot(i + 2);
  const double value = 0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t +
                              (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
  return value * kDeg;
}

namespace {

// Signed hairline function: negative on the scalp (polar angle inside the hairline).
double hairline_value(const dvec3& p) {
  const dvec3 d = p - canonical_scalp_center();
  const double polar = std::atan2(std::hypot(d.x, d.z), d.y);
  return polar - canonical_hairline_polar_angle(std::atan2(d.x, d.z));
}

// Root of the hairline function on the segment a-b (values of opposite sign at the ends).
double segment_root(const dvec3& a, const dvec3& b) {
  double lo = 0.0, hi = 1.0;
  const bool a_negative = hairline_value(a) < 0;
  for (int it = 0; it < 48; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((hairline_value(a + mid * (b - a)) < 0) == a_negative ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Cuts the mesh along the hairline so the scalp is an exact set of faces. Vertices close to the
// hairline are first slid onto it along an edge (no slivers), then every triangle that still
// straddles the hairline is split at the edge crossings.
CanonicalHead cut_along_hairline(TriMesh& mesh) {
  const std::size_t nv = mesh.n_vertices();
  std::vector<dvec3> points(nv);
  std::vector<int> sign(nv);
  for (auto v : mesh.vertices()) {
    points[static_cast<std::size_t>(v.idx())] = to_glm(mesh.point(v));
    sign[static_cast<std::size_t>(v.idx())] = hairline_value(points[static_cast<std::size_t>(v.idx())]) < 0 ? -1 : 1;
  }
  mesh.update_face_normals();
  for (auto v : mesh.vertices()) {
    const auto i = static_cast<std::size_t>(v.idx());
    double best_t = 0.25;  // slide at most a quarter of an edge
    dvec3 best(0.0);
    for (auto w : mesh.vv_range(v)) {
      const auto j = static_cast<std::size_t>(w.idx());
      if (sign[j] == 0 || sign[j] == sign[i]) continue;
      const double t = segment_root(points[i], points[j]);
      if (t < best_t) {
        best_t = t;
        best = points[i] + t * (points[j] - points[i]);
      }
    }
    if (best_t >= 0.25) continue;
    // Refuse a slide that would turn an incident face over.
    bool ok = true;
    for (auto f : mesh.vf_range(v)) {
      dvec3 q[3];
      int k = 0;
      for (auto w : mesh.fv_range(f)) q[k++] = w == v ? best : points[static_cast<std::size_t>(w.idx())];
      const dvec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
      if (glm::dot(n, to_glm(mesh.normal(f))) <= 0.5 * glm::length(n)) ok = false;
    }
    if (!ok) continue;
    points[i] = best;
    sign[i] = 0;
    mesh.set_point(v, to_om(best));
  }

  std::map<std::pair<int, int>, int> crossing;
  auto cut_vertex = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto [it, inserted] = crossing.try_emplace(key, static_cast<int>(points.size()));
    if (inserted) {
      const dvec3 pa = points[static_cast<std::size_t>(key.first)], pb = points[static_cast<std::size_t>(key.second)];
      points.push_back(pa + segment_root(pa, pb) * (pb - pa));
      sign.push_back(0);
    }
    return it->second;
  };
  std::vector<std::array<int, 3>> tris;
  std::vector<unsigned char> scalp;
  auto emit_polygon = [&](const std::vector<int>& poly, bool is_scalp) {
    if (poly.size() < 3) return;
    if (poly.size() == 3) {
      tris.push_back({poly[0], poly[1], poly[2]});
      scalp.push_back(is_scalp);
      return;
    }
    // A quad: split along the shorter diagonal.
    const auto d02 = glm::length(points[static_cast<std::size_t>(poly[0])] - points[static_cast<std::size_t>(poly[2])]);
    const auto d13 = glm::length(points[static_cast<std::size_t>(poly[1])] - points[static_cast<std::size_t>(poly[3])]);
    const int s = d02 <= d13 ? 0 : 1;
    tris.push_back({poly[s], poly[s + 1], poly[(s + 2) % 4]});
    tris.push_back({poly[s], poly[(s + 2) % 4], poly[(s + 3) % 4]});
    scalp.push_back(is_scalp);
    scalp.push_back(is_scalp);
  };
  for (auto f : mesh.faces()) {
    int t[3], k = 0;
    for (auto v : mesh.fv_range(f)) t[k++] = v.idx();
    int negative = 0, positive = 0;
    for (int v : t) {
      negative += sign[static_cast<std::size_t>(v)] < 0;
      positive += sign[static_cast<std::size_t>(v)] > 0;
    }
    if (positive == 0 || negative == 0) {
      bool is_scalp = negative > 0;
      if (negative == 0 && positive == 0)  // all three on the hairline: decide by the centroid
        is_scalp = hairline_value((points[static_cast<std::size_t>(t[0])] + points[static_cast<std::size_t>(t[1])] + points[static_cast<std::size_t>(t[2])]) / 3.0) < 0;
      emit_polygon({t[0], t[1], t[2]}, is_scalp);
      continue;
    }
    std::vector<int> poly;
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      poly.push_back(a);
      if (sign[static_cast<std::size_t>(a)] * sign[static_cast<std::size_t>(b)] < 0) poly.push_back(cut_vertex(a, b));
    }
    std::vector<int> inside, outside;
    for (int v : poly) {
      if (sign[static_cast<std::size_t>(v)] <= 0) inside.push_back(v);
      if (sign[static_cast<std::size_t>(v)] >= 0) outside.push_back(v);
    }
    emit_polygon(inside, true);
    emit_polygon(outside, false);
  }
  CanonicalHead head;
  head.mesh = to_trimesh(points, tris);
  head.mesh.update_normals();
  head.scalp_face = std::move(scalp);
  return head;
}

}  // namespace

CanonicalHead build_canonical_head(const CanonicalHeadOptions& options) {
  const double h = options.grid_spacing;
  // Fine where the head is (|x| < 9.5, y > -15), twice as coarse on the shoulders and torso.
  const std::vector<double> xs = graded_axis(-21.5, 21.5, -9.5, 9.5, h, 2 * h, 2.0);
  const std::vector<double> ys = graded_axis(-41.5, 12.5, -15.0, 12.5, h, 2 * h, 2.0);
  const std::vector<double> zs = graded_axis(-12.5, 12.5, -12.5, 12.5, h, h, 1.0);
  const IndexedTriangles raw =
      marching_tetrahedra(xs, ys, zs, [](const dvec3& p) { return canonical_head_sdf(p); });

  TriMesh mesh = to_trimesh(raw.points, raw.triangles);
  RemeshOptions remesh;
  remesh.iterations = options.remesh_iterations;
  remesh.target_length = [&](const dvec3& p) { return target_edge_length(p, options.edge_scale); };
  remesh.project = [](const dvec3& p) { return project_to_surface(p); };
  remesh_isotropic(mesh, remesh);
  return cut_along_hairline(mesh);
}

}  // namespace coif::head
