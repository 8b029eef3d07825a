#pragma once
// Where a rebuilt groom loses fidelity (issue #12, `coif fidelity --diagnose`): the suite's
// scores say how far the rebuilt hair is from the truth; this says which stage of the pipeline
// lost it, by scoring each stage's own output against the same truth:
//   (a) masks:  each view's hair mask (what the volume stage carves with) against the truth's
//               closed silhouette, IoU, precision and recall;
//   (b) hull:   the cells the volume keeps for hair (not body, not carved or deleted) against the
//               cells the truth occupies, in 3D, and projected into each view against the truth's
//               silhouette: the best silhouette any growth inside this hull could reach;
//   (c) growth: the share of hull cells the rebuilt strands reach, the truth cells they reach,
//               and the strands' count and length distribution against the truth's;
//   (d) field:  the solved field sampled at the centres of the truth's cells against the truth's
//               line direction, over all truth cells in the hull and over the cells both occupy
//               (against the rebuilt strands' own error there: field error versus growth error).
// Read-only: nothing here feeds back into the pipeline.
#include <array>
#include <cstdint>

#include "coif/core/result.h"
#include "coif/fidelity/metrics.h"
#include "coif/fidelity/photos.h"
#include "coif/growth/strands.h"
#include "coif/render/hair_renderer.h"

namespace coif::pipeline {
class Pipeline;
}

namespace coif::fidelity {

struct MaskDiagnosis {
  double mask_iou = 0;        ///< view's hull mask against the truth's closed silhouette
  double mask_precision = 0;  ///< |M ∩ T| / |M|
  double mask_recall = 0;     ///< |M ∩ T| / |T|
  double hull_iou = 0;        ///< the hull's cells projected into the view against T
  double hull_precision = 0;
  double hull_recall = 0;
  bool has_mask = false;      ///< the view carved (a usable mask)
};

/// Distribution of strand lengths, cm.
struct LengthStats {
  std::int64_t strands = 0;
  double p10 = 0, median = 0, p90 = 0;
};

struct Diagnosis {
  std::array<MaskDiagnosis, 3> views{};  ///< kSuiteSides order
  // (b) hull, in the volume's cells (a truth cell is the volume cell containing its centre)
  std::int64_t hull_cells = 0;         ///< cells kept for hair
  std::int64_t truth_cells = 0;        ///< volume cells the truth occupies
  std::int64_t truth_in_hull = 0;      ///< of those, kept for hair
  std::int64_t truth_carved = 0;       ///< of those, carved by the photo hull or deleted
  std::int64_t truth_body = 0;         ///< of those, body cells (hair within a cell of the skin)
  std::int64_t truth_outside_box = 0;  ///< truth cells outside the volume's box
  double hull_iou = 0;                 ///< hull cells against truth cells
  // (c) growth
  std::int64_t rebuilt_cells = 0;      ///< volume cells the rebuilt strands occupy
  double hull_reached = 0;             ///< share of hull cells the rebuilt strands occupy
  double truth_reached = 0;            ///< share of truth cells the rebuilt strands occupy
  double rebuilt_in_truth = 0;         ///< share of rebuilt cells the truth occupies
  LengthStats truth_lengths, rebuilt_lengths;
  // (d) field, degrees (sign-free)
  double field_error_truth_deg = 0;    ///< field at truth cells in the hull vs the truth
  double field_error_both_deg = 0;     ///< the same over cells both occupy
  double strands_error_both_deg = 0;   ///< rebuilt strands vs truth over the same cells
  double field_error_missed_deg = 0;   ///< field at truth cells in the hull the rebuilt misses
};

/// Scores the stages of `pipe` (updated, its strands `rebuilt`) against the truth. `truth_photos`
/// hold the truth's orientation AOVs (their coverage is the silhouette), from the suite's
/// cameras of `framing`; `params` is the suite's silhouette rule.
Result<Diagnosis> diagnose(const Strands& truth, const Strands& rebuilt,
                           const pipeline::Pipeline& pipe,
                           const std::array<render::Image, 3>& truth_photos,
                           const PhotoFraming& framing, const ViewCompareParams& params = {});

LengthStats length_stats(const Strands& strands);

}  // namespace coif::fidelity
