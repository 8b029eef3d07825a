#include "coif/sketch/alignment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace coif::sketch {
namespace {

bool finite(glm::dvec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

Result<AlignmentFit> fit_similarity(std::span<const project::Landmark> landmarks,
                                    std::string_view field) {
  const std::size_t n = landmarks.size();
  if (n < 2)
    return bad_input(fmt::format(
        "{}: a similarity needs at least 2 landmark pairs, found {}; add a second pair (e.g. "
        "the top of the head and the chin) or remove the landmarks and give scale, rotation and "
        "translation",
        field, n));
  glm::dvec2 mq{0.0}, mh{0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const auto& l = landmarks[i];
    if (!finite(l.photo) || !finite(l.head))
      return bad_input(fmt::format("{}[{}]: expected finite numbers", field, i));
    mq += glm::dvec2{l.photo.x, -l.photo.y};
    mh += l.head;
  }
  mq /= double(n);
  mh /= double(n);
  double a = 0, b = 0, sq = 0, sh = 0;
  for (const auto& l : landmarks) {
    const glm::dvec2 q = glm::dvec2{l.photo.x, -l.photo.y} - mq;
    const glm::dvec2 h = l.head - mh;
    a += glm::dot(q, h);
    b += q.x * h.y - q.y * h.x;
    sq += glm::dot(q, q);
    sh += glm::dot(h, h);
  }
  // Relative thresholds: coordinates may be thousands of pixels; "coincident" means the spread
  // is lost in rounding.
  double photo_extent = 0, head_extent = 0;
  for (const auto& l : landmarks) {
    photo_extent = std::max({photo_extent, std::abs(l.photo.x), std::abs(l.photo.y)});
    head_extent = std::max({head_extent, std::abs(l.head.x), std::abs(l.head.y)});
  }
  if (sq <= 1e-18 * std::max(1.0, photo_extent * photo_extent) * double(n))
    return bad_input(fmt::format(
        "{}: the photo points of all {} landmark pairs coincide, so no scale or rotation can be "
        "read from them; place the landmarks on distinct features of the photo",
        field, n));
  if (sh <= 1e-18 * std::max(1.0, head_extent * head_extent) * double(n))
    return bad_input(fmt::format(
        "{}: the head points of all {} landmark pairs coincide, which would scale the photo to "
        "a point; give each landmark its own position on the head",
        field, n));
  const double scale = std::sqrt(a * a + b * b) / sq;
  if (!(scale > 0))
    return bad_input(fmt::format(
        "{}: the landmark pairs do not determine a rotation (the head points are uncorrelated "
        "with the photo points); check that each pair names the same feature",
        field));
  const double theta = std::atan2(b, a);
  AlignmentFit fit;
  fit.alignment.scale = scale;
  fit.alignment.rotation = theta * 180.0 / std::numbers::pi;
  const double c = std::cos(theta), s = std::sin(theta);
  const glm::dvec2 rq{c * mq.x - s * mq.y, s * mq.x + c * mq.y};
  fit.alignment.translation = mh - scale * rq;
  double sum = 0;
  for (const auto& l : landmarks) {
    const double e = glm::length(project::photo_to_head(fit.alignment, l.photo) - l.head);
    sum += e * e;
    fit.max_cm = std::max(fit.max_cm, e);
  }
  fit.rms_cm = std::sqrt(sum / double(n));
  return fit;
}

Result<AlignmentFit> resolve_alignment(const project::Alignment& a, std::string_view field) {
  if (!a.landmarks.empty()) {
    const std::string lf = fmt::format("{}.landmarks", field);
    auto fit = fit_similarity(a.landmarks, lf);
    if (!fit) return fit.error();
    fit->alignment.extras = a.extras;
    return fit;
  }
  if (!(a.scale > 0) || !std::isfinite(a.scale))
    return bad_input(fmt::format("{}.scale: expected cm per photo pixel > 0, found {}", field,
                                 a.scale));
  if (!std::isfinite(a.rotation) || !finite(a.translation))
    return bad_input(fmt::format("{}: expected finite rotation and translation", field));
  AlignmentFit fit;
  fit.alignment = a;
  return fit;
}

glm::dvec2 photo_to_head_direction(const project::Alignment& a, glm::dvec2 d) {
  return project::photo_to_head(a, d) - project::photo_to_head(a, glm::dvec2{0.0});
}

}  // namespace coif::sketch
