#pragma once
// Aligning a photo to the head (issue 7, item 3; paper Sec. 3 "Image alignment"). The photo
// view is anchored on the head (view2d.h), so these drags move the photo under a fixed head.
// Every edit is SetAlignment of the view (one merge key per view: a drag is one undo step);
// drags write the numbers and drop the landmarks (which would otherwise win, sketch/alignment.h).
//
//   left drag ............ translate: the photo point under the cursor stays under it
//   Shift+left drag ...... scale about the photo's centre by the cursor's distance from it over
//                          the press point's, whichever way the drag goes (Blender's S): the
//                          grabbed point follows the cursor's distance from the centre
//   Ctrl+left drag ....... rotate about the photo's centre, following the cursor's angle
//   Ctrl+wheel ........... scale about the cursor (x1.05 per step)
//   landmark mode ........ click a photo point, then the head point it shows (head-view cm, on
//       the silhouette); from the second pair on, each completed pair emits SetAlignment with
//       the fitted similarity (sketch::fit_similarity) and the pairs stored as landmarks; the
//       fourth pair ends the mode. Enter ends it, Escape drops an unfinished pair and ends it,
//       Backspace / Delete removes the last click.
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/stroke_tool.h"

namespace coif::tools {

struct AlignToolOptions {
  double wheel_scale_per_step = 1.05;
};

class AlignTool {
 public:
  explicit AlignTool(AlignToolOptions options = {}) : options_(options) {}

  /// One event in photo view `ctx.view`; `photo_size` (pixels) gives the rotation pivot.
  ToolResult handle(const InputEvent& e, const project::Document& doc,
                    const PhotoViewContext& ctx, glm::dvec2 photo_size);

  /// Starts placing landmark pairs in `view` (clears unfinished pairs).
  void begin_landmarks(int view);
  void end_landmarks();
  bool landmark_mode() const { return landmark_view_ >= 0; }
  /// The pairs placed so far (the last may lack its head point: see awaiting_head()).
  const std::vector<project::Landmark>& landmarks() const { return pairs_; }
  bool awaiting_head() const { return half_; }
  /// The last fit's error ("" when it worked), e.g. coincident points.
  const std::string& message() const { return message_; }
  bool dragging() const { return drag_.has_value(); }

 private:
  enum class DragKind { Translate, Scale, Rotate };
  struct Drag {
    DragKind kind;
    int view;
    project::Alignment start;
    glm::dvec2 press_px{0.0};
    glm::dvec2 press_head{0.0};  ///< head cm under the press
    glm::dvec2 pivot_head{0.0};  ///< rotation pivot, head cm
  };
  ToolResult landmark_click(const InputEvent& e, const project::Document& doc,
                            const PhotoViewContext& ctx);
  std::optional<project::Command> fit(int view);

  AlignToolOptions options_;
  std::optional<Drag> drag_;
  int landmark_view_ = -1;
  std::vector<project::Landmark> pairs_;
  bool half_ = false;  ///< the last pair has its photo point only
  std::string message_;
};

/// The alignment scaled by `factor` about head point `pivot` (the pivot's photo point stays).
project::Alignment scaled_about(const project::Alignment& a, glm::dvec2 pivot, double factor);
/// The alignment turned by `degrees` (counter-clockwise in head view) about head point `pivot`.
project::Alignment rotated_about(const project::Alignment& a, glm::dvec2 pivot, double degrees);

}  // namespace coif::tools
