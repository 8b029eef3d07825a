// The fidelity numbers of issue #12: per view (direction error, silhouette IoU) and in 3D
// (occupancy IoU, per-cell direction error, two-way point-to-strand distance).
#include "coif/fidelity/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "coif/core/parallel.h"
#include "coif/fidelity/cell_occupancy.h"
#include "coif/fidelity/strand_distance.h"

namespace coif::fidelity {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / std::numbers::pi;

/// Closed silhouette of one AOV as an 8-bit mask (255 inside).
cv::Mat silhouette(std::span<const float> aov, int width, int height, const ViewCompareParams& p) {
  cv::Mat mask(height, width, CV_8U);
  for (int y = 0; y < height; ++y) {
    auto* row = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < width; ++x)
      row[x] = aov[(std::size_t(y) * width + x) * 2 + 1] >= p.silhouette_coverage ? 255 : 0;
  }
  if (p.close_radius > 0) {
    const int d = 2 * p.close_radius + 1;
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(d, d));
    // OpenCV's default border for a close leaves the image edge alone (dilation pads with
    // nothing, erosion with everything), so hair cut by the frame is not eroded.
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, k);
  }
  return mask;
}

Status check_aov(std::span<const float> aov, std::size_t expected, const char* name, int width,
                 int height) {
  if (aov.size() != expected)
    return bad_input(fmt::format(
        "compare_views: the {} AOV has {} floats but a {}x{} view needs {} (angle, coverage per "
        "pixel): render both with the same size and RenderSettings::orientation_aov = true",
        name, aov.size(), width, height, expected));
  for (std::size_t i = 1; i < aov.size(); i += 2)
    if (!std::isfinite(aov[i]))
      return bad_input(fmt::format("compare_views: the {} AOV's coverage at pixel {} is not a "
                                   "finite number: pass the renderer's orientation AOV unchanged",
                                   name, i / 2));
  return {};
}

/// What the metrics read of a strand set: offsets and finite positions (radii and colours are
/// not used, so they are not required). All failures are bad input: the sets come from a groom
/// file or generator the caller can fix.
Status check_strands(const Strands& s, const char* name) {
  if (s.strand_count() == 0)
    return bad_input(fmt::format("compare_strands: the {} strand set is empty: give at least one "
                                 "strand to compare", name));
  if (s.offsets.front() != 0)
    return bad_input(fmt::format("compare_strands: {} strands: offsets[0] is {}, not 0: offsets "
                                 "start at 0 (Strands::add_strand keeps them right)",
                                 name, s.offsets.front()));
  for (std::size_t i = 0; i + 1 < s.offsets.size(); ++i)
    if (s.offsets[i + 1] < s.offsets[i] + 2)
      return bad_input(fmt::format("compare_strands: {} strands: strand {} has fewer than 2 "
                                   "points: drop it or give it a second point", name, i));
  if (s.offsets.back() != s.positions.size())
    return bad_input(fmt::format("compare_strands: {} strands: offsets end at {} but there are {} "
                                 "positions: the offsets and positions arrays do not match",
                                 name, s.offsets.back(), s.positions.size()));
  for (std::size_t p = 0; p < s.positions.size(); ++p) {
    const glm::vec3& v = s.positions[p];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      return bad_input(fmt::format("compare_strands: {} strands: point {} is not a finite "
                                   "number: fix the groom that made it", name, p));
  }
  return {};
}

}  // namespace

Result<ViewMetrics> compare_views(std::span<const float> truth_aov,
                                  std::span<const float> rebuilt_aov, int width, int height,
                                  const ViewCompareParams& params) {
  if (width <= 0 || height <= 0)
    return bad_input(fmt::format("compare_views: view size {}x{} is not positive: pass the "
                                 "rendered image's width and height", width, height));
  if (!(params.coverage >= 0.0f && params.coverage <= 1.0f))
    return bad_input(fmt::format("compare_views: ViewCompareParams::coverage is {}: give a "
                                 "coverage threshold in [0, 1]", params.coverage));
  if (!(params.silhouette_coverage > 0.0f && params.silhouette_coverage <= 1.0f))
    return bad_input(fmt::format("compare_views: ViewCompareParams::silhouette_coverage is {}: "
                                 "give a threshold in (0, 1] (0 would make every pixel hair)",
                                 params.silhouette_coverage));
  if (params.close_radius < 0)
    return bad_input(fmt::format("compare_views: ViewCompareParams::close_radius is {}: give a "
                                 "radius >= 0 pixels (0: no close)", params.close_radius));
  const std::size_t expected = std::size_t(width) * std::size_t(height) * 2;
  COIF_TRY(check_aov(truth_aov, expected, "truth", width, height));
  COIF_TRY(check_aov(rebuilt_aov, expected, "rebuilt", width, height));

  ViewMetrics m;
  double sum = 0.0;
  const std::size_t pixels = expected / 2;
  for (std::size_t i = 0; i < pixels; ++i) {
    if (!(truth_aov[i * 2 + 1] >= params.coverage && rebuilt_aov[i * 2 + 1] >= params.coverage))
      continue;
    const double a = truth_aov[i * 2], b = rebuilt_aov[i * 2];
    if (!std::isfinite(a) || !std::isfinite(b))
      return bad_input(fmt::format("compare_views: the {} AOV's angle at pixel ({}, {}) is not a "
                                   "finite number although the pixel is covered: pass the "
                                   "renderer's orientation AOV unchanged",
                                   std::isfinite(a) ? "rebuilt" : "truth", i % std::size_t(width),
                                   i / std::size_t(width)));
    // Line directions: a and a + pi are the same, so the difference folds into [0, pi/2].
    double d = std::fmod(std::abs(a - b), std::numbers::pi);
    d = std::min(d, std::numbers::pi - d);
    sum += d;
    ++m.compared;
  }
  m.direction_error_deg = m.compared > 0 ? sum / double(m.compared) * kDeg : kNaN;

  const cv::Mat t = silhouette(truth_aov, width, height, params);
  const cv::Mat r = silhouette(rebuilt_aov, width, height, params);
  m.truth_pixels = cv::countNonZero(t);
  m.rebuilt_pixels = cv::countNonZero(r);
  cv::Mat both;
  cv::bitwise_and(t, r, both);
  m.intersection = cv::countNonZero(both);
  const std::int64_t uni = m.truth_pixels + m.rebuilt_pixels - m.intersection;
  m.iou = uni > 0 ? double(m.intersection) / double(uni) : kNaN;
  return m;
}

Result<VolumeMetrics> compare_strands(const Strands& truth, const Strands& rebuilt,
                                      const VolumeCompareParams& params) {
  COIF_TRY(check_strands(truth, "truth"));
  COIF_TRY(check_strands(rebuilt, "rebuilt"));
  if (!(params.cell > 0.0) || !std::isfinite(params.cell))
    return bad_input(fmt::format("compare_strands: VolumeCompareParams::cell is {} cm: give a "
                                 "cell edge > 0 cm (the suite uses 1 cm)", params.cell));
  if (params.distance_samples < 1)
    return bad_input(fmt::format("compare_strands: VolumeCompareParams::distance_samples is {}: "
                                 "give at least 1 point per direction (the default is 20000)",
                                 params.distance_samples));

  // Everything one set needs of itself: its cells, its segment index, its distance samples
  // (each direction draws from its own stream of the seed).
  struct SetWork {
    std::optional<Result<CellOccupancy>> occ;
    std::optional<SegmentIndex> index;
    std::vector<glm::dvec3> samples;
  };
  SetWork tw, rw;
  const auto prepare = [&](const Strands& s, const char* what, std::uint64_t stream, SetWork& w) {
    w.occ = occupy(s, params.cell, what);
    if (!*w.occ) return;
    w.index = SegmentIndex::build(s);
    w.samples = sample_on_strands(s, params.distance_samples, params.seed ^ stream);
  };
  constexpr std::uint64_t kTruthStream = 0x7275746800000000ull, kRebuiltStream = 0x7265627500000000ull;
  if (const int threads = thread_count(); threads == 2 || threads == 3) {
    // On a machine of 2 or 3 threads the two sets' preparations run side by side, one thread
    // each: their serial steps (merges, counting sorts) overlap instead of idling a core.
#pragma omp parallel sections num_threads(2)
    {
#pragma omp section
      prepare(truth, "compare_strands: truth strands", kTruthStream, tw);
#pragma omp section
      prepare(rebuilt, "compare_strands: rebuilt strands", kRebuiltStream, rw);
    }
  } else {  // one thread, or many: one set after the other, each across all of them
    prepare(truth, "compare_strands: truth strands", kTruthStream, tw);
    if (*tw.occ) prepare(rebuilt, "compare_strands: rebuilt strands", kRebuiltStream, rw);
  }
  if (!*tw.occ) return tw.occ->error();
  if (!*rw.occ) return rw.occ->error();
  const CellOccupancy& t_occ = **tw.occ;
  const CellOccupancy& r_occ = **rw.occ;

  VolumeMetrics m;
  m.truth_cells = std::int64_t(t_occ.size());
  m.rebuilt_cells = std::int64_t(r_occ.size());
  // Both key lists are sorted: one merge finds the shared cells.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> shared;
  for (std::size_t i = 0, j = 0; i < t_occ.size() && j < r_occ.size();) {
    if (t_occ.keys[i] < r_occ.keys[j]) ++i;
    else if (r_occ.keys[j] < t_occ.keys[i]) ++j;
    else shared.emplace_back(std::uint32_t(i++), std::uint32_t(j++));
  }
  m.both_cells = std::int64_t(shared.size());
  m.occupancy_iou = double(m.both_cells) / double(m.truth_cells + m.rebuilt_cells - m.both_cells);

  std::vector<double> angle(shared.size());
  parallel_for(0, std::int64_t(shared.size()), [&](std::int64_t k) {
    const glm::dvec3 a = principal_axis(t_occ.tensor[shared[std::size_t(k)].first]);
    const glm::dvec3 b = principal_axis(r_occ.tensor[shared[std::size_t(k)].second]);
    angle[std::size_t(k)] = std::acos(std::clamp(std::abs(glm::dot(a, b)), 0.0, 1.0)) * kDeg;
  });
  double sum = 0.0;
  for (double a : angle) sum += a;  // in order: the same total for any thread count
  m.direction_error_deg = shared.empty() ? kNaN : sum / double(shared.size());

  const auto distances = [&](const std::vector<glm::dvec3>& pts, const SegmentIndex& index,
                             double& mean, double& p90) {
    std::vector<double> d(pts.size());
    parallel_for_dynamic(0, std::int64_t(pts.size()), [&](std::int64_t i) {
      d[std::size_t(i)] = index.distance(pts[std::size_t(i)]);
    }, 256);
    double total = 0.0;
    for (double v : d) total += v;  // in order: the same total for any thread count
    mean = total / double(d.size());
    // The nearest-rank 90th percentile: the smallest value with at least 90% at or below it.
    const std::size_t rank = std::size_t(std::ceil(0.9 * double(d.size()))) - 1;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(rank), d.end());
    p90 = d[rank];
  };
  distances(tw.samples, *rw.index, m.truth_to_rebuilt_cm, m.truth_to_rebuilt_p90_cm);
  distances(rw.samples, *tw.index, m.rebuilt_to_truth_cm, m.rebuilt_to_truth_p90_cm);
  return m;
}

}  // namespace coif::fidelity
