#include "coif/render/level_of_detail.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/common.hpp>

#include "coif/core/parallel.h"

namespace coif::render {
namespace {

// Spreads the low 10 bits of v to every third bit (Morton encoding).
std::uint32_t spread3(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

std::uint32_t reverse_bits(std::uint32_t v, int bits) {
  std::uint32_t r = 0;
  for (int b = 0; b < bits; ++b) r |= ((v >> b) & 1u) << (bits - 1 - b);
  return r;
}

}  // namespace

LodOrder lod_order(const Strands& strands) {
  const std::size_t n = strands.strand_count();
  LodOrder order;
  if (n == 0) return order;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3& r = strands.positions[strands.offsets[i]];
    lo = glm::min(lo, r);
    hi = glm::max(hi, r);
  }
  const glm::vec3 extent = glm::max(hi - lo, glm::vec3(1e-6f));
  // One scale for all axes keeps the curve's cells cubes, so "every k-th along the curve" is
  // uniform in space rather than stretched along the longest axis.
  const float cell = std::max({extent.x, extent.y, extent.z}) / 1023.0f;
  std::vector<std::uint64_t> keyed(n);  // Morton code << 32 | strand: ties broken by index
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 q = (strands.positions[strands.offsets[i]] - lo) / cell;
    const auto c = [](float v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1023.0f)); };
    const std::uint32_t code = spread3(c(q.x)) | spread3(c(q.y)) << 1 | spread3(c(q.z)) << 2;
    keyed[i] = std::uint64_t(code) << 32 | i;
  }
  std::sort(keyed.begin(), keyed.end());
  int bits = 0;
  while ((std::size_t(1) << bits) < n) ++bits;
  // Position along the curve, bit-reversed: the van der Corput sequence over the curve, whose
  // every prefix is stratified (the first 2^-j of it is every 2^j-th strand along the curve).
  std::vector<std::uint64_t> priority(n);
  for (std::size_t r = 0; r < n; ++r)
    priority[r] = std::uint64_t(reverse_bits(static_cast<std::uint32_t>(r), bits)) << 32 |
                  (keyed[r] & 0xffffffffu);
  std::sort(priority.begin(), priority.end());
  order.rank.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    order.rank[priority[k] & 0xffffffffu] = static_cast<std::uint32_t>(k);
  return order;
}

std::vector<std::uint32_t> lod_subset(const LodOrder& order, float fraction) {
  const std::size_t n = order.rank.size();
  std::vector<std::uint32_t> subset;
  if (n == 0) return subset;
  const float f = std::isfinite(fraction) ? std::clamp(fraction, 0.0f, 1.0f) : 1.0f;
  const std::size_t keep = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::llround(double(f) * double(n))), 1, n);
  subset.reserve(keep);
  for (std::size_t i = 0; i < n; ++i)
    if (order.rank[i] < keep) subset.push_back(static_cast<std::uint32_t>(i));
  return subset;
}

RenderSettings interactive_settings(const RenderSettings& full, const LodState& state) {
  RenderSettings s = full;
  const float scale = std::isfinite(state.render_scale) ? std::clamp(state.render_scale, 0.01f, 1.0f) : 1.0f;
  const float fraction =
      std::isfinite(state.strand_fraction) ? std::clamp(state.strand_fraction, 1e-4f, 1.0f) : 1.0f;
  s.width = std::max<std::uint32_t>(16, static_cast<std::uint32_t>(std::lround(full.width * scale)));
  s.height = std::max<std::uint32_t>(16, static_cast<std::uint32_t>(std::lround(full.height * scale)));
  s.width = std::min(s.width, std::max<std::uint32_t>(full.width, 1));
  s.height = std::min(s.height, std::max<std::uint32_t>(full.height, 1));
  s.strand_density = full.strand_density / fraction;
  // Segments keep their length in pixels: half the resolution, every other point. On lavapipe
  // the triangle count, not the fragment count, is most of a frame's cost.
  s.point_stride = std::clamp<std::uint32_t>(
      static_cast<std::uint32_t>(std::lround(full.point_stride / scale)), 1, 4 * full.point_stride);
  // While moving, the eye does not resolve the order of more than a few layers; the tail
  // average takes the rest.
  s.k_nearest = std::min<std::uint32_t>(full.k_nearest, 4);
  if (s.shadow.enabled) {
    // Small: the thinned fibres are drawn up to 8 texels wide there (strand_density).
    s.shadow.map_size = std::min<std::uint32_t>(full.shadow.map_size, 256);
    s.shadow.opacity_map_size = std::min<std::uint32_t>(full.shadow.opacity_map_size, 128);
    s.shadow.pcf_radius = 0;
  }
  s.shading_model = ShadingModel::KajiyaKay;
  s.per_point_shading = true;
  s.orientation_aov = false;
  return s;
}

Image upscale(const Image& image, std::uint32_t width, std::uint32_t height) {
  Image out;
  out.width = width;
  out.height = height;
  out.stats = image.stats;
  if (width == 0 || height == 0 || image.width == 0 || image.height == 0) return out;
  const std::uint32_t sw = image.width, sh = image.height;
  struct Tap {
    std::uint32_t i0, i1;
    float t;
  };
  // Pixel centres aligned (the half-pixel convention), clamped at the border.
  auto taps = [](std::uint32_t src, std::uint32_t dst) {
    std::vector<Tap> v(dst);
    const float k = float(src) / float(dst);
    for (std::uint32_t d = 0; d < dst; ++d) {
      const float x = std::clamp((float(d) + 0.5f) * k - 0.5f, 0.0f, float(src - 1));
      const auto i0 = static_cast<std::uint32_t>(x);
      v[d] = {i0, std::min(i0 + 1, src - 1), x - float(i0)};
    }
    return v;
  };
  const std::vector<Tap> tx = taps(sw, width), ty = taps(sh, height);
  const std::size_t pixels = std::size_t(width) * height;
  const bool has_rgba = image.rgba.size() == std::size_t(sw) * sh * 4;
  const bool has_linear = image.linear.size() == std::size_t(sw) * sh * 4;
  const bool has_aov = image.orientation.size() == std::size_t(sw) * sh * 2;
  if (has_rgba) out.rgba.resize(pixels * 4);
  if (has_linear) out.linear.resize(pixels * 4);
  if (has_aov) out.orientation.resize(pixels * 2);
  parallel_for(0, height, [&](std::int64_t y) {
    const Tap& vy = ty[y];
    for (std::uint32_t x = 0; x < width; ++x) {
      const Tap& vx = tx[x];
      const std::size_t a = std::size_t(vy.i0) * sw + vx.i0, b = std::size_t(vy.i0) * sw + vx.i1,
                        c = std::size_t(vy.i1) * sw + vx.i0, d = std::size_t(vy.i1) * sw + vx.i1;
      const float wa = (1 - vx.t) * (1 - vy.t), wb = vx.t * (1 - vy.t), wc = (1 - vx.t) * vy.t,
                  wd = vx.t * vy.t;
      const std::size_t o = std::size_t(y) * width + x;
      for (int ch = 0; ch < 4; ++ch) {
        if (has_rgba)
          out.rgba[o * 4 + ch] = static_cast<std::uint8_t>(std::lround(
              wa * image.rgba[a * 4 + ch] + wb * image.rgba[b * 4 + ch] +
              wc * image.rgba[c * 4 + ch] + wd * image.rgba[d * 4 + ch]));
        if (has_linear)
          out.linear[o * 4 + ch] = wa * image.linear[a * 4 + ch] + wb * image.linear[b * 4 + ch] +
                                   wc * image.linear[c * 4 + ch] + wd * image.linear[d * 4 + ch];
      }
      if (has_aov) {
        const std::size_t n = std::size_t(vy.t < 0.5f ? vy.i0 : vy.i1) * sw +
                              (vx.t < 0.5f ? vx.i0 : vx.i1);
        out.orientation[o * 2] = image.orientation[n * 2];
        out.orientation[o * 2 + 1] = image.orientation[n * 2 + 1];
      }
    }
  });
  return out;
}

}  // namespace coif::render
