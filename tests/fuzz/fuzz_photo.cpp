// libFuzzer harness: photo bytes through the header checks (probe_image, what `coif check` runs)
// and the decoder (load_image, what `coif build` runs). The scratch file is named by the format
// its magic bytes claim, as a downloaded photo would be, so inputs reach the decoders rather than
// the extension mismatch message.
#include <cstddef>
#include <cstdint>
#include <span>

#include "coif/imaging/image.h"
#include "scratch_file.h"

namespace {

const char* extension_for(coif::imaging::ImageFormat f) {
  using coif::imaging::ImageFormat;
  switch (f) {
    case ImageFormat::Jpeg: return ".jpg";
    case ImageFormat::Tiff: return ".tif";
    case ImageFormat::OpenExr: return ".exr";
    default: return ".png";
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coif::imaging;
  const ImageFormat claimed = detect_image_format(std::span(data, size));
  const auto path = coif::fuzz::write_scratch(data, size, extension_for(claimed));
  // A 4 MP cap instead of 64 MP: the same checks, but an input declaring a big, highly
  // compressible image costs milliseconds instead of a gigabyte of floats per execution.
  LoadImageOptions options;
  options.max_pixels = 4LL * 1024 * 1024;
  const auto header = probe_image(path, options);
  const auto image = load_image(path, options);
  if (image) {
    // What decodes is what the header declared, within the limits, and every pixel is there.
    const auto& im = *image;
    if (im.width <= 0 || im.height <= 0 || im.channels < 1 || im.channels > 4) __builtin_trap();
    if (static_cast<std::int64_t>(im.width) * im.height > options.max_pixels) __builtin_trap();
    if (im.pixels.size() != static_cast<std::size_t>(im.width) * im.height * im.channels)
      __builtin_trap();
    // probe_image refuses only what load_image refuses (check must not reject a good photo).
    if (!header) __builtin_trap();
  }
  return 0;
}
