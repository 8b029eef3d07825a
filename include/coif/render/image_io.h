#pragma once
// Writing rendered frames through OpenImageIO. Both writers are atomic: they write a temporary
// file in the destination folder and rename it over the target, so a reader never sees half a
// file and a failed write leaves the old file in place.
#include <filesystem>

#include "coif/core/result.h"
#include "coif/render/hair_renderer.h"

namespace coif::render {

/// 8-bit RGBA PNG of image.rgba. Io error naming the path when the folder is missing or the
/// write fails.
Status write_png(const Image& image, const std::filesystem::path& path);

/// 2-channel float EXR ("angle", "coverage") of image.orientation. Bad input when the image has
/// no orientation AOV (render with RenderSettings::orientation_aov).
Status write_orientation_exr(const Image& image, const std::filesystem::path& path);

}  // namespace coif::render
