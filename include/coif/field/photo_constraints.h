#pragma once
// The photos' soft constraints on the orientation field (issue 13, item 1): each aligned photo
// sees the outer layer of the hair, and its 2D orientation field says which way the strands run
// there. For a grid of sample pixels about one cell apart, in the view's hair mask and with
// confident orientation, the pixel's view ray (orthographic, along the view axis) is walked from
// the camera through the volume; the first cell that is not a wall (carved by the photo hull or
// deleted) is the cell the photo sees:
//   - a free cell gets a target line: the direction in the hair's tangent plane there (normal
//     from the wall and out-of-box cells around it, i.e. toward the empty space the photo looks
//     through) whose projection onto the photo is the photo's 2D orientation, with its depth
//     slope capped (at the silhouette the tangent plane contains the view axis and the photo
//     says little about depth);
//   - a constrained cell (stroke surface, scalp, skin) or a body cell ends the ray with no
//     target: hard data wins, and a ray that meets the body first saw skin or hair lying on it.
// Lines are combined sign-free, as structure tensors: per view the mean of w t t^T over its
// samples in the cell (w = confidence * the view's photo weight), summed over the views; the
// target is the principal eigenvector, its weight the eigenvalue (views that disagree weaken
// it). The sign, free in the photo, comes from `prior` (the stroke-and-scalp solution), or
// gravity where there is none, where the line is clearly not perpendicular to it (|cos| >= 0.5),
// and elsewhere (the crown, where the lines are level and the scalp's field radial) is carried
// across the layer from neighbour to neighbour, since hair turns smoothly over the head.
// Needs no image library: the pipeline hands in each view's camera, mask and field as arrays.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/field/field_solve.h"
#include "coif/field/orientation_field.h"
#include "coif/volume/volume.h"

namespace coif::field {

/// One photo as the constraints read it. `angle`, `confidence` and `mask` are width * height,
/// row-major, the photo's own pixels (imaging::OrientationField's convention: angle in [0, pi)
/// from +x toward +y, rows going down).
struct PhotoView {
  /// Photo pixel (continuous: pixel (x, y) covers [x, x + 1) x [y, y + 1)) of a world point p,
  /// cm:  x = dot(to_x, p) + offset.x,  y = dot(to_y, p) + offset.y  (as volume::HullView).
  glm::dvec3 to_x{1.0, 0.0, 0.0};
  glm::dvec3 to_y{0.0, -1.0, 0.0};
  glm::dvec2 offset{0.0};
  /// Unit world direction toward the camera (sketch::ViewFrame::toward).
  glm::dvec3 toward{0.0, 0.0, 1.0};
  int width = 0;
  int height = 0;
  std::span<const float> angle;
  std::span<const float> confidence;
  std::span<const std::uint8_t> mask;   ///< nonzero on hair
  double weight = 1.0;                  ///< the view's photo weight (> 0; 0 views are skipped)
  std::string name;                     ///< for messages, e.g. "views[0] (front.png)"
};

struct PhotoConstraintOptions {
  double min_confidence = 0.3;  ///< pixels below it say nothing
  double sample_step = 1.0;     ///< sample pixel spacing, in cells (projected)
  /// Largest |depth component| / |in-plane component| of a target (2: at most 63 degrees out of
  /// the photo's plane).
  double max_depth_slope = 2.0;
};

struct PhotoConstraintStats {
  std::int64_t samples = 0;     ///< sample pixels in hair with confident orientation
  std::int64_t hits = 0;        ///< of those, rays that reached a free cell
  std::int64_t cells = 0;       ///< cells with a target
  std::int64_t shared = 0;      ///< cells seen by two or more views
  std::vector<std::int64_t> per_view_cells;   ///< cells each view constrains
};

/// Checks a view's arrays and numbers; the message names the view.
Status validate(const PhotoView& view);

/// The targets of `views` on `volume` (see the header comment). `prior` (may be null) is a
/// field on the same grid giving each cell's sign.
Result<SoftTargets> photo_constraints(const volume::Volume& volume,
                                      std::span<const PhotoView> views,
                                      const OrientationField* prior,
                                      const PhotoConstraintOptions& options = {},
                                      PhotoConstraintStats* r_stats = nullptr);

}  // namespace coif::field
