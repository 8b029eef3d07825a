#include "coif/head/mesh_arrays.h"

namespace coif::head {

MeshArrays mesh_arrays(const TriMesh& mesh) {
  MeshArrays a;
  a.positions.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    a.positions.emplace_back(p[0], p[1], p[2]);
  }
  a.indices.reserve(mesh.n_faces() * 3);
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f)) a.indices.push_back(static_cast<std::uint32_t>(v.idx()));
  return a;
}

}  // namespace coif::head
