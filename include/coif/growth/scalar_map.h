#pragma once
// A scalar over the scalp's uv square (head/scalp_uv.h): the length map and the density map of
// the growth stage. Either a constant, or a grey image stretched over [0,1]^2:
//   column x (left to right) <-> u = (x + 0.5) / width   (u = 0.5 front centre, seam at the back)
//   row y (top to bottom)    <-> v = (y + 0.5) / height  (row 0 at the crown, last row at the
//                                                          hairline)
// so an artist paints the map as the scalp unrolled with the crown at the top. Values are the
// grey levels as stored (integer files normalised to [0, 1], no sRGB decoding), clamped to
// [0, 1]; colour images are reduced to luminance. Sampling is bilinear between pixel centres,
// wrapping in u (the seam) and clamped in v.
#include <filesystem>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "coif/core/result.h"

namespace coif::growth {

struct ScalarMap {
  /// Value everywhere when `pixels` is empty.
  float constant = 1.0f;
  int width = 0;
  int height = 0;
  /// width * height values in [0, 1], row-major, row 0 at the crown (v = 0); empty = constant.
  std::vector<float> pixels;

  bool is_constant() const { return pixels.empty(); }
  /// Bilinear value at uv (u wraps, v clamps); `constant` when there is no image.
  float sample(glm::dvec2 uv) const;
  /// Smallest and largest value the map takes.
  float min_value() const;
  float max_value() const;
};

/// A map holding `value` everywhere.
inline ScalarMap constant_map(float value) {
  ScalarMap m;
  m.constant = value;
  return m;
}

/// Loads a grey (or colour, reduced to luminance) PNG, JPEG, TIFF or OpenEXR image safely
/// through coif::imaging::load_image. `field` names the project field in error messages, e.g.
/// "parameters.growth.length_map". NotFound when the file is missing, BadInput when it is not a
/// readable image or holds a non-finite value.
Result<ScalarMap> load_scalar_map(const std::filesystem::path& path, std::string_view field);

}  // namespace coif::growth
