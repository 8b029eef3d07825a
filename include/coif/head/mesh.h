#pragma once
// The triangle mesh type every stage shares for heads, bodies and guide surfaces: OpenMesh's
// array-kernel triangle mesh with double-precision points and normals (centimetres).
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace coif::head {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Normal);
};

/// Triangle mesh, points in cm; vertex and face normals are always allocated (unit, outward once
/// update_normals() has run).
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

}  // namespace coif::head
