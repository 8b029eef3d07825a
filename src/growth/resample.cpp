#include "coif/growth/resample.h"

#include <algorithm>
#include <cassert>

#include <glm/geometric.hpp>

namespace coif::growth {

double polyline_length(std::span<const glm::dvec3> points) {
  double len = 0;
  for (std::size_t i = 1; i < points.size(); ++i) len += glm::length(points[i] - points[i - 1]);
  return len;
}

void resample_polyline(std::span<const glm::dvec3> points, int count,
                       std::vector<glm::dvec3>& r_out) {
  assert(points.size() >= 2 && count >= 2);
  const double total = polyline_length(points);
  r_out.push_back(points.front());
  std::size_t seg = 0;
  double seg_start = 0;  // arc length at points[seg]
  double seg_len = glm::length(points[1] - points[0]);
  for (int k = 1; k + 1 < count; ++k) {
    const double s = total * double(k) / double(count - 1);
    while (seg + 2 < points.size() && seg_start + seg_len < s) {
      seg_start += seg_len;
      ++seg;
      seg_len = glm::length(points[seg + 1] - points[seg]);
    }
    const double t = seg_len > 0 ? std::clamp((s - seg_start) / seg_len, 0.0, 1.0) : 0.0;
    r_out.push_back(points[seg] + t * (points[seg + 1] - points[seg]));
  }
  r_out.push_back(points.back());
}

}  // namespace coif::growth
