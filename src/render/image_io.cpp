#include "coif/render/image_io.h"

#include "coif/core/atomic_write.h"

#include <fmt/format.h>
#include <OpenImageIO/imageio.h>

namespace coif::render {
namespace {

// The format follows the destination's extension (a .png name gets PNG even though OpenImageIO
// writes to the temporary name, which keeps the extension).
Status write_atomically(const std::filesystem::path& path, const OIIO::ImageSpec& spec,
                        OIIO::TypeDesc type, const void* pixels) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out)
    return bad_input(fmt::format("{}: OpenImageIO cannot write this file type ({}): use .png or .exr",
                                 path.string(), OIIO::geterror()));
  return write_file_atomically(path, [&](const std::filesystem::path& tmp) -> Status {
    if (!out->open(tmp.string(), spec) || !out->write_image(type, pixels) || !out->close())
      return io_error(fmt::format("{}: writing failed: {}", path.string(), out->geterror()));
    return {};
  });
}

}  // namespace

Status write_png(const Image& image, const std::filesystem::path& path) {
  if (image.width == 0 || image.rgba.size() != std::size_t(image.width) * image.height * 4)
    return bad_input(fmt::format("{}: the image has no RGBA pixels to write", path.string()));
  OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 4,
                       OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  return write_atomically(path, spec, OIIO::TypeDesc::UINT8, image.rgba.data());
}

Status write_orientation_exr(const Image& image, const std::filesystem::path& path) {
  if (image.orientation.size() != std::size_t(image.width) * image.height * 2 || image.width == 0)
    return bad_input(fmt::format(
        "{}: the image has no orientation AOV: render with RenderSettings::orientation_aov = true",
        path.string()));
  OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 2,
                       OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"angle", "coverage"};
  spec.attribute("compression", "zip");
  return write_atomically(path, spec, OIIO::TypeDesc::FLOAT, image.orientation.data());
}

Result<RenderStats> render_to_files(const Scene& scene, const Camera& camera,
                                    const RenderSettings& settings,
                                    const std::filesystem::path& png,
                                    const std::filesystem::path& orientation_exr,
                                    const ContextOptions& options) {
  RenderSettings s = settings;
  if (!orientation_exr.empty()) s.orientation_aov = true;
  auto renderer = HairRenderer::create(options);
  if (!renderer) return renderer.error();
  auto image = renderer->render(scene, camera, s);
  if (!image) return image.error();
  COIF_TRY(write_png(*image, png));
  if (!orientation_exr.empty()) COIF_TRY(write_orientation_exr(*image, orientation_exr));
  return image->stats;
}

}  // namespace coif::render
