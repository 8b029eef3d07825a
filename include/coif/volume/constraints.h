#pragma once
// Scalp and skin constraints (paper section 4, constraints (1) and (2)). The cells they apply to
// are the first layer of non-body cells around the body: every cell 6-adjacent to a Body cell.
// For each, the nearest body surface point decides:
//  - on the scalp: the scalp's outward normal n (hair leaves the scalp along it);
//  - on the face, neck or torso ("skin"): t = g x n / |g x n|, tangent to the skin and level
//    (perpendicular to gravity g), as the paper writes it.
// Where g is (nearly) parallel to n, e.g. the top of the shoulders, g x n is undefined: see
// SkinFallback. Cells that are already Surface keep their flow (surfaces win); deleted cells are
// given a constraint too, which takes effect only if a Reset or Undo brings them back.
#include <cstdint>

#include <glm/vec3.hpp>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/volume/volume.h"

namespace coif::volume {

enum class SkinFallback : std::uint8_t {
  /// Leave the cell free: the smoothness solve fills it from its neighbours (default).
  Free,
  /// Use e x n, where e is the world axis least aligned with n: level and tangent, but an
  /// arbitrary in-plane choice.
  WorldAxis,
};

struct BodyConstraintOptions {
  glm::dvec3 gravity{0.0, -1.0, 0.0};   ///< direction of gravity (length ignored)
  /// g x n counts as undefined when |g x n| < sin(parallel_degrees) (unit g, n).
  double parallel_degrees = 5.0;
  SkinFallback fallback = SkinFallback::Free;
};

struct BodyConstraintStats {
  std::int64_t scalp = 0, skin = 0, fallback = 0;   ///< cells set (fallback: by the fallback rule
                                                    ///< or left free by it)
};

/// The skin direction for normal n and gravity g (both need not be unit), or a zero vector when
/// they are within parallel_degrees and the fallback is Free.
glm::dvec3 skin_direction(const glm::dvec3& n, const BodyConstraintOptions& options,
                          bool* r_fallback = nullptr);

/// Sets CellKind::Scalp / CellKind::Skin and the directions of the cells around the body.
/// Refuses a zero or non-finite gravity and a parallel_degrees outside [0, 90).
Result<BodyConstraintStats> apply_body_constraints(Volume& volume, const BodyQuery& body,
                                                   const BodyConstraintOptions& options = {},
                                                   Progress& progress = null_progress());

}  // namespace coif::volume
