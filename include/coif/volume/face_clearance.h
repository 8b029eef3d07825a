#pragma once
// The face stays clear: cells in front of the face are constrained to turn hair down and aside,
// away from the face's mid line, so by default hair parts around the face like a curtain instead
// of falling over it as a veil (which the skin rule alone does: its downhill tangent runs hair
// down the forehead, the eyes and the nose).
//
// A cell is in front of the face when its nearest body point is on the Face part, that point's
// outward normal looks forward (n.z >= min_forward, not the ears or the sides of the head) and
// not down (n.y >= -0.5, not under the chin), and the cell centre lies within `reach` cm of it.
// Its direction is gravity turned by part_degrees toward the side of the mid line (x =
// midline_x) the cell is on: cos(a) g + sin(a) sign(x - midline_x) x_hat (pure gravity exactly
// on the mid line). Surfaces win: cells within surface_margin cells of a Surface cell are left
// alone, so bangs drawn by strokes still cover the forehead with their own flow around them.
//
// Applied by apply_body_constraints (constraints.h) after the scalp and skin layer, and only to
// cells it may constrain (not Body, not Surface, not Scalp).
#include <cstdint>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/volume/volume.h"

namespace coif::volume {

struct FaceClearanceOptions {
  bool enabled = true;
  double reach = 3.0;            ///< cm in front of the face, >= 0
  double part_degrees = 55.0;    ///< from gravity toward the side, [0, 90]
  double min_forward = 0.3;      ///< least z of the face normal, [-1, 1]
  double midline_x = 0.0;        ///< the face's mid line, cm
  int surface_margin = 2;        ///< cells kept free of the rule around Surface cells, 0..8
};

/// BadInput naming the option and its range.
Status check_face_clearance(const FaceClearanceOptions& options);

/// The rule's direction at p for gravity g (unit result).
glm::dvec3 face_clearance_direction(const glm::dvec3& p, const glm::dvec3& gravity,
                                    const FaceClearanceOptions& options);

/// Constrains the cells in front of the face (kind Skin, direction as above); returns how many.
/// Does nothing (0) when disabled. `gravity` must be finite and non-zero.
std::int64_t apply_face_clearance(Volume& volume, const BodyQuery& body,
                                  const glm::dvec3& gravity, const FaceClearanceOptions& options);

}  // namespace coif::volume
