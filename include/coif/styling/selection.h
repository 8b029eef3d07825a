#pragma once
// Which strands a styling tool acts on (paper Sec. 5, "select a cluster of hair fibres in a
// specific view"). A selection is described by a SelectionSpec (plain data, stored with the
// styling step that uses it and replayed with it) and evaluated to a Mask over the strands.
//
// Screen space: a point p (cm, world) projects by clip = view_projection * (p, 1); points with
// clip.w <= 0 (behind the camera) never select. NDC = clip.xyz / clip.w, and pixels are
//   x_px = (ndc.x * 0.5 + 0.5) * viewport.x,  y_px = (0.5 - ndc.y * 0.5) * viewport.y,
// i.e. the origin is the viewport's top-left corner and y grows downwards (mouse coordinates).
// The matrix is OpenGL-style (column vectors, glm conventions); depth is not tested, so a lasso
// selects every strand under it, front and back.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/project/document.h"

namespace coif::head {
class HeadModel;
}

namespace coif::styling {

/// One flag per strand, 1 = selected. Size: strands.strand_count().
using Mask = std::vector<std::uint8_t>;

enum class SelectKind {
  All,           ///< every strand
  None,          ///< no strand
  Strands,       ///< the listed strand indices
  Box,           ///< 3D axis-aligned box [box_min, box_max], cm
  Sphere,        ///< 3D ball (center, radius), cm: the 3D brush
  ScreenRect,    ///< pixel rectangle [rect_min, rect_max] of a view
  ScreenLasso,   ///< pixel polygon (>= 3 vertices, even-odd rule) of a view
  ScreenCircle,  ///< pixel circle (circle_center, circle_radius) of a view: the 2D brush
  UvRect,        ///< scalp uv rectangle [rect_min, rect_max] (needs the head)
  UvCircle,      ///< scalp uv disc (circle_center, circle_radius) (needs the head)
};

/// Which points of a strand are tested against the region (not used by the uv kinds, which
/// always test the root's scalp uv, nor by Strands/All/None).
enum class PointTest {
  Root,      ///< the strand's root only
  AnyPoint,  ///< any point of the strand
};

struct SelectionSpec {
  SelectKind kind = SelectKind::All;
  PointTest test = PointTest::Root;
  bool invert = false;  ///< select the complement of the region

  std::vector<int> strands;        ///< Strands: indices, each in [0, strand_count)
  glm::dvec3 box_min{0.0};         ///< Box, cm
  glm::dvec3 box_max{0.0};         ///< Box, cm (>= box_min per axis)
  glm::dvec3 center{0.0};          ///< Sphere, cm
  double radius = 0.0;             ///< Sphere, cm, > 0

  glm::dmat4 view_projection{1.0};  ///< Screen*: world -> clip
  glm::dvec2 viewport{1.0};         ///< Screen*: viewport size in pixels, > 0
  std::vector<glm::dvec2> polygon;  ///< ScreenLasso: pixels
  glm::dvec2 rect_min{0.0};         ///< ScreenRect (pixels) / UvRect (uv)
  glm::dvec2 rect_max{0.0};         ///< ScreenRect (pixels) / UvRect (uv), >= rect_min
  glm::dvec2 circle_center{0.0};    ///< ScreenCircle (pixels) / UvCircle (uv)
  double circle_radius = 0.0;       ///< ScreenCircle (pixels) / UvCircle (uv), > 0

  bool operator==(const SelectionSpec&) const = default;
};

/// The selection a project step stores, every kind (project/document.h, struct Selection):
/// the matrix is copied from its column-major array, a project "rect" [x0, y0, x1, y1] becomes
/// rect_min/rect_max, and "test" falls back to the kind's default (box and sphere: any point;
/// screen kinds: the root). Values are not checked here: select() and project::validate do.
SelectionSpec from_project(const project::Selection& sel);

/// Pixel coordinates of p under the spec's view (see the header comment); false when p is
/// behind the camera.
bool project_to_pixels(const glm::dmat4& view_projection, const glm::dvec2& viewport,
                       const glm::dvec3& p, glm::dvec2& r_px);

/// Even-odd point-in-polygon test (polygon vertices in order, closed implicitly).
bool inside_polygon(const std::vector<glm::dvec2>& polygon, const glm::dvec2& q);

/// Evaluates the spec over the strands. `head` is needed by the uv kinds only (roots whose
/// direction from the scalp centre lies beyond the hairline have no uv and are not selected by
/// them). Errors name the field (`selection.radius: ...`), prefixed by `path`.
Result<Mask> select(const Strands& strands, const SelectionSpec& spec,
                    const head::HeadModel* head = nullptr, const std::string& path = "selection");

Mask select_all(const Strands& strands);
Mask select_none(const Strands& strands);
void invert(Mask& mask);
std::size_t count_selected(const Mask& mask);

/// Checks that a mask fits the strands (tools call it first): "mask has N flags for M strands".
Status check_mask(const Strands& strands, const Mask& mask, const std::string& tool);

}  // namespace coif::styling
