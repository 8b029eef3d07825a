#pragma once
// Internal: atomic image writes through one explicitly chosen OpenImageIO writer.
#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "coif/core/result.h"

namespace coif::imaging::detail {

/// Writes interleaved FLOAT pixels (spec.width x spec.height x spec.nchannels) with the writer
/// `plugin` ("png", "jpeg", "tiff", "openexr"), converting to spec.format, into a temporary file
/// beside `path` that is then renamed over it. Errors name `path`.
Status write_atomically(const std::filesystem::path& path, const char* plugin,
                        const OIIO::ImageSpec& spec, const float* pixels);

}  // namespace coif::imaging::detail
