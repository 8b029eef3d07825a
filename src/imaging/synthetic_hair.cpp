#include "coif/imaging/synthetic_hair.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <system_error>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "coif/core/parallel.h"

namespace coif::imaging {
namespace {

constexpr double kPi = std::numbers::pi;

// splitmix64: a tiny, well-mixed hash, so every random number is a pure function of
// (seed, what it is for, index) and loops can run in parallel and still be deterministic.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
std::uint64_t hash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return mix(mix(mix(seed) ^ stream) ^ index);
}
double uniform01(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }
double gaussian(std::uint64_t h) {  // Box-Muller from two halves of the hash stream
  const double u1 = std::max(uniform01(mix(h)), 1e-300), u2 = uniform01(mix(h + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

enum Stream : std::uint64_t { kJitter = 1, kWidth, kBrightness, kNoise, kShading };

struct Flow {
  HairFlow kind;
  double ca, sa;  // main direction
  double amplitude, wave_k, cell;
  // psi at a point, pixels. s: along the main direction, q: across it.
  double psi(double x, double y) const {
    const double s = ca * x + sa * y, q = -sa * x + ca * y;
    switch (kind) {
      case HairFlow::Straight: return q;
      case HairFlow::Wavy: return q - amplitude * std::sin(wave_k * s);
      case HairFlow::Curly:
        return cell / kPi * std::sin(kPi * s / cell) * std::sin(kPi * q / cell);
    }
    return q;
  }
  // Which ringlet cell (curly) a point is in, so strands of equal psi in different cells differ.
  std::uint64_t cell_id(double x, double y) const {
    if (kind != HairFlow::Curly) return 0;
    const double s = ca * x + sa * y, q = -sa * x + ca * y;
    const auto i = static_cast<std::int64_t>(std::floor(s / cell));
    const auto j = static_cast<std::int64_t>(std::floor(q / cell));
    return mix(static_cast<std::uint64_t>(i) * 0x1F1F1F1Full ^ static_cast<std::uint64_t>(j));
  }
};

// Length of the overlap of a pixel's footprint [d - 0.5, d + 0.5] (across the strand) with the
// strand [-w/2, w/2]: the exact box-filtered coverage of a straight strand.
double coverage(double d, double w) {
  return std::max(0.0, std::min(d + 0.5, 0.5 * w) - std::max(d - 0.5, -0.5 * w));
}

Status validate(const SyntheticHairParams& p) {
  if (p.width < 16 || p.height < 16 || p.width > 8192 || p.height > 8192) {
    return bad_input(fmt::format("synthetic hair: size {} x {} must be within 16..8192 pixels",
                                 p.width, p.height));
  }
  if (!(p.strand_spacing >= 1.0f) || !(p.min_strand_width > 0.0f) ||
      !(p.max_strand_width >= p.min_strand_width)) {
    return bad_input("synthetic hair: need strand_spacing >= 1 and 0 < min_strand_width <= "
                     "max_strand_width (pixels)");
  }
  if (!(p.wave_length > 1.0f) || !(p.curl_cell > 4.0f) || !(p.wave_amplitude >= 0.0f)) {
    return bad_input("synthetic hair: need wave_length > 1, curl_cell > 4, wave_amplitude >= 0");
  }
  if (p.jpeg_quality < 0 || p.jpeg_quality > 100 || p.blur_sigma < 0 || p.noise_sigma < 0) {
    return bad_input("synthetic hair: jpeg_quality in 0..100, blur_sigma and noise_sigma >= 0");
  }
  return {};
}

}  // namespace

std::string_view to_string(HairFlow flow) {
  switch (flow) {
    case HairFlow::Straight: return "straight";
    case HairFlow::Wavy: return "wavy";
    case HairFlow::Curly: return "curly";
  }
  return "unknown";
}

Result<SyntheticHair> generate_synthetic_hair(const SyntheticHairParams& p) {
  COIF_TRY(validate(p));
  Flow flow{p.flow, std::cos(static_cast<double>(p.angle)), std::sin(static_cast<double>(p.angle)),
            p.flow == HairFlow::Wavy ? p.wave_amplitude : 0.0, 2.0 * kPi / p.wave_length,
            p.curl_cell};
  const int w = p.width, h = p.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;

  SyntheticHair out;
  out.true_angle.assign(n, 0.0f);
  out.strand_mask.assign(n, 0);
  std::vector<float> speed(n, 0.0f), radius(n, 0.0f);
  cv::Mat rgb(h, w, CV_32FC3);
  // Hair colour (a brown) times strand brightness; dark background of the same hue.
  const double hair[3] = {1.0, 0.72, 0.48};
  const double spacing = p.strand_spacing;

  parallel_for(0, h, [&](std::int64_t yi) {
    const int y = static_cast<int>(yi);
    cv::Vec3f* row = rgb.ptr<cv::Vec3f>(y);
    for (int x = 0; x < w; ++x) {
      const double px = x + 0.5, py = y + 0.5;  // pixel centre
      constexpr double e = 0.25;
      const double f = flow.psi(px, py);
      const double fxp = flow.psi(px + e, py), fxm = flow.psi(px - e, py);
      const double fyp = flow.psi(px, py + e), fym = flow.psi(px, py - e);
      const double gx = (fxp - fxm) / (2 * e), gy = (fyp - fym) / (2 * e);
      const double gxx = (fxp - 2 * f + fxm) / (e * e), gyy = (fyp - 2 * f + fym) / (e * e);
      const double gxy = (flow.psi(px + e, py + e) - flow.psi(px + e, py - e) -
                          flow.psi(px - e, py + e) + flow.psi(px - e, py - e)) / (4 * e * e);
      const double g = std::hypot(gx, gy);
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      // The strand runs perpendicular to grad psi: tangent (gy, -gx).
      double theta = std::atan2(-gx, gy);
      theta = std::fmod(theta + 2 * kPi, kPi);
      out.true_angle[i] = static_cast<float>(theta >= kPi ? 0.0 : theta);
      speed[i] = static_cast<float>(g);
      // Curvature of the level curve through this point.
      const double k = std::fabs(gxx * gy * gy - 2 * gxy * gx * gy + gyy * gx * gx) /
                       std::max(g * g * g, 1e-12);
      radius[i] = static_cast<float>(k > 1e-9 ? 1.0 / k : 1e9);

      // Nearest strands: levels k + jitter_k around psi / spacing.
      const std::uint64_t cell = flow.cell_id(px, py);
      const double t = f / spacing;
      const auto k0 = static_cast<std::int64_t>(std::floor(t));
      double value = p.background, top = 0.0;
      for (std::int64_t kk = k0 - 1; kk <= k0 + 2; ++kk) {
        const std::uint64_t id = static_cast<std::uint64_t>(kk) ^ cell;
        const double level = kk + 0.6 * (uniform01(hash(p.seed, kJitter, id)) - 0.5);
        const double d = std::fabs(t - level) * spacing / std::max(g, 1e-9);  // pixels
        const double width = p.min_strand_width + (p.max_strand_width - p.min_strand_width) *
                                                      uniform01(hash(p.seed, kWidth, id));
        const double c = coverage(d, width);
        if (c <= 0) continue;
        const double b = p.min_brightness + (p.max_brightness - p.min_brightness) *
                                                uniform01(hash(p.seed, kBrightness, id));
        value = value * (1 - c) + b * c;
        top = std::max(top, c);
      }
      out.strand_mask[i] = top >= 0.5 ? 1 : 0;
      // Slow shading over the head, as light falls off across a real photo.
      const double shade = 0.8 + 0.2 * std::sin(px * 0.011 + 1.3) * std::cos(py * 0.007 + 0.4);
      value *= shade;
      row[x] = cv::Vec3f(static_cast<float>(value * hair[0]), static_cast<float>(value * hair[1]),
                         static_cast<float>(value * hair[2]));
    }
  });

  float max_speed = 0;
  for (float s : speed) max_speed = std::max(max_speed, s);
  for (std::size_t i = 0; i < n; ++i) {
    if (speed[i] < p.min_flow_speed * max_speed || radius[i] < p.min_curvature_radius) {
      out.strand_mask[i] = 0;
    }
  }

  if (p.blur_sigma > 0) {
    cv::GaussianBlur(rgb, rgb, cv::Size(0, 0), p.blur_sigma, p.blur_sigma, cv::BORDER_REFLECT);
  }
  out.image = make_image(w, h, 3);
  parallel_for(0, h, [&](std::int64_t y) {
    const cv::Vec3f* row = rgb.ptr<cv::Vec3f>(static_cast<int>(y));
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3 + c;
        double v = row[x][c];
        if (p.noise_sigma > 0) v += p.noise_sigma * gaussian(hash(p.seed, kNoise, i));
        out.image.pixels[i] = static_cast<float>(std::clamp(v, 0.0, 1.0));
      }
    }
  });

  if (p.jpeg_quality > 0) {
    // Through the real JPEG codec and Coif's own loader, as a photo would come in.
    namespace fs = std::filesystem;
    static std::atomic<unsigned> counter{0};
    std::error_code ec;
    const fs::path temp = fs::temp_directory_path(ec) /
                          fmt::format("coif-synthetic-hair-{}-{}-{}.jpg",
                                      static_cast<long>(::getpid()), p.seed, counter++);
    if (ec) return io_error(fmt::format("synthetic hair: no temporary folder: {}", ec.message()));
    WriteImageOptions options;
    options.jpeg_quality = p.jpeg_quality;
    Status written = write_image(out.image, temp, options);
    if (!written) return written.error();
    auto loaded = load_image(temp);
    fs::remove(temp, ec);
    if (!loaded) return loaded.error();
    out.image = std::move(*loaded);
  }
  return out;
}

AngularError angular_error(const OrientationField& field, const std::vector<float>& true_angle,
                           const std::vector<std::uint8_t>& mask, int border) {
  std::vector<double> errors;
  for (int y = border; y < field.height - border; ++y) {
    for (int x = border; x < field.width - border; ++x) {
      const std::size_t i = field.index(x, y);
      if (i >= mask.size() || i >= true_angle.size() || !mask[i]) continue;
      errors.push_back(angle_difference(field.angle[i], true_angle[i]) * 180.0 / kPi);
    }
  }
  AngularError e;
  e.pixels = errors.size();
  if (errors.empty()) return e;
  double sum = 0;
  for (double v : errors) sum += v;
  e.mean_deg = sum / errors.size();
  std::sort(errors.begin(), errors.end());
  e.median_deg = errors[errors.size() / 2];
  e.p90_deg = errors[std::min(errors.size() - 1, errors.size() * 9 / 10)];
  return e;
}

}  // namespace coif::imaging
