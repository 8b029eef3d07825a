#pragma once
// Lifting 2D strokes to 3D (paper Sec. 3: "each 2D control point is cast along the view axis
// onto the head, then adjustable in the other views").
//
// Each control point (head-view (u, v) cm, from the photo by the view's alignment) gets a 3D
// position, by the first rule that applies:
//   1. Override: the project stores a depth d for this point (set by the user in another view):
//      p = to_world(u, v, d). The user's choice wins over the head.
//   2. Head: a ray from in front of the head along -toward hits the head at h with normal n:
//      p = h + thickness * n, the hair layer lying `thickness` cm outside the skin.
//   3. Interpolated: the point misses the head (hair beside or below it): its depth is
//      interpolated linearly, by 2D arc length along the stroke, between the nearest points
//      placed by rules 1-2 on either side, and held constant beyond the last one at either end;
//      p = to_world(u, v, d).
//   4. Plane: no point of the stroke is placed by rules 1-2: every point gets the depth of the
//      head centre (HeadModel::scalp_center()) in this view, i.e. the stroke lies in the plane
//      through the head centre facing the camera.
//
// The 3D curve is a Hermite spline through the lifted points whose tangents are the 2D curve's
// tangents (head-view cm, so the 3D curve projects close to the drawn one; exactly when the
// offsets along n are along the view axis) plus a depth component: at a point on the head, the
// head's slope along the tangent, -(n_u m_u + n_v m_v) / n_d, so the curve follows the hair
// layer between points; elsewhere (and at grazing hits, n_d < 0.25) the depth's rate along the
// stroke (central differences by 2D arc length, one-sided at the ends) times the 2D speed.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/sketch/spline.h"
#include "coif/sketch/view_frame.h"

namespace coif::sketch {

struct LiftOptions {
  double thickness = 1.0;  ///< hair layer above the skin, cm (>= 0)
};

enum class DepthSource { Override, Head, Interpolated, Plane };
std::string_view to_string(DepthSource s);

struct LiftedStroke {
  Spline3 curve;                     ///< world cm; curve.points are the lifted control points
  std::vector<double> depth;         ///< #P depth of each point along the view axis, cm
  std::vector<DepthSource> source;   ///< #P how each point got its depth
};

/// Lifts a 2D spline given in head-view cm (`spline2d`, e.g. the photo spline mapped by the
/// alignment) in the view `frame`. `overrides` are matched by control point index through
/// `source_index` (the stroke's original point index of each spline knot; empty = identity).
/// BadInput for a negative or non-finite thickness, a non-finite override, or a spline with
/// fewer than 2 points.
Result<LiftedStroke> lift_spline(const Spline2& spline2d, const ViewFrame& frame,
                                 const head::HeadModel& head,
                                 std::span<const project::DepthOverride> overrides,
                                 std::span<const int> source_index, const LiftOptions& options,
                                 std::string_view where = "stroke");

/// Casts a head-view point (u, v) along the view axis onto the head; the hit, or nullopt.
std::optional<head::RayHit> cast_onto_head(const head::HeadModel& head, const ViewFrame& frame,
                                           glm::dvec2 uv);

}  // namespace coif::sketch
