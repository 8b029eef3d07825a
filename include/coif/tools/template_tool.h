#pragma once
// Placing a template surface (bun, ponytail, ...) with handles (issue 7, item 4), in any view
// seen through a ScreenProjection. The template's placement is project::TemplateTransform:
// M = T(translate) Rz Ry Rx S(scale) (Euler degrees applied X, then Y, then Z, as
// surfaces::placement_matrix). Handles are drawn at the template's origin, `handle_px` long
// whatever the zoom:
//   Translate: world X/Y/Z arrows (drag moves along the axis, following the cursor's
//     projection on it); the centre moves in the view plane.
//   Rotate: world X/Y/Z axes; an axis pointing at the viewer turns with the cursor's angle
//     about the origin (counter-clockwise as seen from the axis tip = positive; its handle is a
//     ring of half the handle length, grabbed anywhere on it), the others
//     by dragging across them (`rotate_degrees_per_px`).
//   Scale: the template's own (rotated) axes; dragging one handle length outwards doubles that
//     axis; the centre scales all three (drag right/up = larger).
// Press off the handles near another template's origin selects it. Keys: G translate, R rotate,
// S scale (Blender). Dragging emits SetTemplateTransform (one merge key per template).
#include <array>
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/screen.h"

namespace coif::tools {

enum class TransformMode { Translate, Rotate, Scale };

/// Rz * Ry * Rx of Euler angles in degrees.
glm::dmat3 euler_to_matrix(const glm::dvec3& degrees);
/// The Euler angles (degrees, x and z in (-180, 180], y in [-90, 90]) of a rotation matrix.
glm::dvec3 matrix_to_euler(const glm::dmat3& r);

struct TemplateToolOptions {
  double handle_px = 80.0;
  double pick_radius_px = 7.0;
  double rotate_degrees_per_px = 0.5;
};

/// A handle as drawn: axis 0/1/2 (x, y, z) or 3 for the centre, from `a_px` to `b_px`; a
/// rotation axis seen end-on is a ring of `ring_radius_px` around `a_px` instead.
struct Handle {
  int axis = 0;
  glm::dvec2 a_px{0.0}, b_px{0.0};
  glm::dvec3 direction{0.0};  ///< world unit direction of the axis (0 for the centre)
  bool ring = false;
  double ring_radius_px = 0.0;
};

class TemplateTool {
 public:
  explicit TemplateTool(TemplateToolOptions options = {}) : options_(options) {}

  ToolResult handle(const InputEvent& e, const project::Document& doc,
                    const ScreenProjection& projection);

  /// The handles of the selected template in this view (none when nothing is selected).
  std::vector<Handle> handles(const project::Document& doc, const ScreenProjection& p) const;

  TransformMode mode() const { return mode_; }
  void set_mode(TransformMode m) { mode_ = m; }
  int selected() const { return selected_; }
  void select(int template_index) { selected_ = template_index; }
  bool dragging() const { return drag_.has_value(); }
  /// The axis being dragged (0..2, 3 = centre), -1 when none.
  int active_axis() const { return drag_ ? drag_->axis : -1; }

 private:
  struct Drag {
    int axis = 0;
    Handle handle;
    project::TemplateTransform start;
    glm::dvec2 press_px{0.0};
    double press_depth = 0.0;  ///< NDC depth of the origin
  };
  TemplateToolOptions options_;
  TransformMode mode_ = TransformMode::Translate;
  int selected_ = -1;
  std::optional<Drag> drag_;
};

}  // namespace coif::tools
