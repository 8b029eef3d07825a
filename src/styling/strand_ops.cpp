#include "coif/styling/strand_ops.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace coif::styling {

void arc_lengths(std::span<const glm::vec3> points, std::vector<double>& r_s) {
  r_s.resize(points.size());
  if (points.empty()) return;
  r_s[0] = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
    r_s[k] = r_s[k - 1] + glm::length(glm::dvec3(points[k]) - glm::dvec3(points[k - 1]));
}

double polyline_length(std::span<const glm::vec3> points) {
  double l = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
    l += glm::length(glm::dvec3(points[k]) - glm::dvec3(points[k - 1]));
  return l;
}

SegmentPos locate(std::span<const double> s, double at) {
  const std::size_t n = s.size();
  if (at <= 0.0) return {0, 0.0};
  if (at >= s[n - 1]) return {n - 2, 1.0};
  // First k with s[k] > at, so that s[k-1] <= at < s[k].
  const std::size_t k = std::size_t(std::upper_bound(s.begin(), s.end(), at) - s.begin());
  const std::size_t seg = std::min(std::max<std::size_t>(k, 1) - 1, n - 2);
  const double len = s[seg + 1] - s[seg];
  const double f = len > 0.0 ? std::clamp((at - s[seg]) / len, 0.0, 1.0) : 0.0;
  return {seg, f};
}

glm::dvec3 value_at(std::span<const glm::vec3> values, std::span<const double> s, double at) {
  const SegmentPos p = locate(s, at);
  if (p.f == 0.0) return glm::dvec3(values[p.k]);
  if (p.f == 1.0) return glm::dvec3(values[p.k + 1]);
  return glm::dvec3(values[p.k]) * (1.0 - p.f) + glm::dvec3(values[p.k + 1]) * p.f;
}

double value_at(std::span<const float> values, std::span<const double> s, double at) {
  const SegmentPos p = locate(s, at);
  if (p.f == 0.0) return values[p.k];
  if (p.f == 1.0) return values[p.k + 1];
  return double(values[p.k]) * (1.0 - p.f) + double(values[p.k + 1]) * p.f;
}

void resample_polyline(std::span<const glm::vec3> points, int n, std::vector<glm::vec3>& r_out) {
  std::vector<double> s;
  arc_lengths(points, s);
  r_out.resize(std::size_t(n));
  const double length = s.back();
  r_out.front() = points.front();
  for (int k = 1; k + 1 < n; ++k)
    r_out[std::size_t(k)] = glm::vec3(value_at(points, s, length * double(k) / double(n - 1)));
  r_out.back() = length > 0.0 ? points.back() : points.front();
}

void retaper(const Strands& in, std::size_t strand, std::span<const double> t,
             StrandPatch& r_patch) {
  const auto pos = in.strand_positions(strand);
  std::vector<double> s;
  arc_lengths(pos, s);
  const double length = s.back();
  // Normalised arc length of the old points; a zero-length strand falls back to point index.
  if (length > 0.0) {
    for (double& v : s) v /= length;
  } else {
    for (std::size_t k = 0; k < s.size(); ++k) s[k] = double(k) / double(s.size() - 1);
  }
  const auto rad = in.strand_radius(strand);
  r_patch.radius.resize(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) r_patch.radius[k] = float(value_at(rad, s, t[k]));
  r_patch.color.clear();
  if (!in.color.empty()) {
    std::span<const glm::vec3> col(in.color.data() + in.offsets[strand], pos.size());
    r_patch.color.resize(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) r_patch.color[k] = glm::vec3(value_at(col, s, t[k]));
  }
}

Strands assemble(const Strands& in, const std::vector<StrandPatch>& patches) {
  Strands out;
  const std::size_t n = in.strand_count();
  const bool has_color = !in.color.empty();
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i)
    total += patches[i].positions.empty() ? in.points_in(i) : patches[i].positions.size();
  out.offsets.reserve(n + 1);
  out.positions.reserve(total);
  out.radius.reserve(total);
  if (has_color) out.color.reserve(total);
  for (std::size_t i = 0; i < n; ++i) {
    const StrandPatch& p = patches[i];
    if (p.positions.empty()) {
      const std::size_t a = in.offsets[i], b = in.offsets[i + 1];
      out.positions.insert(out.positions.end(), in.positions.begin() + a, in.positions.begin() + b);
      out.radius.insert(out.radius.end(), in.radius.begin() + a, in.radius.begin() + b);
      if (has_color) out.color.insert(out.color.end(), in.color.begin() + a, in.color.begin() + b);
    } else {
      out.positions.insert(out.positions.end(), p.positions.begin(), p.positions.end());
      out.radius.insert(out.radius.end(), p.radius.begin(), p.radius.end());
      if (has_color) out.color.insert(out.color.end(), p.color.begin(), p.color.end());
    }
    out.offsets.push_back(std::uint32_t(out.positions.size()));
  }
  return out;
}

}  // namespace coif::styling
