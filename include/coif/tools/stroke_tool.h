#pragma once
// Sketching strokes in a photo view (issue 7, item 4; paper Sec. 3). One StrokeTool serves every
// photo view (the stroke selection for connecting may span views); each event says which view
// it happened in. Picking is in view pixels, through the view's View2D and alignment; stroke
// points are stored in photo pixels.
//
// Left button (no Alt):
//   press on a control point (within pick_radius_px) ... selects it (and its stroke; Shift adds
//       the stroke to the selection); dragging moves it: SetStrokePoints Move, one merge key per
//       point, so a drag is one undo step.
//   Ctrl+press on a curve (within curve_pick_radius_px) ... inserts a point there:
//       SetStrokePoints Insert; dragging then moves it.
//   press on a curve while no stroke is being drawn ... selects that stroke (Shift toggles it
//       in the selection); no command.
//   press on empty space:
//       no stroke being drawn: the first point of a new stroke is kept *pending* (a stroke needs
//           two points; pending_point() is for drawing it) - no command;
//       with a pending point: AddStroke with both points (appended to the view);
//       with a stroke being drawn: SetStrokePoints Insert at its end.
//       The new point follows the cursor while the button is held (Move commands).
// Keys: Delete / Backspace: the selected point (SetStrokePoints Delete; a stroke left with < 2
//   points is removed: RemoveStroke), else the pending point, else the selected strokes
//   (RemoveStroke each, highest index first). Enter / Escape: finish the stroke being drawn
//   (Escape with nothing drawn clears the selection). `toggle_kind_key` (K): Hermite <->
//   Catmull-Rom (SetStrokeKind) of the selected point's stroke, else the stroke being drawn,
//   else every selected stroke.
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/project/commands.h"
#include "coif/tools/input.h"
#include "coif/tools/view2d.h"

namespace coif::tools {

/// One control point of one stroke of one view.
struct PointRef {
  int view = -1, stroke = -1, point = -1;
  bool operator==(const PointRef&) const = default;
};

struct StrokeToolOptions {
  double pick_radius_px = 8.0;        ///< control point picking radius, view pixels
  double curve_pick_radius_px = 6.0;  ///< curve picking radius, view pixels
  double drag_threshold_px = 3.0;     ///< a press moves its point only after this much motion
  project::SplineKind new_stroke_kind = project::SplineKind::Hermite;
  bool new_stroke_snap = true;
  /// What new strokes are: guide strokes (woven into surfaces) or part lines on the scalp.
  project::StrokeRole new_stroke_role = project::StrokeRole::Guide;
  Key toggle_kind_key = Key::K;
  int surface_samples = 16;           ///< Surface::samples of connect_selected()
};

/// The photo view an event happened in.
struct PhotoViewContext {
  int view = 0;             ///< index into Document::views
  View2D view2d;            ///< its pan/zoom
  glm::dvec2 viewport{1.0}; ///< its size, pixels
};

class StrokeTool {
 public:
  explicit StrokeTool(StrokeToolOptions options = {}) : options_(options) {}

  /// One event in photo view `ctx.view` of `doc` (the document as the app has it now: the
  /// returned commands are not yet applied). Events with Alt or other buttons are not used.
  ToolResult handle(const InputEvent& e, const project::Document& doc,
                    const PhotoViewContext& ctx);

  /// AddSurface through the selected strokes (>= 2), ordered across the surface by
  /// order_across() whatever order they were clicked in. BadInput with what to do otherwise.
  Result<project::Command> connect_selected(const project::Document& doc) const;

  /// Ends the stroke being drawn and drops a pending point.
  void finish();
  void clear_selection();

  /// The first point of a stroke not yet added (photo pixels) and its view, for drawing.
  std::optional<glm::dvec2> pending_point() const { return pending_; }
  int pending_view() const { return pending_view_; }
  /// The stroke being drawn (view, stroke), if any.
  std::optional<project::StrokeRef> active_stroke() const;
  std::optional<PointRef> selected_point() const { return selected_point_; }
  const std::vector<project::StrokeRef>& selected_strokes() const { return selected_; }
  bool dragging() const { return drag_.has_value(); }

  const StrokeToolOptions& options() const { return options_; }
  void set_options(const StrokeToolOptions& o) { options_ = o; }

 private:
  struct Drag {
    PointRef target;              ///< point == -1: the pending point
    glm::dvec2 grab_offset{0.0};  ///< point - cursor, photo pixels
    glm::dvec2 press_px{0.0};
    bool started = false;         ///< moved past the threshold
  };
  void sync(const project::Document& doc);
  void select_stroke(project::StrokeRef ref, bool add, bool toggle);
  ToolResult press(const InputEvent& e, const project::Document& doc, const PhotoViewContext& c);
  ToolResult key(const InputEvent& e, const project::Document& doc);
  void forget_stroke(int view, int stroke);

  StrokeToolOptions options_;
  std::optional<glm::dvec2> pending_;
  int pending_view_ = -1;
  int active_view_ = -1, active_stroke_ = -1;
  std::optional<PointRef> selected_point_;
  std::vector<project::StrokeRef> selected_;
  std::optional<Drag> drag_;
};

/// The order of strokes across the surface they span: each stroke's direction (first to last
/// point, flipped to agree with the first stroke) gives the mean direction d; each stroke's
/// arc-length centroid, projected onto the plane perpendicular to d, gives its position, and the
/// strokes are sorted along the principal axis of those positions (sign fixed so the axis's
/// largest component is positive: left to right in a front view). Click order does not matter.
/// `polylines`: #S strokes, each #P_i >= 1 points (world or head-view cm embedded in 3D).
std::vector<int> order_across(std::span<const std::vector<glm::dvec3>> polylines);

/// Index of the segment of a stroke's displayed curve nearest `screen_px` and its distance in
/// pixels (the curve is the centripetal Catmull-Rom through the points, which Hermite strokes
/// also pass through). `points_px`: the stroke's control points in view pixels, #P >= 2.
struct CurvePick {
  int segment = -1;
  double distance_px = 1e300;
  glm::dvec2 closest_px{0.0};
};
CurvePick pick_curve(std::span<const glm::dvec2> points_px, glm::dvec2 screen_px);

}  // namespace coif::tools
