#pragma once
// Exporting the session's hair from a pipeline snapshot (pipeline_worker.h), the format chosen
// by the file's extension as `coif build --out` does (io/strands_io.h):
//   .glb .gltf  glTF 2.0 LINES with _WIDTH, metres; with the head mesh as its own node
//   .hair       Cem Yuksel's HAIR format, cm, +y up
//   .data       USC-HairSalon, metres, +y up
//   .usda       USD BasisCurves, cm
// Every writer is atomic: a failed export leaves an existing file untouched.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/session/pipeline_worker.h"

namespace coif::session {

struct ExportRequest {
  bool include_head = true;  ///< glTF only: the head mesh beside the hair (when there is one)
  /// Refuse to export strands that are not current (the last update failed or was cancelled
  /// after growth, so the snapshot's strands belong to an older revision of the document).
  bool require_current = true;
};

/// Extensions export_hair accepts, lower case with the dot (io::writable_strand_extensions).
std::span<const std::string_view> export_extensions();
/// True when `path`'s extension (case-insensitive) is one of export_extensions().
bool is_export_extension(const std::filesystem::path& path);

/// Writes `strands` to `path` in the format of its extension; `head` (optional) goes into glTF
/// files. BadInput naming the file and listing the formats for an unknown extension or none,
/// BadInput for an empty strand set; io's errors otherwise.
Status export_hair(const Strands& strands, const std::filesystem::path& path,
                   const DrawMesh* head = nullptr);

/// Exports the snapshot's final strands. BadInput when the snapshot has no strands yet, or
/// (request.require_current) when they are stale, saying why (the update's own message).
Status export_snapshot(const PipelineSnapshot& snapshot, const std::filesystem::path& path,
                       const ExportRequest& request = {});

}  // namespace coif::session
