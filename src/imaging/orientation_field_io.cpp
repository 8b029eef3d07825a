#include "coif/imaging/orientation_field_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "oiio_write.h"

namespace coif::imaging {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Status check_field_shape(const OrientationField& field, const std::string& name) {
  const std::size_t n = static_cast<std::size_t>(std::max(field.width, 0)) *
                        static_cast<std::size_t>(std::max(field.height, 0));
  if (field.empty() || field.angle.size() != n || field.confidence.size() != n) {
    return bad_input(fmt::format("{}: cannot write a malformed orientation field ({} x {})", name,
                                 field.width, field.height));
  }
  return {};
}

}  // namespace

Status write_orientation_field(const OrientationField& field, const std::filesystem::path& path) {
  const std::string name = path.string();
  COIF_TRY(check_field_shape(field, name));
  const std::string ext = lower_extension(path);
  const char* plugin = ext == ".exr" ? "openexr" : (ext == ".tif" || ext == ".tiff") ? "tiff" : nullptr;
  if (!plugin) {
    return bad_input(fmt::format(
        "{}: an orientation field is written as OpenEXR (.exr) or TIFF (.tif); change the "
        "extension",
        name));
  }
  OIIO::ImageSpec spec(field.width, field.height, 2, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"angle", "confidence"};
  spec.attribute("ImageDescription",
                 "coif orientation field: angle (radians in [0, pi), from +x toward +y rows, "
                 "along the strands), confidence (in [0, 1])");
  if (ext == ".exr") spec.attribute("compression", "zip");
  std::vector<float> interleaved(field.angle.size() * 2);
  for (std::size_t i = 0; i < field.angle.size(); ++i) {
    interleaved[2 * i] = field.angle[i];
    interleaved[2 * i + 1] = field.confidence[i];
  }
  return detail::write_atomically(path, plugin, spec, interleaved.data());
}

Result<OrientationField> read_orientation_field(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string ext = lower_extension(path);
  if (ext != ".exr" && ext != ".tif" && ext != ".tiff") {
    return bad_input(fmt::format(
        "{}: an orientation field is an OpenEXR (.exr) or TIFF (.tif) file written by `coif "
        "orient`",
        name));
  }
  LoadImageOptions options;
  options.apply_orientation = false;  // a field is stored in photo pixel order already
  auto image = load_image(path, options);
  if (!image) return image.error();
  if (image->channels != 2) {
    return bad_input(fmt::format(
        "{}: has {} channels; an orientation field has 2 (angle, confidence): write it with "
        "`coif orient`",
        name, image->channels));
  }
  OrientationField field;
  field.width = image->width;
  field.height = image->height;
  const std::size_t n = static_cast<std::size_t>(field.width) * field.height;
  field.angle.resize(n);
  field.confidence.resize(n);
  constexpr float kPi = std::numbers::pi_v<float>;
  for (std::size_t i = 0; i < n; ++i) {
    float a = image->pixels[2 * i];
    const float c = image->pixels[2 * i + 1];
    // Half-float or 8/16-bit storage rounds; accept a hair outside the ranges and clamp.
    if (!(a >= -1e-3f && a <= kPi + 1e-3f) || !(c >= -1e-3f && c <= 1.0f + 1e-3f)) {
      const int x = static_cast<int>(i % field.width), y = static_cast<int>(i / field.width);
      return bad_input(fmt::format(
          "{}: pixel ({}, {}) holds angle {} and confidence {}; an orientation field needs "
          "angles in [0, pi) radians and confidences in [0, 1]: recompute it with `coif orient`",
          name, x, y, a, c));
    }
    a = std::clamp(a, 0.0f, kPi);
    field.angle[i] = a >= kPi ? 0.0f : a;
    field.confidence[i] = std::clamp(c, 0.0f, 1.0f);
  }
  return field;
}

Image orientation_preview(const OrientationField& field) {
  Image rgb = make_image(field.width, field.height, 3);
  const std::size_t n = static_cast<std::size_t>(field.width) * field.height;
  for (std::size_t i = 0; i < n; ++i) {
    // HSV with hue = angle / pi of the full circle, saturation 1, value = confidence.
    const float h = std::clamp(field.angle[i] / std::numbers::pi_v<float>, 0.0f, 1.0f) * 6.0f;
    const float v = std::clamp(field.confidence[i], 0.0f, 1.0f);
    const int sector = std::min(static_cast<int>(h), 5);
    const float f = h - sector;
    const float up = v * f, down = v * (1.0f - f);
    float r = 0, g = 0, b = 0;
    switch (sector) {
      case 0: r = v; g = up; break;
      case 1: r = down; g = v; break;
      case 2: g = v; b = up; break;
      case 3: g = down; b = v; break;
      case 4: r = up; b = v; break;
      default: r = v; b = down; break;
    }
    rgb.pixels[3 * i] = r;
    rgb.pixels[3 * i + 1] = g;
    rgb.pixels[3 * i + 2] = b;
  }
  return rgb;
}

Status write_orientation_preview(const OrientationField& field, const std::filesystem::path& path) {
  const std::string name = path.string();
  COIF_TRY(check_field_shape(field, name));
  if (lower_extension(path) != ".png") {
    return bad_input(fmt::format("{}: the orientation preview is a PNG; use the .png extension",
                                 name));
  }
  return write_image(orientation_preview(field), path);
}

}  // namespace coif::imaging
