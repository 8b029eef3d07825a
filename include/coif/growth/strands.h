#pragma once
// Hair strands stored like Blender's CurvesGeometry: one `offsets` array and one array per
// point attribute. Strand i owns points [offsets[i], offsets[i+1]); the first point is the root
// on the scalp. Plain data, shared by growth, styling, io and render.
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/result.h"

namespace coif {

struct Strands {
  /// #strands+1 point offsets, offsets[0] == 0, non-decreasing; offsets.back() == #points.
  std::vector<std::uint32_t> offsets{0};
  /// #points positions, cm.
  std::vector<glm::vec3> positions;
  /// #points radii (half the fibre width), cm. Renderers draw ribbons 2*radius wide.
  std::vector<float> radius;
  /// Either empty or #points linear-RGB colours in [0,1].
  std::vector<glm::vec3> color;

  std::size_t strand_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t point_count() const { return positions.size(); }
  std::size_t points_in(std::size_t strand) const { return offsets[strand + 1] - offsets[strand]; }

  std::span<const glm::vec3> strand_positions(std::size_t strand) const {
    return {positions.data() + offsets[strand], points_in(strand)};
  }
  std::span<glm::vec3> strand_positions(std::size_t strand) {
    return {positions.data() + offsets[strand], points_in(strand)};
  }
  std::span<const float> strand_radius(std::size_t strand) const {
    return {radius.data() + offsets[strand], points_in(strand)};
  }

  /// Appends one strand; radius must have as many entries as points (colour: as many or none).
  void add_strand(std::span<const glm::vec3> points, std::span<const float> radii,
                  std::span<const glm::vec3> colors = {}) {
    positions.insert(positions.end(), points.begin(), points.end());
    radius.insert(radius.end(), radii.begin(), radii.end());
    if (!colors.empty()) color.insert(color.end(), colors.begin(), colors.end());
    offsets.push_back(static_cast<std::uint32_t>(positions.size()));
  }

  void clear() {
    offsets.assign(1, 0);
    positions.clear();
    radius.clear();
    color.clear();
  }
};

/// Checks the invariants above (offsets, attribute sizes, finite values, radius >= 0,
/// at least 2 points per strand). `what` names the data in the message (a file name, a stage).
inline Status validate(const Strands& s, const std::string& what = "strands") {
  if (s.offsets.empty() || s.offsets.front() != 0)
    return internal_error(what + ": offsets must start with 0");
  for (std::size_t i = 0; i + 1 < s.offsets.size(); ++i)
    if (s.offsets[i + 1] < s.offsets[i] + 2)
      return bad_input(what + ": strand " + std::to_string(i) + " has fewer than 2 points");
  if (s.offsets.back() != s.positions.size())
    return internal_error(what + ": offsets end at " + std::to_string(s.offsets.back()) +
                          " but there are " + std::to_string(s.positions.size()) + " points");
  if (s.radius.size() != s.positions.size())
    return internal_error(what + ": " + std::to_string(s.radius.size()) + " radii for " +
                          std::to_string(s.positions.size()) + " points");
  if (!s.color.empty() && s.color.size() != s.positions.size())
    return internal_error(what + ": " + std::to_string(s.color.size()) + " colours for " +
                          std::to_string(s.positions.size()) + " points");
  for (std::size_t p = 0; p < s.positions.size(); ++p) {
    const glm::vec3& v = s.positions[p];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      return bad_input(what + ": point " + std::to_string(p) + " is not a finite number");
    if (!(s.radius[p] >= 0.0f) || !std::isfinite(s.radius[p]))
      return bad_input(what + ": point " + std::to_string(p) + " has a negative or NaN radius");
  }
  return {};
}

}  // namespace coif
