#pragma once
// Reading and writing triangle meshes (OBJ, PLY, OFF, STL through OpenMesh::IO) with errors a
// user can act on: every message starts with the file name and says what is wrong and how to
// fix it.
#include <array>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "coif/core/result.h"
#include "coif/head/mesh.h"

namespace coif::head {

/// True for .obj, .ply, .off and .stl (any letter case).
bool is_supported_mesh_extension(const std::filesystem::path& path);

struct MeshFile {
  TriMesh mesh;  ///< vertices in file order (STL files are welded by position first)
  /// Texture coordinates per face corner (#F by 3, corners in mesh.fv_range order), when the
  /// file has any (per-corner OBJ vt, or per-vertex texcoords); empty otherwise.
  std::vector<std::array<glm::dvec2, 3>> corner_uv;
};

/// Reads a mesh and refuses, with a message naming the file, one that is missing, empty, in an
/// unsupported format, unreadable, without faces, with NaN coordinates, non-manifold (OpenMesh
/// detaches faces on complex edges; they are counted), or open (boundary edges).
Result<MeshFile> read_mesh(const std::filesystem::path& path);

/// Writes the mesh (vertex normals included for OBJ, PLY, OFF; STL is ASCII) atomically: to a
/// temporary file in the same folder, then renamed over `path`, so a failed write never leaves a
/// half-written file. The format follows the extension.
Status write_mesh(const TriMesh& mesh, const std::filesystem::path& path);

}  // namespace coif::head
