#pragma once
// The visual hull of the reference photos (issue 12, item 4): a cell is carved (CellMark
// kCarved, a wall for the field and for growth) when its centre projects, through a view's
// aligned orthographic camera, outside that view's hair region dilated by a margin, in ANY view
// that has a usable region. Carving is a mark, like deletion, so the artist's pruning edits are
// replayed on top of it and never bring carved cells back.
//
// Rules that keep the carve safe:
//   - a cell whose centre projects outside a view's photo is judged by the photo's nearest
//     border pixel: where the hair reaches the frame it may go on past it (long hair cut by the
//     frame keeps its lengths), where the border is background nothing crosses it;
//   - guide-surface cells (CellKind::Surface, from the artist's strokes) are never carved: the
//     strokes are the strongest evidence of where hair is;
//   - body cells are already removed and are left alone;
//   - a view judges only what it can see: a cell behind the head or body at a pixel the photo
//     shows as skin (HullView::head_depth) is hidden from that view, which leaves it to the
//     others (a ponytail behind the head is on no front photo's hair region, but it is there);
//   - a carve that would leave no hair cell (every cell that is not body, surface or already
//     deleted carved) is not applied, and says so (HullResult::applied false), so a bad mask or
//     a wrong alignment cannot empty the volume.
// The volume stage of the pipeline builds the views (masks, their distance maps and cameras)
// and caches them per photo; this file only projects and marks, so it needs no image library.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/volume/volume.h"

namespace coif::volume {

/// One view of the hull: an affine world -> map-pixel projection and, per map pixel, the
/// distance to the nearest hair pixel of the view's mask.
struct HullView {
  /// Map pixel (continuous: pixel (x, y) covers [x, x + 1) x [y, y + 1)) of a world point p, cm:
  ///   x = dot(to_x, p) + offset.x,  y = dot(to_y, p) + offset.y.
  glm::dvec3 to_x{1.0, 0.0, 0.0};
  glm::dvec3 to_y{0.0, -1.0, 0.0};
  glm::dvec2 offset{0.0};
  int width = 0;                    ///< map pixels
  int height = 0;
  double cm_per_pixel = 1.0;        ///< head-view cm per map pixel (> 0)
  std::vector<float> distance_px;   ///< width * height: map pixels to the nearest hair, 0 on hair
  std::string name;                 ///< for messages, e.g. "views[0] (front.png)"
  /// Depth toward the camera of a world point p, cm: dot(to_depth, p) (larger is nearer).
  glm::dvec3 to_depth{0.0, 0.0, 1.0};
  /// Empty, or width * height: the depth (as to_depth measures it) of the nearest head or body
  /// surface the map pixel shows, -infinity where it shows none. A view says nothing about
  /// what its camera cannot see: a cell behind the body at a pixel where the photo shows skin
  /// is hidden from it (hair behind the head or the shoulders), so that view does not carve it.
  std::vector<float> head_depth;
};

struct HullResult {
  bool applied = false;          ///< false when the carve would have left no hair cell
  std::int64_t carved = 0;       ///< cells marked kCarved (0 when not applied)
  std::int64_t candidates = 0;   ///< cells that could be carved (not body, surface or deleted)
  std::int64_t spared_surface = 0;  ///< surface cells outside the hull, kept
  /// Cells each view alone would carve (same order as the views), for diagnostics.
  std::vector<std::int64_t> per_view;
};

/// Marks every cell outside the hull kCarved (see the header comment). `margin_cm` dilates the
/// hair regions (a cell is kept when some hair pixel lies within margin_cm of its projected
/// centre, in head-view cm); a cell or two keeps the cells the hair's outline cuts. Clears any
/// kCarved mark first, so it can be re-run on the same volume.
HullResult carve_photo_hull(Volume& volume, std::span<const HullView> views, double margin_cm);

/// Removes every kCarved mark.
void clear_carve(Volume& volume);

}  // namespace coif::volume
