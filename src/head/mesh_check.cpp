#include "coif/head/mesh_check.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace coif::head {

MeshCheck check_mesh(const TriMesh& mesh) {
  MeshCheck c;
  c.vertices = mesh.n_vertices();
  c.faces = mesh.n_faces();
  c.edges = mesh.n_edges();
  c.euler_characteristic = static_cast<long>(c.vertices) - static_cast<long>(c.edges) + static_cast<long>(c.faces);
  for (auto e : mesh.edges())
    if (mesh.is_boundary(e)) ++c.boundary_edges;
  if (mesh.has_face_status())
    for (auto f : mesh.faces())
      if (mesh.status(f).fixed_nonmanifold()) ++c.nonmanifold_faces;
  // A vertex is a single fan when circulating its halfedges reaches every face that uses it.
  std::vector<int> uses(mesh.n_vertices(), 0);
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f)) ++uses[static_cast<std::size_t>(v.idx())];
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) ++c.nonfinite_vertices;
    int fan = 0;
    for (auto f : mesh.vf_range(v)) {
      (void)f;
      ++fan;
    }
    const int all = uses[static_cast<std::size_t>(v.idx())];
    if (all == 0) ++c.isolated_vertices;
    else if (fan != all || !mesh.is_manifold(v)) ++c.nonmanifold_vertices;
  }
  for (auto f : mesh.faces()) {
    OpenMesh::Vec3d q[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) q[k++] = mesh.point(v);
    const OpenMesh::Vec3d n = (q[1] - q[0]) % (q[2] - q[0]);
    const double a = 0.5 * n.norm();
    if (!(a > 0.0)) ++c.degenerate_faces;
    if (std::isfinite(a)) c.area += a;
    const double v6 = OpenMesh::dot(q[0], q[1] % q[2]) / 6.0;
    if (std::isfinite(v6)) c.signed_volume += v6;
  }
  return c;
}

std::string describe_problems(const MeshCheck& c) {
  std::string out;
  auto add = [&](const std::string& s) {
    if (!out.empty()) out += " ";
    out += s;
  };
  if (c.faces == 0) {
    add("the mesh has no faces; export the head as a triangle or polygon mesh, not a point cloud "
        "or curves.");
    return out;
  }
  if (c.nonfinite_vertices > 0)
    add(fmt::format("{} vertices have NaN or infinite coordinates; fix or delete them in the "
                    "modelling program and export again.",
                    c.nonfinite_vertices));
  if (c.nonmanifold_faces > 0 || c.nonmanifold_vertices > 0)
    add(fmt::format(
        "the mesh is not manifold ({} faces on complex edges shared by more than two faces, {} "
        "vertices where separate fans of faces meet); make every edge border exactly two faces, "
        "e.g. in Blender with Select > All by Trait > Non Manifold, then delete or merge the "
        "extra faces.",
        c.nonmanifold_faces, c.nonmanifold_vertices));
  if (c.boundary_edges > 0)
    add(fmt::format("the mesh has {} boundary edges (it is open); close the holes, e.g. in "
                    "Blender with Select > All by Trait > Non Manifold then Face > Fill.",
                    c.boundary_edges));
  if (out.empty() && c.signed_volume <= 0.0)
    add(fmt::format("the mesh encloses a negative volume ({:.1f} cm^3), so its faces point "
                    "inward; flip the normals (Blender: Mesh > Normals > Recalculate Outside).",
                    c.signed_volume));
  return out;
}

}  // namespace coif::head
