#pragma once
// View alignment (paper Sec. 3, "Image alignment"): the 2D similarity from a photo's pixels to
// the head's orthographic view of its side (view_frame.h), in the convention of
// project::Alignment:  [u, v] = scale * R(rotation) * [x, -y] + translation.
//
// It is either given as numbers in the project, or fitted to 2-4 landmark pairs (photo pixel,
// head-view cm) by the closed-form least-squares similarity (Umeyama 1991, in 2D): with the
// flipped photo points q_i = (x_i, -y_i) and head points h_i, centred on their means,
//   a = sum q'.h',  b = sum q' x h' (the z of the 2D cross product),
//   rotation = atan2(b, a),  scale = sqrt(a^2 + b^2) / sum |q'|^2,  t = mean h - s R mean q.
// This minimises sum |s R q_i + t - h_i|^2 over proper similarities (no mirror image): two
// pairs are fitted exactly, three or four in the least-squares sense.
#include <span>

#include "coif/core/result.h"
#include "coif/project/document.h"

namespace coif::sketch {

struct AlignmentFit {
  project::Alignment alignment;  ///< scale, rotation (degrees, (-180, 180]), translation; no landmarks
  double rms_cm = 0.0;           ///< root-mean-square landmark residual, head-view cm
  double max_cm = 0.0;           ///< largest landmark residual, cm
};

/// Fits the similarity to landmark pairs. BadInput (naming `field`, e.g.
/// "views[0].alignment.landmarks") for fewer than 2 pairs, non-finite numbers, photo points that
/// all coincide (no scale or rotation can be read from them) or head points that all coincide
/// (the scale would be 0).
Result<AlignmentFit> fit_similarity(std::span<const project::Landmark> landmarks,
                                    std::string_view field = "alignment.landmarks");

/// The alignment a view uses: fitted to its landmarks when it has any (they win over the
/// numbers, which the GUI writes back after a fit), otherwise its scale/rotation/translation.
/// `field` names the alignment in messages, e.g. "views[2].alignment".
Result<AlignmentFit> resolve_alignment(const project::Alignment& a,
                                       std::string_view field = "alignment");

/// The linear part of photo_to_head applied to a photo-pixel direction (no translation): how a
/// tangent in pixels maps to head-view cm.
glm::dvec2 photo_to_head_direction(const project::Alignment& a, glm::dvec2 photo_dir);

}  // namespace coif::sketch
