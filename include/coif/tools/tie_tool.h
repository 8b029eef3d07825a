#pragma once
// Placing ties (hair bands, issue #18) with handles in any view seen through a ScreenProjection,
// most usefully the 3D view. A tie is drawn as its ring (project::Tie: centre, normal, radius)
// with two handles:
//   the centre (a dot): dragging moves the tie in the view plane, at the centre's own depth;
//   the rim (a dot on the ring, `rim` below): dragging sets the radius to the distance from
//     the centre of the cursor's point at the centre's depth (so the rim follows the cursor).
// Press near another tie's centre selects it; press on nothing deselects. Delete removes the
// selected tie; add_tie (the panel's button) appends one, selected. Every edit is one
// project::SetTies with the whole list (merge key "ties": a drag is one undo step once the app
// seals on release). The normal is not dragged: it is set in the panel (the way hair passes).
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/project/commands.h"
#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/screen.h"

namespace coif::tools {

struct TieToolOptions {
  double pick_radius_px = 8.0;
  int ring_segments = 48;  ///< points of the drawn ring
};

/// Unit vector in the tie's plane where the rim handle sits (perpendicular to the normal, as
/// close to world +x as the normal allows).
glm::dvec3 tie_rim_direction(const project::Tie& tie);

class TieTool {
 public:
  explicit TieTool(TieToolOptions options = {}) : options_(options) {}

  ToolResult handle(const InputEvent& e, const project::Document& doc, const ScreenProjection& projection);

  /// The ring of tie `index` as pixels (closed: the last point equals the first); empty when
  /// the tie is behind the camera or does not exist.
  std::vector<glm::dvec2> ring_px(const project::Document& doc, int index, const ScreenProjection& p) const;
  /// Centre and rim handle positions of the selected tie, pixels (nullopt when none).
  std::optional<std::pair<glm::dvec2, glm::dvec2>> handles_px(const project::Document& doc,
                                                               const ScreenProjection& p) const;

  /// The command that appends `tie` to the document's ties; selects it.
  project::Command add_tie(const project::Document& doc, const project::Tie& tie);

  int selected() const { return selected_; }
  void select(int index) { selected_ = index; }
  bool dragging() const { return drag_.has_value(); }

 private:
  enum class Part { Centre, Rim };
  struct Drag {
    Part part = Part::Centre;
    project::Tie start;
    glm::dvec2 press_px{0.0};
    double depth = 0.0;  ///< NDC depth of the centre at the press
  };
  TieToolOptions options_;
  int selected_ = -1;
  std::optional<Drag> drag_;
};

}  // namespace coif::tools
