#pragma once
// Scalp and skin constraints (paper section 4, constraints (1) and (2)). The cells they apply to
// are the first layer of non-body cells around the body: every cell 6-adjacent to a Body cell.
// For each, the nearest body surface point decides:
//  - on the scalp: the scalp's downhill tangent t (gravity projected onto its tangent plane)
//    with the outward normal n only as a small lift, normalize(t + lift * n) (ScalpFlowOptions).
//    The paper constrains scalp cells to n itself; with few guide surfaces that made hair leave
//    the crown and the back along the normal and stand out from the head (then run level in
//    layers where the photo hull stopped it). Hair lies on the scalp and falls, rising only
//    enough to lie over the hair rooted below it. Two kinds of scalp cells are left free
//    instead: near guide-surface cells (the solve carries the surfaces' flow down to the
//    scalp, so drawn strokes, not gravity, decide the flow under them), and at the top of the
//    head where downhill is undefined (a downhill rule there is a star-shaped whorl around the
//    highest point; the surfaces, photos and the downhill rim fill it);
//  - on the face, neck or torso ("skin"): gravity projected onto the skin's tangent plane,
//    t = (g - (g.n) n) / |g - (g.n) n|: hair lying on skin runs downhill along it.
// The paper writes t = g x n instead, which is level: it lays hair horizontally across the
// shoulders and around the neck (the smudge of flat strands on the chest Coif used to grow).
// Hair resting on skin is pulled down the slope by gravity and held only by friction, so the
// downhill tangent is the direction real hair takes there, and it has a consistent sign (always
// down), so neighbouring constraints never cancel in the field solve as g x n's did on either
// side of the body.
// Where g is (nearly) parallel to n (the flat top of the shoulders, the underside of the chin)
// the projection vanishes: see SkinFallback.
// Then, in front of the face, the face clearance rule (face_clearance.h) overrides the skin rule
// so hair parts around the face instead of lying on it.
// Cells that are already Surface keep their flow (surfaces win); deleted and carved cells are
// given a constraint too, which takes effect only if a Reset or Undo brings them back.
#include <cstdint>

#include <glm/vec3.hpp>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/volume/face_clearance.h"
#include "coif/volume/volume.h"

namespace coif::volume {

enum class SkinFallback : std::uint8_t {
  /// Leave the cell free: the smoothness solve fills it from its neighbours, whose downhill
  /// directions lead off the flat top in front and behind (default).
  Free,
  /// Horizontal, away from the vertical body axis through BodyConstraintOptions::axis_point
  /// (on a flat top n is vertical, so this is tangent): hair slides outward off the top.
  Outward,
};

/// How scalp cells are constrained (see above).
struct ScalpFlowOptions {
  /// The lift off the scalp: direction = normalize(t + lift * n), so hair rises atan(lift) from
  /// the tangent plane (0.6: 31 degrees, enough for hair to lie over the hair rooted below it).
  /// >= 0 and finite. Chosen on the fidelity suite (chin bob, short crop, long layered; lifts
  /// 0.1, 0.3, 0.6, 1.0): 0.6 kept the 3D direction error of 0.3 and recovered most of the
  /// short crop's silhouette; 1.0 puffed the bob up.
  double lift = 0.6;
  /// Scalp cells whose normal is within this many degrees of straight up (against gravity) are
  /// left free: downhill is undefined or nearly so there. [0, 90).
  double top_degrees = 25.0;
  /// Scalp cells within this many cells (on each axis) of a Surface cell are left free, so the
  /// solve carries the surfaces' flow to the scalp. 0 = none. [0, 16].
  int surface_reach = 2;
  /// The paper's rule instead: every scalp cell constrained to the bare normal (baselines).
  bool paper_normal = false;
  bool operator==(const ScalpFlowOptions&) const = default;
};

struct BodyConstraintOptions {
  glm::dvec3 gravity{0.0, -1.0, 0.0};   ///< direction of gravity (length ignored)
  ScalpFlowOptions scalp{};
  /// The projection counts as undefined when |g - (g.n) n| = sin(angle(g, n)) is below
  /// sin(parallel_degrees) (unit g, n).
  double parallel_degrees = 5.0;
  SkinFallback fallback = SkinFallback::Free;
  /// A point on the body's vertical axis (cm), for SkinFallback::Outward.
  glm::dvec3 axis_point{0.0};
  /// Hair parts around the face (face_clearance.h); enabled by default.
  FaceClearanceOptions face{};
};

struct BodyConstraintStats {
  std::int64_t scalp = 0, skin = 0, fallback = 0;   ///< cells set (fallback: by the fallback rule
                                                    ///< or left free by it)
  /// Scalp-layer cells left free (ScalpFlowOptions): at the top of the head, near surfaces.
  std::int64_t scalp_top = 0, scalp_near_surface = 0;
  std::int64_t face = 0;   ///< cells set by the face clearance rule (counted as skin cells too
                           ///< when they are in the first layer)
};

/// The skin direction for normal n and gravity g (neither need be unit): the downhill tangent,
/// or, within parallel_degrees of (anti)parallel, the fallback's direction at `p` (a zero
/// vector for SkinFallback::Free).
glm::dvec3 skin_direction(const glm::dvec3& n, const BodyConstraintOptions& options,
                          bool* r_fallback = nullptr, const glm::dvec3& p = glm::dvec3(0.0));

/// The scalp direction for normal n (need not be unit) by options.scalp: normalize(t + lift n)
/// with t the downhill tangent, or a zero vector at the top of the head (leave the cell free);
/// the bare unit normal under paper_normal.
glm::dvec3 scalp_direction(const glm::dvec3& n, const BodyConstraintOptions& options);

/// Sets CellKind::Scalp / CellKind::Skin and the directions of the cells around the body, then
/// applies the face clearance rule (options.face). Refuses a zero or non-finite gravity, a
/// parallel_degrees outside [0, 90), bad scalp options and bad face clearance options.
Result<BodyConstraintStats> apply_body_constraints(Volume& volume, const BodyQuery& body,
                                                   const BodyConstraintOptions& options = {},
                                                   Progress& progress = null_progress());

}  // namespace coif::volume
