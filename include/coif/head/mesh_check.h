#pragma once
// Topological and geometric health of a triangle mesh: what the head stage requires of every
// mesh (closed, two-manifold, finite, outward) and the user-facing explanation when it fails.
#include <cstddef>
#include <string>

#include "coif/head/mesh.h"

namespace coif::head {

struct MeshCheck {
  std::size_t vertices = 0, faces = 0, edges = 0;
  std::size_t boundary_edges = 0;         ///< edges with one face (holes)
  std::size_t nonmanifold_faces = 0;      ///< faces OpenMesh had to detach on load (complex edges
                                          ///< or vertices; needs face status, see read_mesh)
  std::size_t nonmanifold_vertices = 0;   ///< vertices whose faces form more than one fan
  std::size_t nonfinite_vertices = 0;     ///< NaN or infinite coordinates
  std::size_t degenerate_faces = 0;       ///< zero-area triangles
  std::size_t isolated_vertices = 0;      ///< vertices with no face
  long euler_characteristic = 0;          ///< V - E + F (2 for a closed sphere-like mesh)
  double signed_volume = 0.0;             ///< cm^3, positive when faces point outward
  double area = 0.0;                      ///< cm^2
};

MeshCheck check_mesh(const TriMesh& mesh);

/// Empty when the mesh is fit to be a head (closed, manifold, finite, non-empty, outward);
/// otherwise one sentence per problem with how to fix it, e.g. "the mesh has 12 boundary edges
/// (it is open); close the holes, e.g. in Blender with Select > All by Trait > Non Manifold then
/// Face > Fill".
std::string describe_problems(const MeshCheck& check);

}  // namespace coif::head
