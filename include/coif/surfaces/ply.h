#pragma once
// Guide surfaces as one PLY file, for inspection in MeshLab/Blender and for tests.
// OpenMesh's PLY writer does not write custom float properties, so this writer is our own:
//
//   ply
//   format binary_little_endian 1.0        (or "ascii 1.0")
//   comment coif guide surfaces: N
//   comment surface 0: <name>              (one line per surface)
//   element vertex V
//   property float x / y / z               cm
//   property float flow_x / flow_y / flow_z   unit flow vector
//   property int surface                   index of the surface the vertex belongs to
//   element face F
//   property list uchar int vertex_indices
//   end_header
//
// All surfaces share one vertex and face list (vertex indices are offset per surface).
// Writes are atomic (temporary file + rename).
#include <filesystem>
#include <span>

#include "coif/core/result.h"
#include "coif/surfaces/guide_surface.h"

namespace coif::surfaces {

enum class PlyEncoding { BinaryLittleEndian, Ascii };

/// The PLY bytes (see above). Every surface is checked first (check_surface).
Result<std::vector<std::uint8_t>> surfaces_to_ply(std::span<const GuideSurface> surfaces,
                                                  PlyEncoding encoding);
Status write_surfaces_ply(std::span<const GuideSurface> surfaces,
                          const std::filesystem::path& path,
                          PlyEncoding encoding = PlyEncoding::BinaryLittleEndian);

}  // namespace coif::surfaces
