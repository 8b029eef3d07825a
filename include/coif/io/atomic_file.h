#pragma once
// Whole-file reads with a size limit, and atomic whole-file writes: a reader (or a crash) sees
// either the old file or the complete new one, never a half-written export.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "coif/core/result.h"

namespace coif::io {

/// Writes `bytes` to `path` atomically: a temporary file in the same folder (so rename stays on
/// one file system), fsync, rename over `path`, fsync of the folder. An existing file keeps its
/// permission bits; a new one gets 0666 minus the umask, like an ordinary create. On failure
/// the temporary file is removed and `path` is untouched.
Status write_file_atomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

/// Reads all of `path`. Refuses (bad_input) a file larger than `max_bytes` before reading it;
/// NotFound when it does not exist, Io when the system refuses.
Result<std::vector<std::uint8_t>> read_file(const std::filesystem::path& path,
                                            std::uint64_t max_bytes);

}  // namespace coif::io
