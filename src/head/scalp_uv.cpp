#include "coif/head/scalp_uv.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace coif::head {
namespace {

constexpr double kPi = std::numbers::pi;
glm::dvec3 P(const TriMesh& m, TriMesh::VertexHandle v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}
double wrap_pi(double a) { return std::remainder(a, 2 * kPi); }  // (-pi, pi]

}  // namespace

double azimuth_of(const glm::dvec3& d) { return std::atan2(d.x, d.z); }
double polar_of(const glm::dvec3& d) { return std::atan2(std::hypot(d.x, d.z), d.y); }
glm::dvec3 direction_of(double azimuth, double polar) {
  const double s = std::sin(polar);
  return {s * std::sin(azimuth), std::cos(polar), s * std::cos(azimuth)};
}

Result<ScalpParameterisation> make_scalp_parameterisation(const TriMesh& mesh,
                                                          const std::vector<unsigned char>& scalp_face,
                                                          const glm::dvec3& center) {
  auto is_scalp = [&](TriMesh::FaceHandle f) {
    return f.is_valid() && static_cast<std::size_t>(f.idx()) < scalp_face.size() &&
           scalp_face[static_cast<std::size_t>(f.idx())] != 0;
  };
  // Boundary halfedges of the scalp region, keyed by their start vertex.
  std::unordered_map<int, TriMesh::HalfedgeHandle> outgoing;
  std::size_t n_scalp = 0, n_boundary = 0;
  std::unordered_set<int> verts;
  std::unordered_set<int> edges;
  for (auto f : mesh.faces()) {
    if (!is_scalp(f)) continue;
    ++n_scalp;
    for (auto h : mesh.fh_range(f)) {
      verts.insert(mesh.to_vertex_handle(h).idx());
      edges.insert(mesh.edge_handle(h).idx());
      if (is_scalp(mesh.opposite_face_handle(h))) continue;
      ++n_boundary;
      const int from = mesh.from_vertex_handle(h).idx();
      if (!outgoing.emplace(from, h).second)
        return bad_input(fmt::format(
            "the scalp region is pinched at vertex {} (two pieces of it touch there); select a "
            "scalp that is one patch with a simple hairline",
            from));
    }
  }
  if (n_scalp == 0)
    return bad_input("the scalp region is empty; select the scalp's vertices (or its texture "
                     "range) so that at least one whole face lies inside it");
  if (n_boundary == 0)
    return bad_input("the scalp region covers the whole mesh; it needs a hairline (select only "
                     "the part of the head where hair grows)");
  const long euler = static_cast<long>(verts.size()) - static_cast<long>(edges.size()) +
                     static_cast<long>(n_scalp);

  // Walk the loop (scalp on the left, so seen from outside it runs counter-clockwise).
  std::vector<glm::dvec3> loop;
  auto h = outgoing.begin()->second;
  const auto start = h;
  do {
    loop.push_back(P(mesh, mesh.from_vertex_handle(h)));
    auto it = outgoing.find(mesh.to_vertex_handle(h).idx());
    if (it == outgoing.end()) return internal_error("scalp boundary walk lost its way");
    h = it->second;
  } while (h != start && loop.size() <= n_boundary);
  if (loop.size() != n_boundary) {
    std::unordered_set<int> seen;
    int loops = 0;
    for (const auto& [from, first] : outgoing) {
      if (seen.count(from)) continue;
      ++loops;
      auto g = first;
      while (seen.insert(mesh.from_vertex_handle(g).idx()).second)
        g = outgoing.at(mesh.to_vertex_handle(g).idx());
    }
    return bad_input(fmt::format(
        "the scalp region has {} boundary loops (holes or separate islands); it must be a single "
        "patch bounded by one hairline",
        loops));
  }
  if (euler != 1)
    return bad_input(fmt::format(
        "the scalp region is not a disc (Euler characteristic {}, expected 1); select one patch "
        "without holes or handles",
        euler));

  // Seen from above, a scalp on top of its centre winds once counter-clockwise: azimuth must
  // increase at every step and make exactly one turn.
  double winding = 0.0;
  std::size_t backward = 0;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double step = wrap_pi(azimuth_of(loop[(i + 1) % n] - center) - azimuth_of(loop[i] - center));
    winding += step;
    backward += step <= 0.0;
  }
  const auto c = fmt::format("({:.2f}, {:.2f}, {:.2f})", center.x, center.y, center.z);
  if (std::abs(winding) < kPi)
    return bad_input(fmt::format("the hairline does not go around the scalp centre {}; the "
                                 "centre must lie under the middle of the scalp",
                                 c));
  if (winding < 0)
    return bad_input(fmt::format("the scalp region lies below its centre {} (or the mesh faces "
                                 "point inward); the scalp must be the top of the head, +y up",
                                 c));
  if (backward > 0)
    return bad_input(fmt::format(
        "the hairline doubles back {} times in azimuth seen from the scalp centre {}, so the "
        "scalp is not star-shaped about it; smooth the hairline or give a better scalp centre",
        backward, c));

  ScalpParameterisation s;
  s.center = center;
  std::size_t first = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (azimuth_of(loop[i] - center) < azimuth_of(loop[first] - center)) first = i;
  for (std::size_t i = 0; i < n; ++i) {
    s.boundary.push_back(loop[(first + i) % n]);
    s.boundary_azimuth.push_back(azimuth_of(s.boundary.back() - center));
  }
  return s;
}

double hairline_polar(const ScalpParameterisation& s, double azimuth) {
  const auto& az = s.boundary_azimuth;
  const std::size_t n = az.size();
  // Segment [i, i+1) holding the azimuth; the last segment wraps from the largest azimuth
  // through +-pi back to the smallest.
  std::size_t i = n - 1;
  if (azimuth >= az.front() && azimuth < az.back())
    i = static_cast<std::size_t>(std::upper_bound(az.begin(), az.end(), azimuth) - az.begin()) - 1;
  const glm::dvec3 a = s.boundary[i] - s.center, b = s.boundary[(i + 1) % n] - s.center;
  // Half-plane of this azimuth: signed distance sin(phi' - phi) r, negative at a, positive at b.
  const glm::dvec3 normal(std::cos(azimuth), 0.0, -std::sin(azimuth));
  const double sa = glm::dot(normal, a), sb = glm::dot(normal, b);
  const double t = sa == sb ? 0.0 : std::clamp(sa / (sa - sb), 0.0, 1.0);
  return polar_of(a + t * (b - a));
}

glm::dvec2 direction_uv(const ScalpParameterisation& s, const glm::dvec3& p) {
  const glm::dvec3 d = p - s.center;
  const double phi = azimuth_of(d);
  return {0.5 + phi / (2 * kPi), polar_of(d) / hairline_polar(s, phi)};
}

glm::dvec3 uv_direction(const ScalpParameterisation& s, const glm::dvec2& uv) {
  const double u = uv.x - std::floor(uv.x);
  const double phi = 2 * kPi * (u - 0.5);
  return direction_of(phi, std::clamp(uv.y, 0.0, 1.0) * hairline_polar(s, phi));
}

double scalp_area_density(const ScalpParameterisation& s, const glm::dvec2& uv, double r,
                          const glm::dvec3& normal) {
  const double u = uv.x - std::floor(uv.x);
  const double phi = 2 * kPi * (u - 0.5);
  const double theta_b = hairline_polar(s, phi);
  const double theta = std::clamp(uv.y, 0.0, 1.0) * theta_b;
  const glm::dvec3 d = direction_of(phi, theta);
  const double cosine = std::max(std::abs(glm::dot(normal, d)), 1e-6);
  return 2 * kPi * theta_b * r * r * std::sin(theta) / cosine;
}

glm::dvec3 fit_scalp_center(const TriMesh& mesh, const std::vector<unsigned char>& scalp_face) {
  // |p|^2 = 2 p.c + k, weighted by face area: a 4x4 linear least-squares problem.
  std::array<std::array<double, 5>, 4> a{};
  for (auto f : mesh.faces()) {
    if (static_cast<std::size_t>(f.idx()) >= scalp_face.size() || !scalp_face[static_cast<std::size_t>(f.idx())]) continue;
    glm::dvec3 q[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) q[k++] = P(mesh, v);
    const double w = 0.5 * glm::length(glm::cross(q[1] - q[0], q[2] - q[0]));
    const glm::dvec3 p = (q[0] + q[1] + q[2]) / 3.0;
    const double row[4] = {2 * p.x, 2 * p.y, 2 * p.z, 1.0};
    const double rhs = glm::dot(p, p);
    for (int r = 0; r < 4; ++r) {
      for (int cc = 0; cc < 4; ++cc) a[r][cc] += w * row[r] * row[cc];
      a[r][4] += w * row[r] * rhs;
    }
  }
  // Gaussian elimination with partial pivoting.
  for (int col = 0; col < 4; ++col) {
    int piv = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::abs(a[r][col]) > std::abs(a[piv][col])) piv = r;
    std::swap(a[col], a[piv]);
    if (std::abs(a[col][col]) < 1e-300) return glm::dvec3(0.0);
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      const double factor = a[r][col] / a[col][col];
      for (int cc = col; cc < 5; ++cc) a[r][cc] -= factor * a[col][cc];
    }
  }
  return {a[0][4] / a[0][0], a[1][4] / a[1][1], a[2][4] / a[2][2]};
}

}  // namespace coif::head
