#include "coif/imaging/orientation_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "coif/core/parallel.h"

namespace coif::imaging {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// atan2 with |error| < 1e-5 rad (minimax polynomial on [0, 1], then octant folding) written
// branch-free so the per-pixel loop vectorises; std::atan2 was the slowest step of the field.
inline float fast_atan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = std::max(ax, ay), mn = std::min(ax, ay);
  const float t = mx > 0.0f ? mn / mx : 0.0f;
  const float s = t * t;
  float r = ((((-0.01172120f * s + 0.05265332f) * s - 0.11643287f) * s + 0.19354346f) * s -
             0.33262347f) * s + 0.99997726f;
  r *= t;
  r = ay > ax ? 0.5f * kPi - r : r;
  r = x < 0.0f ? kPi - r : r;
  return y < 0.0f ? -r : r;
}

int odd_window(float size) {
  int n = static_cast<int>(std::lround(size));
  if (n < 1) n = 1;
  if (n % 2 == 0) n += 1;
  return n;
}

cv::Mat gray_mat(const Image& image, Image& r_storage) {
  if (image.channels == 1) {
    return cv::Mat(image.height, image.width, CV_32F, const_cast<float*>(image.pixels.data()));
  }
  r_storage = luminance(image);
  return cv::Mat(r_storage.height, r_storage.width, CV_32F, r_storage.pixels.data());
}

// 1D Gaussian and its derivative as correlation kernels (cv::sepFilter2D correlates). The
// derivative is normalised so that it returns exactly 1 on a unit ramp f(t) = t.
void gaussian_kernels(float sigma, cv::Mat& r_smooth, cv::Mat& r_derivative) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0f * sigma)));
  const int n = 2 * radius + 1;
  r_smooth.create(n, 1, CV_32F);
  r_derivative.create(n, 1, CV_32F);
  double sum = 0, moment = 0;
  for (int i = 0; i < n; ++i) {
    const double t = i - radius;
    const double g = std::exp(-t * t / (2.0 * sigma * sigma));
    sum += g;
    moment += t * t * g;
  }
  for (int i = 0; i < n; ++i) {
    const double t = i - radius;
    const double g = std::exp(-t * t / (2.0 * sigma * sigma));
    r_smooth.at<float>(i) = static_cast<float>(g / sum);
    r_derivative.at<float>(i) = static_cast<float>(t * g / moment);
  }
}

void gradients(const cv::Mat& gray, const OrientationParams& params, cv::Mat& r_gx, cv::Mat& r_gy) {
  if (params.gradient_filter == GradientFilter::DerivativeOfGaussian) {
    cv::Mat g, dg;
    gaussian_kernels(params.gradient_sigma, g, dg);
    cv::sepFilter2D(gray, r_gx, CV_32F, dg, g, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
    cv::sepFilter2D(gray, r_gy, CV_32F, g, dg, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
    return;
  }
  cv::Mat src = gray;
  if (params.gradient_sigma > 0) {
    cv::GaussianBlur(gray, src, cv::Size(0, 0), params.gradient_sigma, params.gradient_sigma,
                     cv::BORDER_REFLECT);
  }
  // Scharr's weights (3, 10, 3) sum to 16 and its difference spans 2 pixels: scale to d/dx.
  cv::Scharr(src, r_gx, CV_32F, 1, 0, 1.0 / 32.0, 0.0, cv::BORDER_REFLECT);
  cv::Scharr(src, r_gy, CV_32F, 0, 1, 1.0 / 32.0, 0.0, cv::BORDER_REFLECT);
}

}  // namespace

Status validate(const OrientationParams& p) {
  if (p.window_x < 1 || p.window_y < 1 || p.window_x % 2 == 0 || p.window_y % 2 == 0) {
    return bad_input(fmt::format(
        "orientation window {} x {}: each side must be an odd number of pixels >= 1 (e.g. 7 7)",
        p.window_x, p.window_y));
  }
  if (p.window_x > 1001 || p.window_y > 1001) {
    return bad_input(fmt::format("orientation window {} x {}: at most 1001 pixels a side",
                                 p.window_x, p.window_y));
  }
  if (!(p.gradient_sigma >= 0.0f && p.gradient_sigma <= 50.0f) ||
      (p.gradient_filter == GradientFilter::DerivativeOfGaussian && p.gradient_sigma <= 0.0f)) {
    return bad_input(fmt::format(
        "orientation gradient sigma {}: must be in (0, 50] pixels (0 allowed only with the "
        "Scharr filter); 1 suits strands 1-3 pixels wide",
        p.gradient_sigma));
  }
  if (p.scales.empty()) {
    return bad_input("orientation scales: give at least one scale (1 is the plain window)");
  }
  for (float s : p.scales) {
    if (!(s > 0.0f && s <= 50.0f)) {
      return bad_input(fmt::format("orientation scale {}: each scale must be in (0, 50]", s));
    }
  }
  if (!(p.energy_floor >= 0.0f)) {
    return bad_input(fmt::format("orientation energy floor {}: must be >= 0", p.energy_floor));
  }
  return {};
}

Result<OrientationField> compute_orientation_field(const Image& image,
                                                   const OrientationParams& params) {
  if (image.empty() || image.channels < 1 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels) {
    return bad_input(fmt::format("orientation field: the image is empty or malformed ({} x {} x {})",
                                 image.width, image.height, image.channels));
  }
  COIF_TRY(validate(params));

  Image storage;
  const cv::Mat gray = gray_mat(image, storage);
  const int w = image.width, h = image.height;

  OrientationField field;
  field.width = w;
  field.height = h;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  field.angle.resize(n);
  field.confidence.resize(n);

  std::vector<cv::Size> windows;
  int box_radius = 0;
  for (float scale : params.scales) {
    windows.emplace_back(odd_window(params.window_x * scale), odd_window(params.window_y * scale));
    box_radius = std::max(box_radius, windows.back().height / 2);
  }
  cv::Mat g, dg;
  if (params.gradient_filter == GradientFilter::DerivativeOfGaussian) {
    gaussian_kernels(params.gradient_sigma, g, dg);
  }
  const int gradient_radius =
      params.gradient_filter == GradientFilter::DerivativeOfGaussian
          ? g.rows / 2
          : 1 + static_cast<int>(std::ceil(4.0f * params.gradient_sigma));
  // Rows of context a strip needs so its own rows come out as if the image were whole.
  const int margin = gradient_radius + box_radius;

  // The image is processed in strips of rows so the gradients, the tensor and its smoothed
  // copy stay in cache: whole-image passes were memory-bound (each plane is 16 MB at 4 MP).
  // Strips run on OpenCV's pool: the OpenCV filters inside a strip then run serially
  // (OpenCV serialises nested parallel regions) instead of oversubscribing the cores. The strip
  // height depends only on the parameters (at least 4x the context, so context rows cost at
  // most half again), never on the thread count, so results are the same on any machine load.
  const int kStrip = std::max(64, 4 * margin);
  const int strips = (h + kStrip - 1) / kStrip;
  const float floor = params.energy_floor;
  cv::parallel_for_(cv::Range(0, strips), [&](const cv::Range& range) {
    cv::Mat gx, gy, tensor, smoothed;
    for (int strip = range.start; strip < range.end; ++strip) {
      const int y0 = strip * kStrip, y1 = std::min(h, y0 + kStrip);
      const int a = std::max(0, y0 - margin), b = std::min(h, y1 + margin);
      // A view of the rows with context; OpenCV's filters read real pixels beyond a view's
      // rows where the parent has them and reflect only at the true image edge.
      const cv::Mat rows = gray.rowRange(a, b);
      if (params.gradient_filter == GradientFilter::DerivativeOfGaussian) {
        cv::sepFilter2D(rows, gx, CV_32F, dg, g, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
        cv::sepFilter2D(rows, gy, CV_32F, g, dg, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
      } else {
        gradients(rows, params, gx, gy);
      }
      tensor.create(b - a, w, CV_32FC3);  // (gx gx, gy gy, gx gy) per pixel
      for (int r = 0; r < b - a; ++r) {
        const float* px = gx.ptr<float>(r);
        const float* py = gy.ptr<float>(r);
        float* j = tensor.ptr<float>(r);
        for (int x = 0; x < w; ++x) {
          j[3 * x] = px[x] * px[x];
          j[3 * x + 1] = py[x] * py[x];
          j[3 * x + 2] = px[x] * py[x];
        }
      }
      for (std::size_t k = 0; k < windows.size(); ++k) {
        // The box filter is the paper's M x N neighbourhood, O(1) per pixel whatever its size.
        // At the strip's own edges it reflects, but those rows are context, never output.
        cv::boxFilter(tensor, smoothed, CV_32F, windows[k], cv::Point(-1, -1), true,
                      cv::BORDER_REFLECT);
        const bool first = k == 0;
        for (int y = y0; y < y1; ++y) {
          const float* j = smoothed.ptr<float>(y - a);
          float* angle = field.angle.data() + static_cast<std::size_t>(y) * w;
          float* conf = field.confidence.data() + static_cast<std::size_t>(y) * w;
          for (int x = 0; x < w; ++x) {
            const float jxx = j[3 * x], jyy = j[3 * x + 1], jxy = j[3 * x + 2];
            const float trace = jxx + jyy;
            const float d = jxx - jyy;
            const float gap = std::sqrt(d * d + 4.0f * jxy * jxy);  // l1 - l2
            float coherence = trace > floor ? gap / trace : 0.0f;
            coherence = std::min(coherence, 1.0f);
            // Dominant gradient orientation, turned by 90 degrees to lie along the strands.
            float theta = 0.5f * fast_atan2(2.0f * jxy, d) + 0.5f * kPi;  // in [0, pi]
            theta = theta >= kPi ? theta - kPi : theta;
            const bool better = first || coherence > conf[x];
            conf[x] = better ? coherence : conf[x];
            angle[x] = better ? theta : angle[x];
          }
        }
      }
    }
  });
  return field;
}

OrientationField compute_sobel_orientation(const Image& image) {
  Image storage;
  const cv::Mat gray = gray_mat(image, storage);
  cv::Mat gx, gy;
  cv::Sobel(gray, gx, CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REFLECT);
  cv::Sobel(gray, gy, CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REFLECT);
  OrientationField field;
  field.width = image.width;
  field.height = image.height;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  field.angle.resize(n);
  field.confidence.resize(n);
  for (int y = 0; y < image.height; ++y) {
    const float* px = gx.ptr<float>(y);
    const float* py = gy.ptr<float>(y);
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = field.index(x, y);
      field.angle[i] = wrap_angle(std::atan2(py[x], px[x]) + 0.5f * kPi);
      field.confidence[i] = (px[x] != 0.0f || py[x] != 0.0f) ? 1.0f : 0.0f;
    }
  }
  return field;
}

glm::vec2 direction(float angle) { return {std::cos(angle), std::sin(angle)}; }

glm::vec2 align_with(glm::vec2 d, glm::vec2 reference) {
  return d.x * reference.x + d.y * reference.y < 0.0f ? -d : d;
}

float wrap_angle(float angle) {
  float a = std::fmod(angle, kPi);
  if (a < 0.0f) a += kPi;
  if (a >= kPi) a -= kPi;  // fmod of values just below a multiple of pi can round up to pi
  return a;
}

float angle_difference(float a, float b) {
  const float d = wrap_angle(a - b);
  return std::min(d, kPi - d);
}

OrientationSample sample(const OrientationField& field, glm::vec2 p) {
  if (field.empty()) return {};
  const float u = std::clamp(p.x - 0.5f, 0.0f, static_cast<float>(field.width - 1));
  const float v = std::clamp(p.y - 0.5f, 0.0f, static_cast<float>(field.height - 1));
  const int x0 = static_cast<int>(u), y0 = static_cast<int>(v);
  const int x1 = std::min(x0 + 1, field.width - 1), y1 = std::min(y0 + 1, field.height - 1);
  const float fx = u - x0, fy = v - y0;
  const int xs[4] = {x0, x1, x0, x1};
  const int ys[4] = {y0, y0, y1, y1};
  const float ws[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  float sx = 0, sy = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t i = field.index(xs[k], ys[k]);
    const float c = ws[k] * field.confidence[i];
    sx += c * std::cos(2.0f * field.angle[i]);
    sy += c * std::sin(2.0f * field.angle[i]);
  }
  OrientationSample s;
  s.confidence = std::min(1.0f, std::sqrt(sx * sx + sy * sy));
  if (s.confidence > 0.0f) {
    s.angle = wrap_angle(0.5f * std::atan2(sy, sx));
  } else {
    // No confident neighbour: fall back to the nearest pixel's angle so callers still get one.
    const int xn = fx < 0.5f ? x0 : x1, yn = fy < 0.5f ? y0 : y1;
    s.angle = field.angle[field.index(xn, yn)];
  }
  return s;
}

glm::vec2 sample_direction(const OrientationField& field, glm::vec2 p) {
  return direction(sample(field, p).angle);
}

double analysis_scale(int width, int height) {
  return std::max(1.0, double(std::max(width, height)) / kAnalysisSize);
}

OrientationField resample_orientation_field(const OrientationField& field, int width, int height) {
  OrientationField out;
  if (field.empty() || width <= 0 || height <= 0) return out;
  out.width = width;
  out.height = height;
  out.angle.resize(std::size_t(width) * height);
  out.confidence.resize(out.angle.size());
  const float sx = float(field.width) / float(width), sy = float(field.height) / float(height);
  parallel_for(0, height, [&](std::int64_t y) {
    for (int x = 0; x < width; ++x) {
      const OrientationSample s =
          sample(field, {(float(x) + 0.5f) * sx, (float(y) + 0.5f) * sy});
      out.angle[out.index(x, int(y))] = s.angle;
      out.confidence[out.index(x, int(y))] = s.confidence;
    }
  });
  return out;
}

Image reduce_to_analysis_size(const Image& photo) {
  const double scale = analysis_scale(photo.width, photo.height);
  if (photo.empty() || scale <= 1.0) return photo;
  return resize_image(photo, std::max(1, int(std::lround(photo.width / scale))),
                      std::max(1, int(std::lround(photo.height / scale))));
}

Result<OrientationField> compute_photo_orientation_field(const Image& photo,
                                                         const OrientationParams& params) {
  if (analysis_scale(photo.width, photo.height) <= 1.0)
    return compute_orientation_field(photo, params);
  auto field = compute_orientation_field(reduce_to_analysis_size(photo), params);
  if (!field) return field.error();
  return resample_orientation_field(*field, photo.width, photo.height);
}

}  // namespace coif::imaging
