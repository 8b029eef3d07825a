#pragma once
// A guide surface (paper Sec. 3-4): a triangle mesh inside the hair volume with a flow vector
// per vertex, the direction hair runs there. Plain arrays, so the volume stage can borrow them
// (volume::SurfaceView) and the PLY writer and GUI can read them without OpenMesh; to_trimesh
// gives the OpenMesh form with the flow as a vertex property.
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/head/mesh.h"
#include "coif/project/document.h"

namespace coif::surfaces {

struct GuideSurface {
  std::string name;                   ///< for messages and the PLY: "surfaces[0]", "templates[1] (mohawk)"
  std::vector<glm::dvec3> vertices;   ///< #V positions, world cm
  std::vector<glm::ivec3> triangles;  ///< #T vertex index triples, counter-clockwise seen from
                                      ///< the side the grid's (row x column) normal points to
  std::vector<glm::dvec3> flow;       ///< #V unit flow vectors (root-to-tip direction)
  /// For surfaces built on a grid (woven or generated): vertex (r, c) is r * columns + c, rows run
  /// along the flow (r = 0 at the roots). 0 and 0 for free meshes (saved templates).
  int rows = 0;
  int columns = 0;
};

/// Checks the invariants every consumer relies on: #flow == #V, indices in range, no repeated
/// index in a triangle, finite positions, unit flows (|f| within 1e-6 of 1). BadInput naming the
/// surface and the first offending vertex or triangle.
Status check_surface(const GuideSurface& s);

/// The surface as an OpenMesh mesh (vertex i of the surface is vertex i of the mesh) with the
/// flow in the vertex property named "flow" (OpenMesh::Vec3d). Triangles OpenMesh refuses as
/// non-manifold are dropped and counted in r_dropped.
head::TriMesh to_trimesh(const GuideSurface& s, int* r_dropped = nullptr);

/// Reads back a mesh made by to_trimesh (or any mesh with a Vec3d "flow" vertex property).
/// BadInput when the property is missing.
Result<GuideSurface> from_trimesh(const head::TriMesh& mesh, std::string name);

/// The 4x4 matrix of a template placement: T * Rz * Ry * Rx * S (scale first, then the Euler
/// rotations X, then Y, then Z, in degrees, then the translation; document.h).
glm::dmat4 placement_matrix(const project::TemplateTransform& t);

/// The surface moved by the matrix: positions by M, flows by M's linear part, renormalised (a
/// flow is a tangent: it follows the surface under non-uniform scale). Triangles flip order
/// when the matrix mirrors (det < 0) so the winding stays consistent.
GuideSurface transformed(const GuideSurface& s, const glm::dmat4& m);

/// Bounding box of all vertices; false when there are none.
bool bounds(std::span<const GuideSurface> surfaces, glm::dvec3& r_min, glm::dvec3& r_max);

}  // namespace coif::surfaces
