#include "coif/styling/wisps.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "coif/core/parallel.h"
#include "coif/styling/strand_ops.h"

namespace coif::styling {

Status check(const WispParams& p) {
  if (p.k < 1) return bad_input(fmt::format("wisps: k must be an integer >= 1, found {}", p.k));
  if (!(p.strength >= 0.0 && p.strength <= 1.0))
    return bad_input(fmt::format("wisps: strength must be in [0, 1], found {}", p.strength));
  if (!(p.exponent > 0.0) || !std::isfinite(p.exponent))
    return bad_input(fmt::format("wisps: exponent must be a finite number > 0, found {}", p.exponent));
  if (p.feature_points < 2 || p.feature_points > 64)
    return bad_input(fmt::format("wisps: feature_points must be in [2, 64], found {}", p.feature_points));
  if (p.iterations < 1 || p.iterations > 1000)
    return bad_input(fmt::format("wisps: iterations must be in [1, 1000], found {}", p.iterations));
  return {};
}

Result<WispResult> make_wisps(Strands& strands, const Mask& mask, const WispParams& params) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "wisps"));
  const std::size_t n = strands.strand_count();
  WispResult res;
  res.label.assign(n, -1);
  std::vector<std::size_t> sel;
  for (std::size_t i = 0; i < n; ++i)
    if (mask[i]) sel.push_back(i);
  if (sel.empty()) return res;
  const int k = int(std::min<std::size_t>(std::size_t(params.k), sel.size()));
  res.k = k;

  // 1. Features: feature_points points by arc length, xyz each.
  const int fp = params.feature_points;
  cv::Mat features(int(sel.size()), 3 * fp, CV_32F);
  parallel_for(0, std::int64_t(sel.size()), [&](std::int64_t r) {
    std::vector<glm::vec3> pts;
    resample_polyline(strands.strand_positions(sel[std::size_t(r)]), fp, pts);
    float* row = features.ptr<float>(int(r));
    for (int j = 0; j < fp; ++j) {
      row[3 * j] = pts[std::size_t(j)].x;
      row[3 * j + 1] = pts[std::size_t(j)].y;
      row[3 * j + 2] = pts[std::size_t(j)].z;
    }
  });

  // 2. k-means with OpenCV's global RNG seeded (KMEANS_PP_CENTERS draws from cv::theRNG()).
  cv::Mat labels;
  if (k > 1) {
    cv::theRNG().state = params.seed ? params.seed : 0x9E3779B97F4A7C15ull;  // state 0 is invalid
    cv::kmeans(features, k, labels,
               cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, params.iterations, 1e-4),
               1, cv::KMEANS_PP_CENTERS);
  } else {
    labels = cv::Mat::zeros(int(sel.size()), 1, CV_32S);
  }
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(k));
  for (std::size_t r = 0; r < sel.size(); ++r) {
    const int l = labels.at<int>(int(r));
    res.label[sel[r]] = l;
    members[std::size_t(l)].push_back(sel[r]);
  }

  // 3-4. Central fibres and the pull, one cluster per task.
  const double strength = params.strength;
  const double expo = params.exponent;
  parallel_for_dynamic(0, k, [&](std::int64_t m) {
    const auto& mem = members[std::size_t(m)];
    if (mem.size() < 2 || strength == 0.0) return;
    std::size_t c_count = 2;
    for (std::size_t i : mem) c_count = std::max(c_count, strands.points_in(i));
    std::vector<glm::dvec3> centre(c_count, glm::dvec3(0.0));
    std::vector<glm::vec3> tmp;
    for (std::size_t i : mem) {
      resample_polyline(strands.strand_positions(i), int(c_count), tmp);
      for (std::size_t c = 0; c < c_count; ++c) centre[c] += glm::dvec3(tmp[c]);
    }
    for (auto& c : centre) c /= double(mem.size());
    std::vector<double> s;
    for (std::size_t i : mem) {
      auto pts = strands.strand_positions(i);
      arc_lengths(pts, s);
      const double len = s.back();
      for (std::size_t j = 1; j < pts.size(); ++j) {
        const double t = len > 0.0 ? s[j] / len : double(j) / double(pts.size() - 1);
        const double u = t * double(c_count - 1);
        const std::size_t c0 = std::min(std::size_t(u), c_count - 2);
        const double f = u - double(c0);
        const glm::dvec3 target = centre[c0] * (1.0 - f) + centre[c0 + 1] * f;
        const double w = strength * std::pow(t, expo);
        const glm::dvec3 p(pts[j]);
        pts[j] = glm::vec3(p + w * (target - p));
      }
    }
  });
  return res;
}

}  // namespace coif::styling
