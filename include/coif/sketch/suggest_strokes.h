#pragma once
// Suggested strokes (issue #13 item 3): strokes proposed from a photo's own 2D orientation
// field, for the artist to accept, edit or delete like drawn ones.
//
// Candidates: seed pixels on a square lattice `seed_spacing_px` apart, in the hair mask with
// confidence >= min_confidence, each traced both ways along the field (midpoint rule, steps of
// `step_px`, every step's direction aligned with the last) until the trace leaves the mask,
// the field's confidence drops below min_confidence, it turns more than `max_turn_deg` in one
// step, comes back within a step of its own start (a closed loop), or reaches max_length_px.
// The two halves joined are one candidate, scored by length * mean confidence; candidates
// shorter than min_length_px, and loops (a chord under 0.3 of the length: a curl seen end on,
// a vortex of the field), are dropped.
//
// Strokes act on the hair only through guide surfaces (pipeline/stroke_use.h), so strokes are
// suggested in groups a surface can be woven through: an anchor and a partner beside it (three
// strokes, partners on both sides, for the last group when k is odd). A partner is traced from
// the anchor's root moved `partner_gap_px` across the flow, heading the way the anchor starts,
// for at most the anchor's length; it is kept when it is at least 3/4 as long and the two lie
// side by side as the weave needs (matched by arc-length fraction, the gap keeps to one side of
// their common direction and never runs along it; surfaces/weave.cpp's test). Gaps of 1, 5/3
// and 2/3 of partner_gap_px are tried on each side in turn.
//
// Anchors (farthest-point greedy over the hair region): the first is the best scored
// candidate; each next one maximises score * min(1, d / R), where d is its smallest distance to
// the strokes already chosen (a distance map of them, recomputed after each group) and R =
// sqrt(hair area / groups) the spacing at which the groups would tile the region. A candidate
// closer than min_spacing * R to a chosen stroke is never an anchor; an anchor without a partner
// is passed over; when no candidate is left and fewer than k strokes are chosen, the spacing is
// halved (down to 2 steps), so k is honoured whenever the region holds enough streamlines.
// Deterministic: no randomness, candidates in lattice order, ties kept in that order.
//
// Root to tip: a stroke's first point is its root. A streamline that rises to an apex and falls
// on both sides by more than 1/20 of its length (over the crown seen from the back, over a
// parting) is two strands: it is split there, keeping the seed's part, whose apex is its root.
// Otherwise the chord (last point - first point) is turned to point down the photo's gravity
// `down` where it is clearly vertical (|cos| >= vertical_cos), else away from the scalp's
// projected centre `scalp_px` (hair leaves the parting and the crown outwards), else down.
//
// Coordinates are continuous photo pixels as everywhere in the sketch stage (pixel (x, y)
// covers [x, x+1) x [y, y+1), x right, y down); the strokes are the project's own
// (project::Stroke: Hermite, snapped, control points by arc length along the trace).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "coif/core/result.h"
#include "coif/imaging/orientation_field.h"
#include "coif/project/document.h"

namespace coif::sketch {

struct SuggestOptions {
  int count = 20;                ///< k, strokes wanted (>= 1)
  double min_confidence = 0.3;   ///< the photo constraints' own threshold
  /// Trace step, pixels; 0: analysis_scale of the photo (one analysis pixel).
  double step_px = 0;
  /// Seed lattice spacing, pixels; 0: sqrt(hair area) / 48, at least 2 steps.
  double seed_spacing_px = 0;
  /// Shortest candidate, pixels; 0: sqrt(hair area) / 6.
  double min_length_px = 0;
  /// Longest candidate, pixels; 0: the photo's long side.
  double max_length_px = 0;
  double max_turn_deg = 35;      ///< largest turn of one step
  double min_spacing = 0.35;     ///< hard spacing between strokes, in units of R (above)
  /// Control points: one per `point_spacing_px` of the trace (0: sqrt(hair area) / 10),
  /// clamped to [min_points, max_points].
  double point_spacing_px = 0;
  int min_points = 3;
  int max_points = 10;
  double vertical_cos = 0.5;     ///< |cos(chord, down)| from which gravity decides the sign
  /// Anchor to partner, pixels across the flow; 0: sqrt(hair area) / 16. The document-level
  /// suggest_view_strokes sets 1.5 cm through the view's alignment.
  double partner_gap_px = 0;
};

/// Checks the options; the message names the field and its range.
Status validate(const SuggestOptions& options);

/// What one photo offers: its field, its hair mask and which way is down and where the scalp is.
struct SuggestInput {
  const imaging::OrientationField* field = nullptr;  ///< the photo's field (its pixels)
  std::span<const std::uint8_t> mask;  ///< field->width * field->height, nonzero = hair
  glm::dvec2 down{0.0, 1.0};           ///< world gravity in the photo (unit after normalising)
  std::optional<glm::dvec2> scalp_px;  ///< the scalp's centre projected into the photo
};

struct SuggestedStroke {
  project::Stroke stroke;             ///< control points root to tip
  std::vector<glm::dvec2> trace;      ///< the streamline it samples, root to tip
  double length_px = 0;
  double mean_confidence = 0;
  /// Distance to the nearest stroke chosen before it, pixels (infinity for the first).
  double spacing_px = 0;
};

struct SuggestResult {
  std::vector<SuggestedStroke> strokes;  ///< in the order chosen, group by group
  /// Each group's strokes (indices into `strokes`) in order across the group: one guide
  /// surface each. A lone stroke (k = 1) is a group of one.
  std::vector<std::vector<int>> groups;
  std::int64_t candidates = 0;           ///< streamlines long enough to choose from
  double hair_area_px = 0;               ///< mask pixels with confident orientation
  double spread_px = 0;                  ///< R, the tiling spacing of k strokes
  double min_spacing_px = 0;             ///< the spacing in force when the last was chosen
};

/// The suggested strokes of one photo. BadInput for an empty field, a mask of another size or
/// bad options. Fewer than `count` strokes (even none) when the hair region holds fewer
/// distinct streamlines; the caller says so.
Result<SuggestResult> suggest_strokes(const SuggestInput& input,
                                      const SuggestOptions& options = {});

/// The photo direction of world gravity (-y) for a view: through its frame (up is +v for every
/// side) and its alignment's rotation, so a turned photo turns its down with it.
glm::dvec2 photo_down(const project::Alignment& alignment);

}  // namespace coif::sketch
