#pragma once
// Options shared by every hair file format in coif::io: the coordinate frame of formats that
// carry no units (.hair, .data), what to do with attributes a format lacks, and read limits.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <glm/vec3.hpp>

namespace coif::io {

/// Which file axis points up. Coif is +y up; Z means the file is +z up (Blender, 3ds Max,
/// Cem Yuksel's published .hair models) and is rotated -90 degrees about x on import:
/// coif (x, y, z) = file (x, z, -y), the same map Blender's glTF exporter uses.
enum class UpAxis { Y, Z };

/// How coordinates in a format without units map to Coif's frame (cm, +y up).
struct FileFrame {
  float cm_per_unit = 1.0f;  ///< centimetres per file unit: 1 for cm, 100 for metres
  UpAxis up = UpAxis::Y;
};

/// File coordinates -> Coif coordinates (cm, +y up).
inline glm::vec3 to_coif(glm::vec3 p, const FileFrame& f) {
  if (f.up == UpAxis::Z) p = glm::vec3(p.x, p.z, -p.y);
  return p * f.cm_per_unit;
}
/// Coif coordinates (cm, +y up) -> file coordinates; the inverse of to_coif.
inline glm::vec3 from_coif(glm::vec3 p, const FileFrame& f) {
  p /= f.cm_per_unit;
  if (f.up == UpAxis::Z) p = glm::vec3(p.x, -p.z, p.y);
  return p;
}

/// The frames Coif assumes when a file does not say (documented in coif/io/strands_io.h):
/// .hair: cm, +y up (what Coif writes; use {1, UpAxis::Z} for Cem Yuksel's published models);
/// .data: metres, +y up (USC-HairSalon heads are about 0.2 units wide).
inline constexpr FileFrame kCyHairDefaultFrame{1.0f, UpAxis::Y};
inline constexpr FileFrame kUscDataDefaultFrame{100.0f, UpAxis::Y};

/// A triangle mesh to export beside the hair (the head, a body), as plain arrays so io does not
/// depend on the head stage's mesh type.
struct MeshView {
  std::span<const glm::vec3> positions;      ///< #V positions, cm
  std::span<const std::uint32_t> triangles;  ///< 3*#T vertex indices, counter-clockwise = front
  std::span<const glm::vec3> normals;        ///< empty (computed, area-weighted) or #V normals
};

/// Layout of a .gltf file's binary data (.glb always holds it in its BIN chunk).
enum class GltfBuffers {
  SeparateBin,  ///< hair.gltf + hair.bin beside it (the smaller, usual layout)
  Embedded,     ///< one self-contained hair.gltf with a base64 data: URI (a third larger)
};

struct ExportOptions {
  /// glTF: also write this mesh as its own node "head" (TRIANGLES with POSITION, NORMAL, indices).
  std::optional<MeshView> head;
  GltfBuffers gltf_buffers = GltfBuffers::SeparateBin;
  bool gltf_pretty_json = true;
  FileFrame hair_frame = kCyHairDefaultFrame;  ///< .hair coordinates and thickness
  FileFrame data_frame = kUscDataDefaultFrame; ///< .data coordinates
  /// .hair header "file info" text, cut to 87 bytes (the field is 88 bytes, NUL-padded).
  /// Empty: "Coif <version>: 1 unit = <cm_per_unit> cm, +<y|z> up".
  std::string hair_file_info;
};

struct ImportOptions {
  FileFrame hair_frame = kCyHairDefaultFrame;
  FileFrame data_frame = kUscDataDefaultFrame;
  /// Radius given to points of files that carry no width (.data, glTF without _WIDTH), cm.
  /// 0.0035 cm: a 70 micrometre fibre, a typical human scalp hair.
  float default_radius_cm = 0.0035f;
  /// Refuse files (and, for glTF, the sum of the file and its external buffers) larger than this.
  std::uint64_t max_file_bytes = std::uint64_t{1} << 30;
};

}  // namespace coif::io
