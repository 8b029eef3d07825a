#include "coif/sketch/stroke_spline.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"

namespace coif::sketch {
namespace {

glm::dvec2 field_dir(const imaging::OrientationField& f, glm::dvec2 p, double* confidence) {
  const auto s = imaging::sample(f, glm::vec2(p));
  if (confidence) *confidence = s.confidence;
  // The angle is float; renormalise in double so chord-scaled tangents have exact lengths.
  const double a = s.angle;
  return {std::cos(a), std::sin(a)};
}

glm::dvec2 aligned(glm::dvec2 d, glm::dvec2 ref) { return glm::dot(d, ref) < 0 ? -d : d; }

glm::dvec2 perp(glm::dvec2 d) { return {-d.y, d.x}; }

// Traces from `start` heading roughly along `heading` until the trace crosses the line through
// `center` perpendicular to `axis` (axis oriented in the travel direction); returns the
// crossing's offset along `normal`, or false when it never crosses within max_length.
bool crossing_offset(const imaging::OrientationField& field, glm::dvec2 start, glm::dvec2 heading,
                     glm::dvec2 center, glm::dvec2 axis, glm::dvec2 normal, double step,
                     double max_length, double* r_offset) {
  glm::dvec2 x = start, dir = glm::normalize(heading);
  double g = glm::dot(x - center, axis);
  if (g >= 0) return false;  // starts beyond the line: the neighbour is not behind P_i
  const int steps = static_cast<int>(std::ceil(max_length / step));
  for (int k = 0; k < steps; ++k) {
    const glm::dvec2 d0 = aligned(field_dir(field, x, nullptr), dir);
    const glm::dvec2 mid = x + 0.5 * step * d0;
    const glm::dvec2 d1 = aligned(field_dir(field, mid, nullptr), d0);
    const glm::dvec2 y = x + step * d1;
    const double gy = glm::dot(y - center, axis);
    if (gy >= 0) {
      const double a = g / (g - gy);
      *r_offset = glm::dot(x + a * (y - x) - center, normal);
      return true;
    }
    x = y;
    g = gy;
    dir = d1;
  }
  return false;
}

}  // namespace

std::vector<glm::dvec2> trace_streamline(const imaging::OrientationField& field, glm::dvec2 start,
                                         glm::dvec2 heading, double length, double step,
                                         double min_confidence) {
  std::vector<glm::dvec2> out{start};
  if (!(step > 0) || glm::length(heading) == 0) return out;
  glm::dvec2 x = start, dir = glm::normalize(heading);
  const int steps = static_cast<int>(std::ceil(length / step));
  for (int k = 0; k < steps; ++k) {
    double conf = 1;
    const glm::dvec2 d0 = aligned(field_dir(field, x, &conf), dir);
    if (conf < min_confidence) break;
    const glm::dvec2 d1 = aligned(field_dir(field, x + 0.5 * step * d0, nullptr), d0);
    x += step * d1;
    dir = d1;
    out.push_back(x);
  }
  return out;
}

std::vector<glm::dvec2> snap_to_field(std::span<const glm::dvec2> points,
                                      const imaging::OrientationField& field,
                                      const SnapOptions& o) {
  std::vector<glm::dvec2> p(points.begin(), points.end());
  const std::size_t n = p.size();
  if (n < 3 || field.empty()) return p;
  for (int it = 0; it < o.iterations; ++it) {
    for (std::size_t i = 1; i + 1 < n; ++i) {
      double conf = 0;
      const glm::dvec2 span = p[i + 1] - p[i - 1];
      if (glm::length(span) <= 0) continue;
      const glm::dvec2 f = aligned(field_dir(field, p[i], &conf), span);
      if (conf < o.min_confidence) continue;
      const glm::dvec2 nrm = perp(f);
      const double reach = 3.0 * std::max(glm::length(p[i] - p[i - 1]), glm::length(p[i + 1] - p[i]));
      double sum = 0;
      int count = 0;
      double off;
      if (crossing_offset(field, p[i - 1], p[i] - p[i - 1], p[i], f, nrm, o.trace_step, reach,
                          &off)) {
        sum += off;
        ++count;
      }
      if (crossing_offset(field, p[i + 1], p[i] - p[i + 1], p[i], -f, nrm, o.trace_step, reach,
                          &off)) {
        sum += off;
        ++count;
      }
      if (count == 0) continue;
      const double move = std::clamp(sum / count, -o.max_step, o.max_step);
      glm::dvec2 q = p[i] + move * nrm;
      const glm::dvec2 from_drawn = q - points[i];
      const double dist = glm::length(from_drawn);
      if (dist > o.max_distance) q = points[i] + from_drawn * (o.max_distance / dist);
      p[i] = q;
    }
  }
  return p;
}

Spline2 hermite_from_field(std::span<const glm::dvec2> points,
                           const imaging::OrientationField& field, const HermiteOptions& o) {
  Spline2 c;
  c.points.assign(points.begin(), points.end());
  const std::size_t n = points.size();
  if (n < 2) return c;
  std::vector<glm::dvec2> dir(n);
  std::vector<bool> confident(n);
  for (std::size_t i = 0; i < n; ++i) {
    double conf = 0;
    dir[i] = field.empty() ? glm::dvec2(0.0) : field_dir(field, points[i], &conf);
    confident[i] = !field.empty() && conf >= o.min_confidence;
    if (!confident[i]) dir[i] = catmull_rom_direction(points, i);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const glm::dvec2 chord = points[i + 1] - points[i];
    const double len = glm::length(chord);
    c.out_tangents.push_back(len * aligned(dir[i], chord));
    c.in_tangents.push_back(len * aligned(dir[i + 1], chord));
  }
  return c;
}

bool stroke_needs_field(const project::Stroke& s) {
  return s.snap || s.kind == project::SplineKind::Hermite;
}

Result<StrokeSpline> build_stroke_spline(const project::Stroke& stroke,
                                         const imaging::OrientationField* field,
                                         const StrokeSplineOptions& options,
                                         std::string_view where) {
  for (std::size_t i = 0; i < stroke.points.size(); ++i) {
    const auto& q = stroke.points[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y))
      return bad_input(fmt::format("{}.points[{}]: expected finite photo coordinates, found "
                                   "[{}, {}]", where, i, q.x, q.y));
  }
  StrokeSpline out;
  const auto keep = remove_coincident_points<glm::dvec2>(stroke.points,
                                                         options.coincident_tolerance);
  if (keep.size() < 2)
    return bad_input(fmt::format(
        "{}.points: a stroke needs at least 2 distinct control points, found {} point(s) all at "
        "the same place; add a point further along the strand or delete the stroke",
        where, stroke.points.size()));
  if (keep.size() != stroke.points.size())
    log::warning("{}: merged {} control point(s) that repeat the previous one", where,
                 stroke.points.size() - keep.size());
  for (std::size_t k : keep) {
    out.drawn.push_back(stroke.points[k]);
    out.source_index.push_back(static_cast<int>(k));
  }
  const bool needs = stroke_needs_field(stroke);
  if (needs && (field == nullptr || field->empty()))
    return bad_input(fmt::format(
        "{}: the stroke is of kind \"{}\"{} and needs the photo's orientation field, which is "
        "missing; compute it, or set \"kind\": \"catmull-rom\" and \"snap\": false",
        where, project::to_string(stroke.kind), stroke.snap ? " with snapping" : ""));
  out.control = stroke.snap ? snap_to_field(out.drawn, *field, options.snap) : out.drawn;
  if (stroke.kind == project::SplineKind::Hermite)
    out.curve = hermite_from_field(out.control, *field, options.hermite);
  else
    out.curve = catmull_rom<glm::dvec2>(out.control);
  if (!is_finite(out.curve))
    return internal_error(fmt::format("{}: the spline has non-finite coefficients", where));
  return out;
}

imaging::OrientationParams orientation_params(const project::ImagingParams& p) {
  imaging::OrientationParams o;
  int box = static_cast<int>(std::lround(p.window * std::sqrt(12.0)));
  if (box % 2 == 0) box += (p.window * std::sqrt(12.0) > box) ? 1 : -1;
  box = std::max(box, 1);
  o.window_x = o.window_y = box;
  if (!p.scales.empty() && p.scales[0] > 0) {
    o.gradient_sigma = static_cast<float>(p.scales[0]);
    o.scales.clear();
    for (double s : p.scales) o.scales.push_back(static_cast<float>(s / p.scales[0]));
  }
  return o;
}

}  // namespace coif::sketch
