#pragma once
// The sidecar `coif build --out NAME.hair` writes beside a .hair file, for tools that need what
// .hair cannot carry (the Blender add-on, src/blender/coif_hair): the file's units and axes, the
// project's hair colour and the head the hair grows on, with the scalp uv as texture coordinates.
//
//   NAME.hair.json   {"format": "coif-hair-sidecar", "version": 1, "generator": "Coif 0.1.0",
//                     "hair": "NAME.hair", "units": "cm", "up": "+y",
//                     "strand_count": S, "point_count": P,
//                     "hair_color": [r, g, b],            linear RGB in [0, 1]
//                     "project": "/abs/path/project.coif",
//                     "head": {"file": "NAME.head.ply", "vertex_count": V, "triangle_count": T,
//                              "uv": "scalp"}}           (no "head" key when there is none)
//   NAME.head.ply    binary little-endian PLY: vertex x y z (cm, +y up), nx ny nz (unit),
//                    s t (the scalp uv of coif/head/scalp_uv.h: u = 0.5 + azimuth / 2 pi with the
//                    seam at the back, v = polar / hairline polar, so v <= 1 exactly on the
//                    scalp); face: uchar-counted uint vertex_indices (always 3, counter-clockwise
//                    = front) and uchar scalp (1 for scalp faces).
// File names in the JSON are relative to its folder, so the three files move together.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/io/options.h"

namespace coif::io {

inline constexpr int kHairSidecarVersion = 1;

struct SidecarHead {
  MeshView mesh;                               ///< normals: #V unit normals (required here)
  std::span<const glm::vec2> uv;               ///< #V scalp uv
  std::span<const std::uint8_t> scalp_face;    ///< #T flags, 1 = scalp face
};

struct HairSidecar {
  std::filesystem::path hair;       ///< the .hair file it describes (only its name is stored)
  std::size_t strand_count = 0, point_count = 0;
  glm::dvec3 hair_color{0.0};       ///< linear RGB in [0, 1]
  std::filesystem::path project;    ///< the project built (stored absolute)
  std::optional<SidecarHead> head;
};

/// NAME.hair -> NAME.hair.json and NAME.head.ply.
std::filesystem::path sidecar_json_path(const std::filesystem::path& hair);
std::filesystem::path sidecar_head_path(const std::filesystem::path& hair);

/// The head as the PLY bytes described above. Errors (Internal) when the arrays disagree in size
/// or a triangle names a vertex that does not exist.
Result<std::vector<std::uint8_t>> encode_head_ply(const SidecarHead& head);

/// Writes the head PLY (when there is a head) and then the JSON, both atomically, beside
/// `sidecar.hair`.
Status write_hair_sidecar(const HairSidecar& sidecar);

}  // namespace coif::io
