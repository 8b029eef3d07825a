#include "score.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include <fmt/core.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace coif::cli {

namespace {

// A photo's alpha is a matte only when it says something: an all-opaque alpha (what renders
// over a background and most camera files have) carries no region.
bool has_informative_alpha(const imaging::Image& photo) {
  if (photo.channels != 2 && photo.channels != 4) return false;
  const std::size_t n = static_cast<std::size_t>(photo.width) * photo.height;
  for (std::size_t i = 0; i < n; ++i)
    if (photo.pixels[i * photo.channels + (photo.channels - 1)] < 0.999f) return true;
  return false;
}

void morph(cv::Mat& mask, int op, int radius) {
  if (radius <= 0) return;
  const cv::Mat disc =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
  cv::morphologyEx(mask, mask, op, disc);
}

}  // namespace

Result<std::vector<std::uint8_t>> photo_hair_region(const imaging::Image& photo,
                                                    const imaging::OrientationField& field,
                                                    const ScoreParams& params) {
  if (photo.empty() || field.width != photo.width || field.height != photo.height)
    return bad_input(fmt::format("the orientation field ({}x{}) is not the photo's size ({}x{})",
                                 field.width, field.height, photo.width, photo.height));
  const int w = photo.width, h = photo.height;
  std::vector<std::uint8_t> region(static_cast<std::size_t>(w) * h, 0);
  if (has_informative_alpha(photo)) {
    for (std::size_t i = 0; i < region.size(); ++i)
      region[i] = photo.pixels[i * photo.channels + (photo.channels - 1)] >= 0.5f ? 1 : 0;
    return region;
  }

  // Local RMS of the luminance's high-pass: strands are many fine edges, skin and backdrops
  // are smooth (see the header for why confidence alone is not enough).
  const imaging::Image gray = imaging::luminance(photo);
  cv::Mat lum(h, w, CV_32F, const_cast<float*>(gray.pixels.data()));
  cv::Mat blurred, high, energy;
  cv::GaussianBlur(lum, blurred, cv::Size(), params.texture_sigma);
  cv::subtract(lum, blurred, high);
  cv::multiply(high, high, high);
  cv::GaussianBlur(high, energy, cv::Size(), params.energy_sigma);

  cv::Mat mask(h, w, CV_8U, region.data());  // wraps `region`: morphology writes into it
  const float texture2 = params.texture * params.texture;
  for (int y = 0; y < h; ++y) {
    const float* e = energy.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const std::size_t i = field.index(x, y);
      mask.at<std::uint8_t>(y, x) =
          field.confidence[i] >= params.confidence && e[x] >= texture2 ? 1 : 0;
    }
  }
  morph(mask, cv::MORPH_CLOSE, params.close_radius);
  morph(mask, cv::MORPH_OPEN, params.open_radius);
  if (params.min_part_fraction > 0) {
    cv::Mat labels, stats, centroids;
    const int parts = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    int largest = 0;
    for (int c = 1; c < parts; ++c) largest = std::max(largest, stats.at<int>(c, cv::CC_STAT_AREA));
    std::vector<std::uint8_t> keep(static_cast<std::size_t>(parts), 0);
    for (int c = 1; c < parts; ++c)
      keep[c] = stats.at<int>(c, cv::CC_STAT_AREA) >= params.min_part_fraction * largest;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (!keep[labels.at<int>(y, x)]) mask.at<std::uint8_t>(y, x) = 0;
  }
  // morphologyEx may reallocate only if the size changed; it does not, but be safe.
  if (mask.data != region.data()) std::memcpy(region.data(), mask.data, region.size());
  return region;
}

Result<std::vector<std::uint8_t>> rendered_silhouette(const std::vector<float>& aov, int width,
                                                      int height, const ScoreParams& params) {
  const std::size_t n = static_cast<std::size_t>(std::max(0, width)) * std::max(0, height);
  if (n == 0 || aov.size() != 2 * n)
    return bad_input(fmt::format("score: the rendered orientation has {} values, expected {} ({}x{}x2)",
                                 aov.size(), 2 * n, width, height));
  std::vector<std::uint8_t> silhouette(n);
  for (std::size_t i = 0; i < n; ++i) silhouette[i] = aov[2 * i + 1] >= params.silhouette_coverage;
  cv::Mat mask(height, width, CV_8U, silhouette.data());
  morph(mask, cv::MORPH_CLOSE, params.close_radius);
  if (mask.data != silhouette.data()) std::memcpy(silhouette.data(), mask.data, n);
  return silhouette;
}

Result<ViewScore> score_view(const imaging::OrientationField& field,
                             const std::vector<std::uint8_t>& region,
                             const std::vector<std::uint8_t>& silhouette,
                             const std::vector<float>& aov, const ScoreParams& params) {
  const std::size_t n = static_cast<std::size_t>(field.width) * field.height;
  if (field.empty() || region.size() != n || silhouette.size() != n || aov.size() != 2 * n)
    return bad_input(fmt::format(
        "score: the photo field is {}x{} ({} pixels) but the hair region has {}, the rendered "
        "silhouette {} and the rendered orientation {} values (expected {})",
        field.width, field.height, n, region.size(), silhouette.size(), aov.size(), 2 * n));
  ViewScore s;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool rendered = silhouette[i] != 0;
    const bool photo = region[i] != 0;
    s.rendered_hair += rendered;
    s.photo_hair += photo;
    s.intersection += rendered && photo;
    if (aov[2 * i + 1] >= params.coverage && photo && field.confidence[i] >= params.confidence) {
      sum += imaging::angle_difference(aov[2 * i], field.angle[i]);
      ++s.compared;
    }
  }
  const std::int64_t uni = s.photo_hair + s.rendered_hair - s.intersection;
  s.iou = uni > 0 ? static_cast<double>(s.intersection) / static_cast<double>(uni) : 0.0;
  s.angle_error_deg = s.compared > 0 ? sum / static_cast<double>(s.compared) * 180.0 / std::numbers::pi
                                     : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace coif::cli
