#pragma once
// Weaving a guide surface through an ordered web of 3D splines (paper Sec. 3: "for a pair of
// neighbouring splines we connect their corresponding control points by using Catmull-Rom
// splines").
//
// 1. Each spline is resampled to `samples` points uniformly spaced in arc length (sketch/spline.h),
//    so "corresponding points" are points at the same fraction of each spline's length (control
//    points of different strokes rarely correspond one to one, and strokes have different
//    numbers of them).
// 2. For each sample index j, the j-th points of the splines, in order, are joined by a
//    centripetal Catmull-Rom curve, sampled `cross` times per gap (automatic: about as dense as
//    along the splines).
// 3. The grid (rows j along the flow, columns across) is split into triangles along the shorter
//    diagonal of each quad; the flow at a vertex is the linear interpolation, across the gap,
//    of the two splines' unit tangents at sample j, normalised, so it equals the spline tangent
//    on the splines themselves.
//
// Bad input and repairs (never a crash or a NaN):
//   - fewer than 2 splines, a non-finite point, a spline of (near) zero length, two neighbouring
//     splines that coincide, or two that cross (the surface would fold over itself: detected as
//     the surface normal t x (P_{k+1} - P_k) turning over between consecutive samples), or flows
//     that cancel (neighbours running in opposite directions at one sample): BadInput naming
//     the splines;
//   - a spline drawn in the opposite direction to its neighbour (its start nearer the
//     neighbour's end): reversed, with a warning (hair runs root to tip across a surface);
//   - neighbouring splines that touch (e.g. meet at the crown): kept, the zero-area triangles
//     of the pinch are dropped.
#include <span>
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/sketch/spline.h"
#include "coif/surfaces/guide_surface.h"

namespace coif::surfaces {

struct WeaveOptions {
  int samples = 16;             ///< points per spline, 2..1000 (project Surface::samples)
  int cross = 0;                ///< points per gap between neighbouring splines; 0 = automatic
  int max_cross = 32;           ///< cap of the automatic choice
};

/// `names` (optional, one per spline) name the splines in messages, e.g. "views[0].strokes[2]";
/// `where` names the surface.
Result<GuideSurface> weave_surface(std::span<const sketch::Spline3> splines,
                                   const WeaveOptions& options = {},
                                   std::string_view where = "surface",
                                   std::span<const std::string> names = {});

}  // namespace coif::surfaces
