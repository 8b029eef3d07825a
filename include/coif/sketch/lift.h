#pragma once
// Lifting 2D strokes to 3D (paper Sec. 3: "each 2D control point is cast along the view axis
// onto the head, then adjustable in the other views").
//
// Each control point (head-view (u, v) cm, from the photo by the view's alignment) gets a 3D
// position, by the first rule that applies (issue #18 item 1: everything known about where the
// hair is, before any guess):
//   1. Override: the project stores a depth d for this point (set by the user in another view):
//      p = to_world(u, v, d). The user's choice wins over the head.
//   2. Head: a ray from in front of the head along -toward first hits the head proper (scalp or
//      face, BodyPart) at h with normal n: p = h + thickness * n, the hair layer lying
//      `thickness` cm outside the skin.
//   3. Hull: the point is off the head (it misses the body, or the ray first meets the neck or
//      torso: hair hanging in front of them or beside them) and the other views' hair masks
//      say where hair can be along the ray (LiftOptions::hair, the photo hull of the OTHER
//      views: this view's own mask is the same all along its ray): the front-most interval
//      [back, front] of the ray inside that hull bounds the point's depth; the depth itself is
//      the guess of rules 4-6, moved onto the hull's outer surface (front) when it lies in
//      front of it and onto its back when behind (source Hull then). Taking the front itself
//      lifted 63 of 72 such points of the chin bob more than 1.5 cm from the truth: with one
//      side view the hull at a height is as deep as all the hair at that height.
//   4. Strokes: no hull along the ray, but a stroke of another view crosses it
//      (LiftOptions::strokes, from the sketch's first pass): the depth where that view's line
//      of sight through the stroke meets the ray.
//   5. Interpolated: no evidence: the depth is interpolated linearly, by 2D arc length along
//      the stroke, between the nearest points placed by rules 1-4 on either side, and held
//      constant beyond the last one at either end, so the stroke's 3D length stays its 2D
//      length there; p = to_world(u, v, d).
//   6. Plane: no point of the stroke is placed by rules 1-4: every point gets the depth of the
//      head centre (HeadModel::scalp_center()) in this view, i.e. the stroke lies in the plane
//      through the head centre facing the camera.
// Rules 3-6 never put a point inside the body: where the ray meets the neck or torso, a point
// behind the body's first hit (plus the thickness) is moved in front of it (the photo shows the
// hair there, so it is in front of what its ray hits first).
//
// The 3D curve is a Hermite spline through the lifted points whose tangents are the 2D curve's
// tangents (head-view cm, so the 3D curve projects close to the drawn one; exactly when the
// offsets along n are along the view axis) plus a depth component: at a point on the head, the
// head's slope along the tangent, -(n_u m_u + n_v m_v) / n_d, so the curve follows the hair
// layer between points; elsewhere (and at grazing hits, n_d < 0.25) the depth's rate along the
// stroke (central differences by 2D arc length, one-sided at the ends) times the 2D speed.
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/sketch/spline.h"
#include "coif/sketch/view_frame.h"

namespace coif::sketch {

/// Whether a world point (cm) lies where the other views' photos show hair (rule 3).
using HairProbe = std::function<bool(const glm::dvec3&)>;
/// The depth (cm, along this view's toward) at which another view's stroke crosses the ray
/// through head-view (u, v) (rule 4), or nullopt.
using StrokeDepth = std::function<std::optional<double>(glm::dvec2)>;

struct LiftOptions {
  double thickness = 1.0;  ///< hair layer above the skin, cm (>= 0): parameters.sketch.thickness
  HairProbe hair;          ///< empty: no photo hull
  double hull_step = 0.25; ///< cm between the samples of a ray tested against the hull (> 0)
  StrokeDepth strokes;     ///< empty: no other view's strokes
};

enum class DepthSource { Override, Head, Hull, Strokes, Interpolated, Plane };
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
