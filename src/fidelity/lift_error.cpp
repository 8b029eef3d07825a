#include "coif/fidelity/lift_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/sketch/sketch.h"

namespace coif::fidelity {

Result<LiftError> measure_lift_error(const Strands& truth, const sketch::Sketch& sketch,
                                     std::span<const std::size_t> stroke_strands,
                                     double tolerance_cm) {
  std::size_t strokes = 0;
  for (const auto& v : sketch.views) strokes += v.strokes.size();
  if (strokes != stroke_strands.size())
    return bad_input(fmt::format("lift error: {} strokes in the sketch but {} truth strands",
                                 strokes, stroke_strands.size()));
  LiftError out;
  double sum = 0;
  std::size_t k = 0;
  out.view_points.assign(sketch.views.size(), 0);
  out.view_far.assign(sketch.views.size(), 0);
  for (std::size_t vi = 0; vi < sketch.views.size(); ++vi)
    for (const auto& stroke : sketch.views[vi].strokes) {
      const auto& view = sketch.views[vi];
      const std::size_t s = stroke_strands[k++];
      if (s >= truth.strand_count())
        return bad_input(fmt::format("lift error: truth strand {} of {}", s, truth.strand_count()));
      const auto pts = truth.strand_positions(s);
      std::vector<glm::dvec3> p;
      p.reserve(pts.size());
      for (const glm::vec3& q : pts) p.push_back(sketch::to_view(view.frame, glm::dvec3(q)));
      if (p.size() < 2) continue;
      // Forward search from the previous knot's segment; the truth point is interpolated
      // on the nearest segment in the photo plane.
      std::size_t from = 0;
      const auto& knots = stroke.head_view.points;
      for (std::size_t i = 0; i < knots.size() && i < stroke.lifted.depth.size(); ++i) {
        double best = std::numeric_limits<double>::max(), depth = 0;
        std::size_t best_seg = from;
        for (std::size_t j = from; j + 1 < p.size(); ++j) {
          const glm::dvec2 a(p[j]), b(p[j + 1]);
          const glm::dvec2 ab = b - a;
          const double len2 = glm::dot(ab, ab);
          const double t = len2 > 0 ? std::clamp(glm::dot(knots[i] - a, ab) / len2, 0.0, 1.0) : 0.0;
          const double d = glm::distance(a + t * ab, knots[i]);
          if (d < best) best = d, best_seg = j, depth = p[j].z + t * (p[j + 1].z - p[j].z);
        }
        from = best_seg;
        const double e = std::abs(stroke.lifted.depth[i] - depth);
        ++out.points;
        const int src = std::clamp(int(stroke.lifted.source[i]), 0, 5);
        ++out.by_source[src];
        out.bias_by_source[src] += stroke.lifted.depth[i] - depth;
        ++out.view_points[vi];
        if (e > tolerance_cm) ++out.far, ++out.far_by_source[src], ++out.view_far[vi];
        sum += e;
        out.max_cm = std::max(out.max_cm, e);
      }
    }
  out.mean_cm = out.points > 0 ? sum / out.points : 0.0;
  for (int s = 0; s < 6; ++s)
    if (out.by_source[s] > 0) out.bias_by_source[s] /= out.by_source[s];
  return out;
}

}  // namespace coif::fidelity
