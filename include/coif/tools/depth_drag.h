#pragma once
// Changing a lifted control point's depth by dragging it in another view (issue 7, item 4;
// paper Sec. 3: points are "cast along the view axis onto the head, then adjustable in the
// other views"). A stroke drawn in view A fixes each point's (u, v) in A; only its depth along
// A's axis (sketch/view_frame.h: `toward`) is free. In another view B the point moves along the
// screen image of that axis: the drag is projected onto it, and the depth changes by the drag's
// length along it divided by the axis's pixels per cm. Views whose axis is A's own (front and
// back) cannot change the depth: such a press is not used.
//
// Emits SetPointDepth {A's view, stroke, point, set_in_view = B, depth} while dragging (one
// merge key per point, so a drag is one undo step); Delete after picking clears the override
// (depth nullopt) and the point falls back to the head.
#include <optional>
#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/screen.h"
#include "coif/tools/stroke_tool.h"

namespace coif::tools {

/// A lifted control point shown in a view: which stroke point it is and where it is now.
struct LiftedPoint {
  PointRef ref;          ///< the stroke's own view, stroke and point index
  glm::dvec3 world{0.0}; ///< its lifted position, cm
};

struct DepthDragOptions {
  double pick_radius_px = 8.0;
  /// The depth axis must show at least this many pixels per cm on screen (relative to the
  /// view's in-plane pixels per cm) to be draggable; below, the view looks along it.
  double min_axis_ratio = 0.1;
};

class DepthDrag {
 public:
  explicit DepthDrag(DepthDragOptions options = {}) : options_(options) {}

  /// One event in view `in_view` (index into doc.views, or -1 for the 3D view) seen through
  /// `projection`; `points` are the lifted points drawn there. Points of strokes drawn in
  /// `in_view` itself are skipped (their depth is along this view's axis).
  ToolResult handle(const InputEvent& e, const project::Document& doc, int in_view,
                    const ScreenProjection& projection, std::span<const LiftedPoint> points);

  bool dragging() const { return drag_.has_value(); }
  /// The point picked last (dragged now or before), for highlighting.
  std::optional<PointRef> picked() const { return picked_; }
  /// Why the last press on a point did not start a drag ("" when it did).
  const std::string& message() const { return message_; }

 private:
  struct Drag {
    PointRef ref;
    int in_view = -1;
    glm::dvec2 press_px{0.0};
    glm::dvec2 axis_px{0.0};  ///< screen pixels per cm of depth
    double start_depth = 0.0;
  };
  DepthDragOptions options_;
  std::optional<Drag> drag_;
  std::optional<PointRef> picked_;
  int picked_in_view_ = -1;
  std::string message_;
};

}  // namespace coif::tools
