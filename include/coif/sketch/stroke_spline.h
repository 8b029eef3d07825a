#pragma once
// Strokes to 2D splines in photo pixels (paper Sec. 3, "Surface Modeling"): the user clicks
// control points along a strand; the curve between them either follows the photo's 2D
// orientation field (kind "hermite") or ignores it (kind "catmull-rom"), and "snap" first
// slides the interior control points onto the field's streamlines.
//
// Photo coordinates are continuous image coordinates (imaging/image.h): pixel (x, y) covers
// [x, x+1) x [y, y+1), x right, y down, the same frame the orientation field is sampled in.
//
// Hermite: segment i from P_i to P_{i+1}, chord c_i = P_{i+1} - P_i, gets the tangents
//   M_i = |c_i| align(f(P_i), c_i),   N_i = |c_i| align(f(P_{i+1}), c_i)
// where f is the field's unit direction and align flips it to within 90 degrees of the chord,
// so the curve keeps going from the first control point to the last. Scaling by the chord
// length makes the curve's shape independent of the photo's resolution (and equals the
// Catmull-Rom speed for a straight stroke). Where the field's confidence at a control point is
// below `min_confidence` (skin, background, crossings) the centripetal Catmull-Rom direction is
// used instead, so a stroke drawn off the hair is still a smooth curve through its points.
//
// Catmull-Rom: the centripetal variant (alpha = 0.5, see spline.h): it passes through every
// control point, needs no field, and unlike the uniform variant never loops or cusps inside a
// segment when control points are unevenly spaced, which hand-clicked points always are.
//
// Snapping (our design; the paper only says strokes "align with the orientation field"): the
// end points stay where the user put them. For a few Gauss-Seidel sweeps, each interior point
// P_i is moved along n_i, the normal of the field direction f_i at P_i, to where the
// streamlines through its neighbours cross the line P_i + s n_i: the streamline is traced from
// P_{i-1} forwards and from P_{i+1} backwards (midpoint-rule steps of `trace_step` pixels,
// each step's direction aligned with the previous one), and P_i moves to the mean of the
// crossings that exist, by at most `max_step` per sweep and `max_distance` from where the user
// put it. A point where the field is not confident, or neither trace crosses, stays. When the
// neighbours lie on one streamline, so does P_i after the sweep; sweeping propagates that along
// the stroke, so the control points of a stroke drawn roughly along a strand end up on the
// streamlines between its ends.
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "coif/core/result.h"
#include "coif/imaging/orientation_field.h"
#include "coif/project/document.h"
#include "coif/sketch/spline.h"

namespace coif::sketch {

struct SnapOptions {
  int iterations = 6;           ///< Gauss-Seidel sweeps over the interior points
  double trace_step = 0.5;      ///< streamline step, pixels
  double max_step = 4.0;        ///< largest move of one point in one sweep, pixels
  double max_distance = 12.0;   ///< largest total move from the drawn position, pixels
  double min_confidence = 0.1;  ///< points where the field is less confident do not move
};

struct HermiteOptions {
  double min_confidence = 0.05;  ///< below this the Catmull-Rom direction replaces the field's
};

/// Control points with interior points moved onto the field's streamlines (see above).
/// #P in, #P out; the first and last are unchanged. Points outside the field are clamped to it
/// for sampling (orientation_field.h) and therefore rarely move.
std::vector<glm::dvec2> snap_to_field(std::span<const glm::dvec2> points,
                                      const imaging::OrientationField& field,
                                      const SnapOptions& options = {});

/// Hermite spline through the points with tangents from the field (see above). Consecutive
/// points must differ.
Spline2 hermite_from_field(std::span<const glm::dvec2> points,
                           const imaging::OrientationField& field,
                           const HermiteOptions& options = {});

/// Traces the streamline of the field from `start` with initial heading `heading` for at most
/// `length` pixels (midpoint rule, steps of `step` pixels). Returns the polyline, start first.
/// Stops early where the field's confidence falls below `min_confidence` (0 = never).
std::vector<glm::dvec2> trace_streamline(const imaging::OrientationField& field, glm::dvec2 start,
                                         glm::dvec2 heading, double length, double step = 0.5,
                                         double min_confidence = 0.0);

struct StrokeSplineOptions {
  SnapOptions snap;
  HermiteOptions hermite;
  /// Consecutive control points closer than this (pixels) are merged: a repair, with a warning.
  double coincident_tolerance = 1e-6;
};

struct StrokeSpline {
  std::vector<glm::dvec2> drawn;     ///< control points as stored, after merging duplicates, px
  std::vector<glm::dvec2> control;   ///< after snapping (== drawn when snap is off), px
  std::vector<int> source_index;     ///< for each control point, its index in Stroke::points
  Spline2 curve;                     ///< photo pixels
};

/// The 2D spline of one stroke. `field` may be null only when the stroke is Catmull-Rom without
/// snap (stroke_needs_field); `where` names the stroke in messages ("views[0].strokes[3]").
/// BadInput for non-finite points, fewer than 2 distinct points, or a missing field.
Result<StrokeSpline> build_stroke_spline(const project::Stroke& stroke,
                                         const imaging::OrientationField* field,
                                         const StrokeSplineOptions& options = {},
                                         std::string_view where = "stroke");

/// True when the stroke uses the photo's orientation field (Hermite tangents or snapping).
bool stroke_needs_field(const project::Stroke& stroke);

/// The imaging stage's parameters for the project's "parameters.imaging": `window` is the
/// standard deviation of the tensor smoothing in pixels, realised as the odd box whose standard
/// deviation (size / sqrt(12)) is nearest; `scales` are gradient sigmas: the first is the
/// derivative-of-Gaussian sigma and the others become window multipliers scales[i] / scales[0]
/// (the imaging stage computes gradients once and widens the window per scale).
imaging::OrientationParams orientation_params(const project::ImagingParams& p);

}  // namespace coif::sketch
