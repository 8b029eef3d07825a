#pragma once
// One entry point to export and import hair strands, picking the format by file extension.
//
//   extension  write  read   units in the file              width
//   .gltf      yes    yes    metres, +y up (glTF's own)     _WIDTH = diameter, metres
//   .glb       yes    yes    metres, +y up                  _WIDTH = diameter, metres
//   .hair      yes    yes    options.hair_frame: cm, +y up  thickness = diameter, file units
//   .data      yes    yes    options.data_frame: m, +y up   none (default_radius_cm on read)
//   .usda      yes    no     cm (metersPerUnit 0.01), +y up widths = diameter, cm
//
// .hair and .data carry no units. Coif writes .hair in cm, +y up (Coif's own frame, so files
// round-trip exactly); Cem Yuksel's published models are +z up: read them with
// hair_frame = {1, UpAxis::Z}. USC-HairSalon .data heads are ~0.2 units wide: metres, +y up.
// Every writer is atomic (io/atomic_file.h). Writing an empty strand set is refused in every
// format: glTF cannot hold empty accessors, and an empty export is almost always a mistake.
#include <filesystem>
#include <span>
#include <string_view>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/io/options.h"

namespace coif::io {

/// Extensions write_strands accepts, lower case with the dot: .gltf .glb .hair .data .usda
std::span<const std::string_view> writable_strand_extensions();
/// Extensions read_strands accepts: .gltf .glb .hair .data
std::span<const std::string_view> readable_strand_extensions();

/// Validates `strands` and writes them in the format named by the extension of `path`
/// (case-insensitive). An unsupported extension is a bad_input error listing the supported ones.
Status write_strands(const Strands& strands, const std::filesystem::path& path,
                     const ExportOptions& options = {});

/// Reads strands (cm, +y up) from a file of a readable format; the result passes validate().
Result<Strands> read_strands(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace coif::io
