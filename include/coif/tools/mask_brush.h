#pragma once
// The hair-mask brush of the photo views (issue 12, item 4): the artist paints over the view's
// computed hair mask (alpha or grabCut) to add hair the segmentation missed or remove what it
// took for hair. Each drag becomes one project::MaskEdit (a disc of the brush radius swept along
// the cursor's path, in photo pixels) appended to the view's HairMask by one SetViewMask on
// release, so a drag is one undo step and the volume stage (which the mask carves) re-runs once
// per stroke rather than on every mouse move.
//
//   left drag ............ paints with the tool's mode (add, unless toggled to remove)
//   Shift or Alt + drag .. paints with the other mode (remove while the tool adds, and back)
//   X .................... toggles the tool's mode
//   [ and ] .............. brush radius / and x radius_step (clamped to [min, max] photo px)
//   Escape ............... drops the stroke being painted (no command)
// A click without motion paints one disc. The brush radius is in photo pixels, like the edits it
// makes, so the painted region does not depend on the view's zoom; brush_screen_radius() gives
// the circle to draw under the cursor.
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/stroke_tool.h"

namespace coif::tools {

struct MaskBrushOptions {
  double radius_px = 15.0;        ///< initial brush radius, photo pixels
  double min_radius_px = 1.0;     ///< [ stops here
  double max_radius_px = 2000.0;  ///< ] stops here (the project's limit for an edit's radius)
  double radius_step = 1.25;      ///< factor per [ or ] press, > 1
  /// A new path point is recorded once the cursor is this fraction of the radius (at least one
  /// photo pixel) from the last one. The edit is a swept disc, so spacing never leaves gaps; it
  /// only keeps the point list short.
  double spacing = 0.2;
  int max_points = 100000;        ///< points per edit (the project's limit); later moves are dropped
};

class MaskBrushTool {
 public:
  explicit MaskBrushTool(MaskBrushOptions options = {});

  /// One event in photo view `ctx.view` of `doc` (the document as the app has it now).
  /// Middle/right buttons and Ctrl+left are left to other handlers.
  ToolResult handle(const InputEvent& e, const project::Document& doc, const PhotoViewContext& ctx);

  project::MaskEditMode mode() const { return mode_; }
  void set_mode(project::MaskEditMode m) { mode_ = m; }
  void toggle_mode();
  /// The mode a drag started with these modifiers paints: Shift or Alt invert the tool's mode.
  project::MaskEditMode mode_for(const Modifiers& m) const;

  double radius_px() const { return radius_; }
  /// Sets the radius, clamped to the options' range.
  void set_radius_px(double r);

  bool dragging() const { return stroke_.has_value(); }
  /// The stroke being painted (photo pixels) and its view, for drawing; nullopt when idle.
  const std::optional<project::MaskEdit>& active_edit() const { return stroke_; }
  int active_view() const { return view_; }
  /// Why the last press did nothing ("" when it worked), for the status bar.
  const std::string& message() const { return message_; }
  const MaskBrushOptions& options() const { return options_; }

 private:
  MaskBrushOptions options_;
  project::MaskEditMode mode_ = project::MaskEditMode::Add;
  double radius_ = 15.0;
  std::optional<project::MaskEdit> stroke_;
  int view_ = -1;
  std::string message_;
};

/// Screen pixels per photo pixel of a photo view at `photo_px` (the alignment's scale times the
/// view's zoom): the brush circle's screen radius is radius_px times this.
double screen_pixels_per_photo_pixel(const PhotoViewContext& ctx, const project::Alignment& a,
                                     glm::dvec2 photo_px);

}  // namespace coif::tools
