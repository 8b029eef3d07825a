#pragma once
// glTF 2.0 (.gltf, .glb) hair through tinygltf. Core glTF has no curves, so the hair is one
// LINES primitive (mode 1):
//   indices   uint32 SCALAR, two per segment: (p, p+1) for consecutive points of a strand
//   POSITION  float VEC3 with min and max, METRES (Coif's cm / 100: glTF's unit is the metre,
//             so Blender and three.js show the hair at its true size without a node scale)
//   _WIDTH    float SCALAR per vertex: the fibre diameter (2 * radius), metres like POSITION
//   COLOR_0   float VEC3 linear RGB in [0,1], when the strands have colour
// on the node "hair", whose mesh carries extras {"coif": {"strand_count": S, "point_count": P,
// "units": "m", "width": "diameter"}}. Optionally a second node "head" holds a TRIANGLES mesh
// (POSITION with min/max, unit NORMAL, uint32 indices), also in metres. Both axes conventions
// agree (+y up, +z forward), so no rotation is applied.
//
// Reading accepts any glTF whose default scene (or, without scenes, whose meshes) hold LINES
// or LINE_STRIP primitives, applies node transforms, and rebuilds strands by chaining segments
// that share a vertex (see read_gltf). External files are read only from the .gltf's own folder.
#include <filesystem>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/io/options.h"

namespace coif::io {

/// Writes .gltf (with options.gltf_buffers) or .glb, by the extension of `path`; every file is
/// written atomically (for SeparateBin the .bin first, then the .gltf that names it). Refuses an
/// empty strand set (glTF accessors may not be empty) and invalid strands.
Status write_gltf(const Strands& strands, const std::filesystem::path& path,
                  const ExportOptions& options = {});

/// Reads hair from a .gltf or .glb (recognised by content: GLB starts with "glTF").
/// Strands: each LINES primitive's segments are chained through shared vertices (a strand runs
/// from a vertex no segment ends at, to one no segment starts from); a vertex that starts or ends
/// two segments, or a closed loop, is an error. LINE_STRIP primitives are one strand each.
/// Strands are ordered by their root's vertex index, so Coif's files read back in order.
/// Radius = _WIDTH / 2 (or options.default_radius_cm), COLOR_0 (float or normalised
/// integers, RGB or RGBA) when every hair primitive has one. TRIANGLES primitives are skipped.
/// Security: buffer and image URIs must be data: URIs or relative paths that stay inside the
/// file's folder (no "..", no absolute paths, no schemes, no symlinks leading out); the file and
/// its buffers together may not exceed options.max_file_bytes; images are never decoded.
Result<Strands> read_gltf(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace coif::io
