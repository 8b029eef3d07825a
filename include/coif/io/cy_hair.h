#pragma once
// Cem Yuksel's HAIR file (www.cemyuksel.com/research/hairmodels), read and write. Little-endian:
//   bytes   0-3    "HAIR"
//   bytes   4-7    uint32 number of strands S
//   bytes   8-11   uint32 total number of points P
//   bytes  12-15   uint32 flags: bit 0 segments array, 1 points, 2 thickness, 3 transparency,
//                  4 colour (bits 5-31 reserved, 0)
//   bytes  16-19   uint32 default segments per strand (used without a segments array)
//   bytes  20-23   float default thickness   (without a thickness array)
//   bytes  24-27   float default transparency
//   bytes  28-39   float[3] default colour
//   bytes  40-127  char[88] file information
// then, each only when its flag is set and in this order: uint16 segments[S] (points - 1),
// float points[P][3], float thickness[P], float transparency[P], float colour[P][3].
// Thickness is the fibre's diameter, in file units (Coif's radius = thickness / 2).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/io/options.h"

namespace coif::io {

inline constexpr std::uint32_t kCyHairSegmentsBit = 1u << 0;
inline constexpr std::uint32_t kCyHairPointsBit = 1u << 1;
inline constexpr std::uint32_t kCyHairThicknessBit = 1u << 2;
inline constexpr std::uint32_t kCyHairTransparencyBit = 1u << 3;
inline constexpr std::uint32_t kCyHairColorBit = 1u << 4;
inline constexpr std::size_t kCyHairHeaderBytes = 128;

/// Encodes strands as a .hair file in `options.hair_frame`. Writes the segments array only when
/// strands differ in length (otherwise the header's default segments says it), thickness always,
/// colour when the strands have colour, no transparency (default 0: opaque). Errors when a strand
/// has more than 65536 points (segments are uint16).
Result<std::vector<std::uint8_t>> encode_cy_hair(const Strands& strands,
                                                 const ExportOptions& options = {});

/// Decodes a .hair file; `what` names it in messages (usually the file name). Coordinates and
/// thickness are mapped from `options.hair_frame`. Transparency is ignored; colour is kept when
/// the file has a colour array. Strands of fewer than 2 points are dropped with a warning.
Result<Strands> decode_cy_hair(std::span<const std::uint8_t> bytes, const std::string& what,
                               const ImportOptions& options = {});

Status write_cy_hair(const Strands& strands, const std::filesystem::path& path,
                     const ExportOptions& options = {});
Result<Strands> read_cy_hair(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace coif::io
