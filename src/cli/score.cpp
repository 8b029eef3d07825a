#include "score.h"

#include "coif/imaging/hair_mask.h"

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
  // One hair-mask module for the score and the volume's photo hull (imaging/hair_mask.h).
  Result<imaging::HairMask> mask = [&]() -> Result<imaging::HairMask> {
    if (photo.empty() || field.width != photo.width || field.height != photo.height)
      return bad_input(fmt::format("the orientation field ({}x{}) is not the photo's size ({}x{})",
                                   field.width, field.height, photo.width, photo.height));
    if (imaging::has_informative_alpha(photo)) return imaging::alpha_hair_mask(photo);
    imaging::TextureRegionParams t;
    t.confidence = params.confidence;
    t.texture = params.texture;
    t.texture_sigma = params.texture_sigma;
    t.energy_sigma = params.energy_sigma;
    t.close_radius = params.close_radius;
    t.open_radius = params.open_radius;
    t.min_part_fraction = params.min_part_fraction;
    return imaging::texture_hair_region(photo, field, t);
  }();
  if (!mask) return mask.error();
  return std::move(mask->pixels);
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
