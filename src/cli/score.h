#pragma once
// `coif score`: how faithfully built hair reproduces a reference photo, seen from the photo's
// aligned camera. Two numbers per view, both computed pixel for pixel over the photo:
//
//   angle error   mean unsigned difference, modulo pi (so in [0, 90] degrees), between the
//                 rendered strand direction (the renderer's orientation AOV, channel 0) and the
//                 photo's 2D orientation field (imaging::compute_orientation_field with the
//                 project's imaging parameters), over the pixels that are confident hair in the
//                 photo (field confidence >= ScoreParams::confidence AND inside the photo's hair
//                 region) and covered by rendered hair (AOV coverage >= ScoreParams::coverage).
//   IoU           intersection over union of the rendered hair's silhouette and the photo's
//                 hair region. The silhouette is where the AOV coverage is >=
//                 ScoreParams::silhouette_coverage, closed like the photo's region (below) so
//                 that the gaps between sparse strands count as hair, as they do in the photo:
//                 otherwise the IoU would measure strand density, not shape. The head is drawn,
//                 so hair behind it is occluded, but only hair counts (the AOV's coverage).
//
// The photo's hair region (photo_hair_region(), computed by imaging/hair_mask.h, the module the
// volume's photo hull uses too). A general photo does not say where its hair is, so it is
// estimated, and this is the weakest part of the score:
//   - a photo with a non-trivial alpha channel (some pixel below 1) is taken as a hair matte:
//     the region is alpha >= 0.5;
//   - otherwise hair is where the photo has an oriented fine texture: the field's confidence is
//     >= ScoreParams::confidence AND the local RMS of the luminance's high-pass (luminance minus
//     a Gaussian blur of texture_sigma px, RMS over a Gaussian of energy_sigma px) is >=
//     ScoreParams::texture. Confidence alone is not enough: the structure tensor is
//     contrast-invariant, so smoothly shaded skin and silhouette edges are "confident" too; the
//     texture energy rejects them (strands make many fine parallel edges, skin none). The mask
//     is then closed (fills the gaps between strands) and opened (drops thin edge lines and
//     isolated specks) with discs of close_radius / open_radius px (OpenCV morphology), and
//     parts much smaller than the largest are dropped. Shadows of strands on skin have the
//     same texture and may be counted as hair; on the bundled example (renders over a flat
//     backdrop) the region follows the hair's outline within a few pixels otherwise.
#include <cstdint>
#include <vector>

#include "coif/core/result.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"

namespace coif::cli {

struct ScoreParams {
  float confidence = 0.3f;   ///< photo field confidence for "confident hair", [0, 1]
  float coverage = 0.5f;     ///< rendered hair coverage for "covered by hair", (0, 1]
  /// Rendered coverage that starts the silhouette (before the close), (0, 1]. Low, because
  /// the photo's region counts translucent hair too (a fringe over the face still has texture).
  float silhouette_coverage = 0.1f;
  float texture = 0.006f;    ///< high-pass RMS (gray levels in [0, 1]) for "hair texture"
  float texture_sigma = 1.5f;  ///< px, the blur the high-pass subtracts
  /// px, the window of the RMS: small, so that one strong edge (a shoulder against the
  /// backdrop) makes a band thin enough for the open to remove.
  float energy_sigma = 2.0f;
  int close_radius = 4;      ///< px, morphological close of the hair mask (0: none)
  int open_radius = 7;       ///< px, morphological open after it (0: none)
  /// Connected parts of the mask smaller than this fraction of the largest are dropped
  /// (leftover edge fragments and specks; hair is one or a few large parts).
  float min_part_fraction = 0.05f;
};

/// The photo's hair region: width*height bytes, row-major, 1 inside and 0 outside (see the
/// header comment for the definition). `field` is the photo's orientation field (same size).
/// BadInput when the sizes differ.
Result<std::vector<std::uint8_t>> photo_hair_region(const imaging::Image& photo,
                                                    const imaging::OrientationField& field,
                                                    const ScoreParams& params = {});

struct ViewScore {
  double angle_error_deg = 0;      ///< mean over `compared` pixels; NaN when compared == 0
  double iou = 0;                  ///< in [0, 1]; 0 when both regions are empty
  std::int64_t compared = 0;       ///< pixels in the angle mean
  std::int64_t photo_hair = 0;     ///< pixels of the photo's hair region
  std::int64_t rendered_hair = 0;  ///< pixels of the rendered silhouette
  std::int64_t intersection = 0;   ///< pixels in both
};

/// The rendered hair's silhouette: width*height bytes, 1 inside (see the header comment).
/// `aov` is width*height*2 (angle, coverage); BadInput when its size is not that.
Result<std::vector<std::uint8_t>> rendered_silhouette(const std::vector<float>& aov, int width,
                                                      int height, const ScoreParams& params = {});

/// Scores one view. `region` is photo_hair_region()'s mask, `silhouette` rendered_silhouette()'s,
/// `aov` the renderer's orientation AOV at the photo's size (width*height*2: angle in [0, pi),
/// coverage in [0, 1]); angles are compared where aov coverage >= params.coverage.
/// BadInput when the sizes disagree.
Result<ViewScore> score_view(const imaging::OrientationField& field,
                             const std::vector<std::uint8_t>& region,
                             const std::vector<std::uint8_t>& silhouette,
                             const std::vector<float>& aov, const ScoreParams& params = {});

}  // namespace coif::cli
