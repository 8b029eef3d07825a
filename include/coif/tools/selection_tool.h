#pragma once
// The hair selection tool (issue 14 item 2): input events of one view in, changes of a
// SelectionSet (selection_set.h) out. The same machine serves the photo views (orthographic,
// tools::screen_projection of the View2D) and the 3D view (the orbit camera's projection).
//
//   Rect ..... left drag draws a rectangle -> "screen_rect"
//   Lasso .... left drag draws a polygon -> "screen_lasso" (>= 3 points, else nothing)
//   Brush .... left drag paints discs of radius_px -> "screen_circle"s (one per half radius
//              moved; a click paints one)
//   Scalp .... (3D view) left drag paints on the head: where the ray through the cursor meets
//              the head mesh, a "sphere" of the brush's radius in cm that tests roots, so the
//              strands rooted in the painted patch are selected
//   Shift adds, Ctrl subtracts, plain replaces; for a drag that paints several discs only the
//   first one replaces. A click (a rectangle or lasso smaller than 3 px) without Shift/Ctrl
//   selects nothing, as clicking empty space does in Blender.
//   Keys: A select all, Alt+A none, I invert, [ and ] brush radius.
// `test` is Root (the strand's root must fall in the region) or Any (any point). `near_side`
// restricts each region to strands rooted on the half of the head facing the view (the plane
// through `head_center` across the view direction).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/tools/input.h"
#include "coif/tools/screen.h"
#include "coif/tools/selection_set.h"

namespace coif::tools {

enum class SelectShape { Rect, Lasso, Brush, Scalp };

struct SelectionToolOptions {
  SelectShape shape = SelectShape::Lasso;
  project::SelectionTest test = project::SelectionTest::Any;
  bool near_side = true;
  double radius_px = 20.0;      ///< brush radius, view pixels
  double min_radius_px = 2.0, max_radius_px = 400.0;
  double lasso_spacing_px = 3.0;  ///< a lasso point is recorded once the cursor moved this far
};

/// Where the ray through a view pixel first meets the head (world cm), for the Scalp shape.
using HeadHit = std::function<std::optional<glm::dvec3>(const Ray&)>;

class SelectionTool {
 public:
  explicit SelectionTool(SelectionToolOptions options = {}) : options_(options) {}

  /// One event in a view with `projection`; edits `selection`. `consumed` is true for the
  /// events the tool used; it never makes document commands (the selection is the artist's
  /// working state until a styling step stores it).
  ToolResult handle(const InputEvent& e, const ScreenProjection& projection, SelectionSet& selection,
                    const glm::dvec3& head_center = glm::dvec3(0.0), const HeadHit& head_hit = {});

  const SelectionToolOptions& options() const { return options_; }
  void set_options(const SelectionToolOptions& o);
  bool dragging() const { return drag_.has_value(); }
  /// What to draw while dragging: the rectangle's two corners, the lasso's points, or the
  /// brush discs painted so far (centres; radius_px).
  const std::vector<glm::dvec2>& outline() const { return outline_; }
  const std::string& message() const { return message_; }

  /// The region a shape makes (exposed for tests and the stored-selection round trip).
  project::Selection screen_region(project::SelectionKind kind, const ScreenProjection& p) const;

 private:
  struct Drag {
    Modifiers mods;
    SelectOp op = SelectOp::Replace;
    int painted = 0;  ///< discs painted by this drag
  };
  void paint(glm::dvec2 px, const ScreenProjection& p, SelectionSet& sel, const glm::dvec3& head_center,
             const HeadHit& head_hit);
  std::optional<glm::dvec4> plane(const ScreenProjection& p, glm::dvec2 px, const glm::dvec3& head_center) const;

  SelectionToolOptions options_;
  std::optional<Drag> drag_;
  std::vector<glm::dvec2> outline_;
  glm::dvec2 last_paint_{0.0};
  std::string message_;
};

/// The nearest hit of a ray with a triangle mesh (positions cm, 3 indices per triangle), or
/// nullopt (Moller-Trumbore, both faces).
std::optional<glm::dvec3> ray_mesh_hit(const Ray& ray, const std::vector<glm::vec3>& positions,
                                       const std::vector<std::uint32_t>& indices);

}  // namespace coif::tools
