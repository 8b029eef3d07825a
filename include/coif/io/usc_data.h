#pragma once
// USC-HairSalon's .data hair file (Hu et al. 2015 "Single-view hair modeling using a hairstyle
// database"), read and write. Little-endian, no header beyond the count:
//   int32 number of strands S
//   S times: int32 number of points n, then float[n][3] positions
// No widths or colours. Units: the database's heads are about 0.2 units wide, so Coif treats
// the file as metres, +y up (ImportOptions/ExportOptions::data_frame).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/io/options.h"

namespace coif::io {

/// Encodes strands as a .data file in `options.data_frame` (radius and colour are dropped).
Result<std::vector<std::uint8_t>> encode_usc_data(const Strands& strands,
                                                  const ExportOptions& options = {});

/// Decodes a .data file; `what` names it in messages. Every point gets
/// `options.default_radius_cm`. Strands of 0 or 1 points (the database stores bald scalp
/// samples that way) are dropped with one warning giving their number.
Result<Strands> decode_usc_data(std::span<const std::uint8_t> bytes, const std::string& what,
                                const ImportOptions& options = {});

Status write_usc_data(const Strands& strands, const std::filesystem::path& path,
                      const ExportOptions& options = {});
Result<Strands> read_usc_data(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace coif::io
