#pragma once
// Voxel-volume selection and edits (issue 7, item 5; paper Sec. 4.3) in an orthographic view
// that looks along a world axis (the front, back, left and right photo views, or the 3D view
// after numpad 1/3/7). Every edit is AddVolumeEdit; the volume stage replays the list.
//
//   Box shape: left drag draws a rectangle; on release it becomes select_box with the
//     rectangle's world extent on the two screen axes and the volume bounds along the view
//     axis (the box is extruded through the whole volume), clipped to the bounds.
//   Sphere shape: press at the centre (at the middle of the volume bounds along the view axis),
//     drag out the radius; on release select_sphere.
//   Mode: plain = replace the selection (unselect, then add: two commands), Shift = add,
//     Ctrl = remove (SelectMode::Remove).
//   Keys: H hide, Alt+H unhide all, Delete / X delete the selection, Shift+Delete / Shift+X
//     delete everything not selected, Alt+A (Blender's "select none") clears the selection.
// Views that do not look along a world axis are refused with a message (their extruded
// rectangle is not a box).
#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/screen.h"

namespace coif::tools {

enum class VolumeShape { Box, Sphere };

/// The volume grid's extent, cm (the pipeline's resolved bounds).
struct VolumeBounds {
  glm::dvec3 lo{-20.0}, hi{20.0};
};

/// The view axis a projection looks along: 0, 1, 2 for x, y, z, or -1 when it is not a world
/// axis within `tolerance` (cosine distance) or the projection is not orthographic.
int view_axis(const ScreenProjection& s, double tolerance = 1e-4);

/// The world box a screen rectangle (two corners, pixels) selects in an axis view, clipped to
/// `bounds`; nullopt when the view is not an axis view or the box misses the volume.
std::optional<std::pair<glm::dvec3, glm::dvec3>> screen_rect_to_box(
    const ScreenProjection& s, glm::dvec2 a_px, glm::dvec2 b_px, const VolumeBounds& bounds);

/// The one-shot edits, for buttons: hide, unhide_all, delete_selected, delete_unselected,
/// undo, reset, and unselect (no shape).
project::Command volume_command(project::VolumeOp op);

class VolumeTool {
 public:
  VolumeTool() = default;

  ToolResult handle(const InputEvent& e, const ScreenProjection& projection,
                    const VolumeBounds& bounds);

  VolumeShape shape() const { return shape_; }
  void set_shape(VolumeShape s) { shape_ = s; }
  bool dragging() const { return drag_.has_value(); }
  /// The rubber band to draw while dragging: the rectangle's corners, or the sphere's screen
  /// centre and the cursor.
  std::optional<std::pair<glm::dvec2, glm::dvec2>> rubber_band() const;
  const std::string& message() const { return message_; }

 private:
  struct Drag {
    glm::dvec2 start{0.0}, now{0.0};
    Modifiers mods;
  };
  VolumeShape shape_ = VolumeShape::Box;
  std::optional<Drag> drag_;
  std::string message_;
};

}  // namespace coif::tools
