#pragma once
// Writing a file so that a failure never damages what was there: the content goes to a
// temporary file beside the target (same folder, so the rename is atomic; same extension, so
// libraries that pick a writer by it still do), is flushed to disk, and only then renamed over
// the target; the folder is flushed too. On any failure the temporary file is removed and the
// previous file is untouched. Used by every writer that goes through a library taking a path
// (OpenMesh, OpenImageIO); coif::io and the project save add their own byte-level layers on top.
#include <filesystem>
#include <functional>

#include "coif/core/result.h"

namespace coif {

/// Calls `write(temporary_path)` and, when it succeeds, moves the result to `path`. A missing
/// folder is NotFound ("PATH: the folder F does not exist; create it first"); `write`'s own error
/// is returned as it is; a failed flush or rename is an Io error naming `path`.
Status write_file_atomically(const std::filesystem::path& path,
                             const std::function<Status(const std::filesystem::path&)>& write);

}  // namespace coif
