#pragma once
// Ties (hair bands, issue #18), growth's part: every strand of a tie's region is drawn through
// the tie's ring and grows on from it along the field, so the hair is gathered at the tie and
// beyond it follows its own surfaces (a ponytail's, a bun's).
//
// For a tied strand with root r and grown length L:
//   1. its place in the ring: the root's angle about the tie's axis, at a radius of
//      gather * radius * sqrt(u) (u uniform per strand from the seed: the strands fill the
//      ring's disc evenly and keep their side, so they do not cross in the band);
//   2. the path to it: combed tight over the head, as tied hair is: the chord from r to a point
//      `approach` cm before the ring along its axis, then along the axis into the ring,
//      sampled every `step` cm; each point within `offset` of the body (or inside it) is put
//      `offset` above its closest body point, then the path is relaxed (three Laplacian passes,
//      ends fixed, pushed out again after each), so it hugs the scalp without kinks;
//   3. beyond the ring: the growth rule (StrandGrower) from the ring point for what is left of
//      L, along the field (which the ring's cells hold along the normal, volume/tie_constraint.h).
// A strand shorter than its path to the tie lies along that path and ends on the way (a short
// layer combed back with the rest); one whose continuation cannot grow (the ring in a wall, against the body) ends
// at the tie. Each strand is claimed by the first tie whose region holds it.
#include <cstdint>
#include <span>
#include <vector>

#include "coif/core/result.h"
#include "coif/growth/grow.h"
#include "coif/growth/strands.h"
#include "coif/volume/tie_constraint.h"

namespace coif::growth {

struct TieRoutingOptions {
  double gather = 0.85;    ///< fraction of the radius the strands fill, (0, 1]
  double approach = 2.0;   ///< cm the path runs along the axis into the ring, >= 0
  double offset = 0.3;     ///< cm above the skin the combed path lies, > 0
  double step = 0.3;       ///< cm between the path's samples, > 0
  std::uint64_t seed = 1;  ///< the strands' places in the ring
};

struct TieRoutingStats {
  std::int64_t routed = 0;     ///< strands drawn through a tie and grown on beyond it
  std::int64_t ended = 0;      ///< drawn through a tie, could not grow on (end at the tie)
  std::int64_t too_short = 0;  ///< in a tie's region but shorter than the path to it (they
                               ///< lie along the path and end on the way)
};

/// Routes the strands of `strands` (as grown, roots first) through `ties`; `members[k]` says
/// which strands tie k holds (#strands flags each). `grower` continues them beyond the ring
/// (its options' points_per_strand and radii give the output). BadInput for bad options;
/// Internal when a member list has the wrong size.
Result<TieRoutingStats> route_through_ties(Strands& strands, const head::HeadModel& head,
                                           const StrandGrower& grower,
                                           std::span<const volume::TieRing> ties,
                                           std::span<const std::vector<std::uint8_t>> members,
                                           const TieRoutingOptions& options = {});

}  // namespace coif::growth
