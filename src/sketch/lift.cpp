#include "coif/sketch/lift.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace coif::sketch {

std::string_view to_string(DepthSource s) {
  switch (s) {
    case DepthSource::Override: return "override";
    case DepthSource::Head: return "head";
    case DepthSource::Hull: return "hull";
    case DepthSource::Strokes: return "strokes";
    case DepthSource::Interpolated: return "interpolated";
    case DepthSource::Plane: return "plane";
  }
  return "?";
}

std::optional<head::RayHit> cast_onto_head(const head::HeadModel& head, const ViewFrame& frame,
                                           glm::dvec2 uv) {
  // Start beyond the head's bounding box on the camera side, whatever the view.
  const glm::dvec3 lo = head.bounds_min(), hi = head.bounds_max();
  const double radius = 0.5 * glm::length(hi - lo);
  const double centre_depth = glm::dot(0.5 * (lo + hi), frame.toward);
  const double start = centre_depth + radius + 1.0;
  const glm::dvec3 origin = to_world(frame, uv, start);
  return head.ray_cast(origin, -frame.toward, 2.0 * radius + 2.0);
}

Result<LiftedStroke> lift_spline(const Spline2& s2, const ViewFrame& frame,
                                 const head::HeadModel& head,
                                 std::span<const project::DepthOverride> overrides,
                                 std::span<const int> source_index, const LiftOptions& options,
                                 std::string_view where) {
  const std::size_t n = s2.points.size();
  if (n < 2 || s2.segments() + 1 != n || s2.out_tangents.size() != n - 1 ||
      s2.in_tangents.size() != n - 1)
    return bad_input(fmt::format("{}: a stroke needs at least 2 control points to lift", where));
  if (!(options.thickness >= 0) || !std::isfinite(options.thickness))
    return bad_input(fmt::format("hair layer thickness: expected a finite value >= 0 cm, found "
                                 "{}", options.thickness));
  if (!is_finite(s2))
    return bad_input(fmt::format("{}: the 2D spline has non-finite points", where));

  if (options.hair && !(options.hull_step > 0))
    return bad_input(fmt::format("hull step: expected a value > 0 cm, found {}", options.hull_step));

  LiftedStroke out;
  out.depth.assign(n, 0.0);
  out.source.assign(n, DepthSource::Plane);
  std::vector<glm::dvec3> pos(n);
  std::vector<bool> placed(n, false);
  std::vector<glm::dvec2> normal_uv(n, glm::dvec2(0.0));  // head normal at hits, in the view
  std::vector<double> normal_depth(n, 0.0);
  // The lowest depth a guessed point may take: in front of the body where its ray meets it.
  std::vector<double> floor(n, -std::numeric_limits<double>::infinity());
  // The hull's front-most interval [back, front] along the ray, where it has one.
  std::vector<std::optional<glm::dvec2>> hull(n);
  const glm::dvec3 lo = head.bounds_min(), hi = head.bounds_max();
  const double radius = 0.5 * glm::length(hi - lo);
  const double centre_depth = glm::dot(0.5 * (lo + hi), frame.toward);
  for (std::size_t i = 0; i < n; ++i) {
    const int src = source_index.empty() ? static_cast<int>(i) : source_index[i];
    const project::DepthOverride* ov = nullptr;
    for (const auto& o : overrides)
      if (o.point == src) ov = &o;
    if (ov) {
      if (!std::isfinite(ov->depth))
        return bad_input(fmt::format("{}.depths: the depth of point {} is not finite", where, src));
      pos[i] = to_world(frame, s2.points[i], ov->depth);
      out.source[i] = DepthSource::Override;
      placed[i] = true;
      out.depth[i] = glm::dot(pos[i], frame.toward);
      continue;
    }
    const auto hit = cast_onto_head(head, frame, s2.points[i]);
    if (hit && (hit->part == head::BodyPart::Scalp || hit->part == head::BodyPart::Face)) {
      pos[i] = hit->point + options.thickness * hit->normal;
      normal_uv[i] = project_direction(frame, hit->normal);
      normal_depth[i] = glm::dot(hit->normal, frame.toward);
      out.source[i] = DepthSource::Head;
      placed[i] = true;
      out.depth[i] = glm::dot(pos[i], frame.toward);
      continue;
    }
    if (hit) floor[i] = glm::dot(hit->point, frame.toward) + options.thickness;
    // Off the head: the front-most run of ray samples the other views' masks call hair, no
    // deeper than the body allows.
    if (options.hair) {
      const double front = centre_depth + radius + 1.0;
      const double back = std::max(centre_depth - radius - 1.0, floor[i]);
      for (double d = front; d >= back; d -= options.hull_step)
        if (options.hair(to_world(frame, s2.points[i], d))) {
          double e = d;
          while (e - options.hull_step >= back &&
                 options.hair(to_world(frame, s2.points[i], e - options.hull_step)))
            e -= options.hull_step;
          hull[i] = {e, d};
          break;
        }
    }
    // Another view's stroke only where the masks say nothing along the ray (a side view's
    // stroke crossing the ray's level may be hair at another place along it).
    if (options.strokes && !hull[i])
      if (const std::optional<double> d = options.strokes(s2.points[i])) {
        out.depth[i] = std::max(*d, floor[i]);
        out.source[i] = DepthSource::Strokes;
        placed[i] = true;
      }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (placed[i] && out.source[i] != DepthSource::Head)
      pos[i] = to_world(frame, s2.points[i], out.depth[i]);

  // Arc length (2D, cm) at each knot, for interpolating depths and their rates.
  const std::vector<double> seg = segment_lengths(s2);
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + seg[i - 1];

  const bool any = std::find(placed.begin(), placed.end(), true) != placed.end();
  for (std::size_t i = 0; i < n; ++i) {
    if (placed[i]) continue;
    double d;
    if (!any) {
      d = glm::dot(head.scalp_center(), frame.toward);
    } else {
      std::ptrdiff_t a = static_cast<std::ptrdiff_t>(i) - 1, b = static_cast<std::ptrdiff_t>(i) + 1;
      while (a >= 0 && !placed[a]) --a;
      while (b < static_cast<std::ptrdiff_t>(n) && !placed[b]) ++b;
      if (a < 0) {
        d = out.depth[b];
      } else if (b >= static_cast<std::ptrdiff_t>(n)) {
        d = out.depth[a];
      } else {
        const double span = arc[b] - arc[a];
        const double w = span > 0 ? (arc[i] - arc[a]) / span : 0.5;
        d = (1 - w) * out.depth[a] + w * out.depth[b];
      }
    }
    out.source[i] = any ? DepthSource::Interpolated : DepthSource::Plane;
    // The guess kept inside the photo hull: the hull of one side view is a slab as deep as
    // all the hair at that height, so its outer surface is a bound, not the place (measured on
    // the fidelity suite, docs/benchmarks.md); a guess outside it moves onto it.
    if (hull[i]) {
      const double c = std::clamp(d, hull[i]->x, hull[i]->y);
      if (c != d) out.source[i] = DepthSource::Hull;
      d = c;
    }
    out.depth[i] = std::max(d, floor[i]);
    pos[i] = to_world(frame, s2.points[i], out.depth[i]);
  }

  // Depth rate per cm of 2D arc length at each knot.
  std::vector<double> rate(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < n ? i + 1 : n - 1;
    const double ds = arc[b] - arc[a];
    const double dd = glm::dot(pos[b] - pos[a], frame.toward);
    rate[i] = ds > 0 ? dd / ds : 0.0;
  }
  // Where a point sits on the head, the head's own slope gives the depth rate: the offset
  // surface has the hit's normal n, and moving by (du, dv) across it changes the depth by
  // -(n_u du + n_v dv) / n_d. That keeps the curve on the hair layer between control points
  // (finite differences cut the corners of a curved forehead). Grazing hits (|n_d| small, near
  // the silhouette) have a steep, unreliable slope: they keep the finite difference.
  auto depth_rate = [&](std::size_t i, glm::dvec2 m) {
    if (out.source[i] == DepthSource::Head && normal_depth[i] >= 0.25)
      return -(normal_uv[i].x * m.x + normal_uv[i].y * m.y) / normal_depth[i];
    return rate[i] * glm::length(m);
  };
  out.curve.points = pos;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const glm::dvec2 m = s2.out_tangents[i], e = s2.in_tangents[i];
    out.curve.out_tangents.push_back(to_world(frame, m, depth_rate(i, m)));
    out.curve.in_tangents.push_back(to_world(frame, e, depth_rate(i + 1, e)));
  }
  return out;
}

}  // namespace coif::sketch
