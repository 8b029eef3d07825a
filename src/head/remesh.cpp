#include "coif/head/remesh.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"

namespace coif::head {
namespace {

using glm::dvec3;
using VH = TriMesh::VertexHandle;
using HH = TriMesh::HalfedgeHandle;
using EH = TriMesh::EdgeHandle;
using FH = TriMesh::FaceHandle;

dvec3 P(const TriMesh& m, VH v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}
OpenMesh::Vec3d om(const dvec3& p) { return {p.x, p.y, p.z}; }

dvec3 face_normal_with(const TriMesh& m, FH f, VH moved_a, VH moved_b, const dvec3& q) {
  dvec3 p[3];
  int k = 0;
  for (VH v : m.fv_range(f)) p[k++] = (v == moved_a || v == moved_b) ? q : P(m, v);
  return glm::cross(p[1] - p[0], p[2] - p[0]);
}

dvec3 face_normal(const TriMesh& m, FH f) {
  dvec3 p[3];
  int k = 0;
  for (VH v : m.fv_range(f)) p[k++] = P(m, v);
  return glm::cross(p[1] - p[0], p[2] - p[0]);
}

bool normals_agree(const dvec3& before, const dvec3& after, double cos_limit) {
  const double lb = glm::length(before), la = glm::length(after);
  if (la <= 1e-14) return false;  // the face would degenerate
  if (lb <= 1e-14) return true;   // a degenerate face may only improve
  return glm::dot(before, after) >= cos_limit * lb * la;
}

void split_long_edges(TriMesh& m, const RemeshOptions& o) {
  const std::size_t ne = m.n_edges();  // new edges from splits are not revisited this pass
  for (std::size_t i = 0; i < ne; ++i) {
    const EH e(static_cast<int>(i));
    if (m.status(e).deleted()) continue;
    const HH h = m.halfedge_handle(e, 0);
    const dvec3 a = P(m, m.from_vertex_handle(h)), b = P(m, m.to_vertex_handle(h));
    const dvec3 mid = 0.5 * (a + b);
    if (glm::length(b - a) <= 4.0 / 3.0 * o.target_length(mid)) continue;
    m.split(e, om(mid));  // projected with everything else in the relaxation sweep
  }
}

void collapse_short_edges(TriMesh& m, const RemeshOptions& o) {
  const double cos_limit = std::cos(o.max_normal_change_deg * std::numbers::pi / 180.0);
  const std::size_t ne = m.n_edges();
  for (std::size_t i = 0; i < ne; ++i) {
    const EH e(static_cast<int>(i));
    if (m.status(e).deleted()) continue;
    HH h = m.halfedge_handle(e, 0);
    VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    const dvec3 a = P(m, v0), b = P(m, v1);
    const dvec3 mid = 0.5 * (a + b);
    const double target = o.target_length(mid);
    if (glm::length(b - a) >= 0.8 * target) continue;
    if (!m.is_collapse_ok(h)) {
      h = m.opposite_halfedge_handle(h);
      if (!m.is_collapse_ok(h)) continue;
      std::swap(v0, v1);
    }
    const dvec3 q = mid;  // projected in the relaxation sweep
    // The merged vertex must not create long edges or fold a face.
    bool ok = true;
    const double long_limit = 4.0 / 3.0 * target;
    for (VH v : {v0, v1}) {
      for (VH w : m.vv_range(v)) {
        if (w == v0 || w == v1) continue;
        if (glm::length(P(m, w) - q) > long_limit) { ok = false; break; }
      }
      if (!ok) break;
      for (FH f : m.vf_range(v)) {
        bool dying = false;
        for (VH w : m.fv_range(f)) dying |= (w == (v == v0 ? v1 : v0));
        if (dying) continue;  // the two faces on the edge vanish
        if (!normals_agree(face_normal(m, f), face_normal_with(m, f, v0, v1, q), cos_limit)) {
          ok = false;
          break;
        }
      }
      if (!ok) break;
    }
    if (!ok) continue;
    m.collapse(h);  // removes v0, keeps v1
    m.set_point(v1, om(q));
  }
}

int valence(const TriMesh& m, VH v) { return static_cast<int>(m.valence(v)); }

void flip_toward_valence_six(TriMesh& m, const RemeshOptions& o) {
  const double cos_limit = std::cos(o.max_normal_change_deg * std::numbers::pi / 180.0);
  for (EH e : m.edges()) {
    if (m.status(e).deleted() || !m.is_flip_ok(e)) continue;
    const HH h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    const VH a = m.to_vertex_handle(h0), b = m.to_vertex_handle(h1);
    const VH c = m.to_vertex_handle(m.next_halfedge_handle(h0));
    const VH d = m.to_vertex_handle(m.next_halfedge_handle(h1));
    if (c == d || m.find_halfedge(c, d).is_valid()) continue;
    const int va = valence(m, a), vb = valence(m, b), vc = valence(m, c), vd = valence(m, d);
    const int before = std::abs(va - 6) + std::abs(vb - 6) + std::abs(vc - 6) + std::abs(vd - 6);
    const int after = std::abs(va - 7) + std::abs(vb - 7) + std::abs(vc - 5) + std::abs(vd - 5);
    if (after >= before) continue;
    // Faces (b, a, c) and (a, b, d) become (a, c, d) and (c, b, d); the new pair must keep the
    // orientation, and an edge on a sharp crease stays.
    const dvec3 pa = P(m, a), pb = P(m, b), pc = P(m, c), pd = P(m, d);
    const dvec3 n_old1 = glm::cross(pa - pb, pc - pb), n_old2 = glm::cross(pb - pa, pd - pa);
    const dvec3 n_new1 = glm::cross(pc - pa, pd - pa), n_new2 = glm::cross(pb - pc, pd - pc);
    if (!normals_agree(n_old1, n_old2, cos_limit)) continue;  // a sharp crease: keep it
    const dvec3 n_old = n_old1 + n_old2;
    if (!normals_agree(n_old, n_new1, cos_limit) || !normals_agree(n_old, n_new2, cos_limit)) continue;
    m.flip(e);
  }
}

void relax_tangentially(TriMesh& m, const RemeshOptions& o) {
  m.update_normals();
  const auto nv = static_cast<std::int64_t>(m.n_vertices());
  std::vector<dvec3> next(static_cast<std::size_t>(nv));
  parallel_for(0, nv, [&](std::int64_t i) {
    const VH v(static_cast<int>(i));
    const dvec3 p = P(m, v);
    if (m.status(v).deleted()) {
      next[static_cast<std::size_t>(i)] = p;
      return;
    }
    // Area-weighted centroid of the one-ring's faces: steers toward even triangle areas.
    dvec3 sum(0.0);
    double weight = 0.0;
    for (FH f : m.vf_range(v)) {
      dvec3 q[3];
      int k = 0;
      for (VH w : m.fv_range(f)) q[k++] = P(m, w);
      const double area = 0.5 * glm::length(glm::cross(q[1] - q[0], q[2] - q[0]));
      sum += area * (q[0] + q[1] + q[2]) / 3.0;
      weight += area;
    }
    if (weight <= 0.0) {
      next[static_cast<std::size_t>(i)] = p;
      return;
    }
    const auto& nn = m.normal(v);
    const dvec3 n(nn[0], nn[1], nn[2]);
    dvec3 d = sum / weight - p;
    d -= n * glm::dot(n, d);
    next[static_cast<std::size_t>(i)] = o.project(p + d);
  });
  for (std::int64_t i = 0; i < nv; ++i)
    m.set_point(VH(static_cast<int>(i)), om(next[static_cast<std::size_t>(i)]));
}

}  // namespace

void remesh_isotropic(TriMesh& mesh, const RemeshOptions& options) {
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_face_status();
  for (int it = 0; it < options.iterations; ++it) {
    split_long_edges(mesh, options);
    collapse_short_edges(mesh, options);
    mesh.garbage_collection();
    flip_toward_valence_six(mesh, options);
    relax_tangentially(mesh, options);
  }
  mesh.garbage_collection();
  mesh.update_normals();
}

}  // namespace coif::head
