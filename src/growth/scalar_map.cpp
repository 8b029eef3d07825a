#include "coif/growth/scalar_map.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "coif/imaging/image.h"

namespace coif::growth {

float ScalarMap::sample(glm::dvec2 uv) const {
  if (pixels.empty()) return constant;
  // Continuous pixel coordinates with pixel centres at integers.
  const double x = uv.x * width - 0.5;
  const double y = std::clamp(uv.y * height - 0.5, 0.0, double(height - 1));
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  auto wrap = [this](long i) { return int(((i % width) + width) % width); };
  const int x0 = wrap(long(fx)), x1 = wrap(long(fx) + 1);
  const int y0 = int(fy), y1 = std::min(int(fy) + 1, height - 1);
  auto at = [this](int xx, int yy) { return double(pixels[std::size_t(yy) * width + xx]); };
  const double top = (1 - ax) * at(x0, y0) + ax * at(x1, y0);
  const double bottom = (1 - ax) * at(x0, y1) + ax * at(x1, y1);
  return float((1 - ay) * top + ay * bottom);
}

float ScalarMap::min_value() const {
  if (pixels.empty()) return constant;
  return *std::min_element(pixels.begin(), pixels.end());
}

float ScalarMap::max_value() const {
  if (pixels.empty()) return constant;
  return *std::max_element(pixels.begin(), pixels.end());
}

Result<ScalarMap> load_scalar_map(const std::filesystem::path& path, std::string_view field) {
  auto image = imaging::load_image(path);
  if (!image) {
    Error e = image.error();
    e.prepend(fmt::format("{} ({})", field, path.string()));
    return e;
  }
  const imaging::Image grey = imaging::luminance(*image);
  ScalarMap map;
  map.width = grey.width;
  map.height = grey.height;
  map.pixels.resize(std::size_t(grey.width) * grey.height);
  for (std::size_t i = 0; i < map.pixels.size(); ++i) {
    const float v = grey.pixels[i];
    if (!std::isfinite(v))
      return bad_input(fmt::format(
          "{} ({}): pixel {} is not a finite number; save the map as an 8- or 16-bit grey image",
          field, path.string(), i));
    map.pixels[i] = std::clamp(v, 0.0f, 1.0f);
  }
  return map;
}

}  // namespace coif::growth
