// libFuzzer harness: orientation-field files (`coif orient` output: 2-channel float OpenEXR or
// TIFF) through read_orientation_field, named .exr or .tif by their magic bytes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>

#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field_io.h"
#include "scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coif::imaging;
  const bool tiff = detect_image_format(std::span(data, size)) == ImageFormat::Tiff;
  const auto path = coif::fuzz::write_scratch(data, size, tiff ? ".tif" : ".exr");
  const auto field = read_orientation_field(path);
  if (!field) return 0;
  // A field that reads holds one angle in [0, pi) and one confidence in [0, 1] per pixel.
  const std::size_t n = static_cast<std::size_t>(field->width) * field->height;
  if (field->width <= 0 || field->height <= 0) __builtin_trap();
  if (field->angle.size() != n || field->confidence.size() != n) __builtin_trap();
  for (std::size_t i = 0; i < n; ++i) {
    const float a = field->angle[i], c = field->confidence[i];
    if (!(a >= 0.0f && a < std::numbers::pi_v<float>) || !(c >= 0.0f && c <= 1.0f))
      __builtin_trap();
  }
  return 0;
}
