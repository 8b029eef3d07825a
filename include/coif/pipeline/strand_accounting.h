#pragma once
// Where the strands of a build went (issue #18 item 5: no silent drops): from the strand count
// asked for to the strands exported, each loss with its reason, read off the stage reports
// (pipeline.h: growth "follicles", "strands", "dropped", "bald", "stopped_*"; styling "strands").
// `coif build` prints describe_strands() as its summary line and the app shows it in its status.
#include <cstdint>
#include <span>
#include <string>

#include "coif/pipeline/pipeline.h"

namespace coif::pipeline {

struct StrandAccounting {
  std::int64_t asked = 0;        ///< the strand count asked for (parameters or --strands)
  std::int64_t follicles = 0;    ///< roots placed on the scalp (the density map keeps fewer)
  std::int64_t dropped_root = 0; ///< roots that gave no strand: inside the body, outside the
                                 ///< volume, or blocked at the first step
  std::int64_t bald = 0;         ///< roots where the length map is 0
  std::int64_t grown = 0;        ///< strands out of the growth stage
  std::int64_t at_length = 0;    ///< of them, ended at their length
  std::int64_t at_edge = 0;      ///< ended where they would have left the volume
  std::int64_t at_wall = 0;      ///< stuck at a wall (pruned or outside the photo hull)
  std::int64_t at_body = 0;      ///< stuck against the head or body
  std::int64_t styled = 0;       ///< strands after the styling steps (what is exported)
  std::int64_t removed_by_styling() const { return grown > styled ? grown - styled : 0; }
};

/// From the growth and styling reports of a pipeline's last run. `asked`: the strand count the
/// growth stage was asked for.
StrandAccounting account_strands(std::span<const StageReport> reports, std::int64_t asked);

/// One line, e.g. "7607 of 8000 strands: 350 roots dropped (inside the body, outside the volume
/// or blocked at the first step), 43 removed by styling; grown strands ended at their length
/// 5102, at the volume's edge 2011 (they would have left it), stuck at a wall 310, stuck on the
/// body 227". Losses that are zero are left out.
std::string describe_strands(const StrandAccounting& a);

}  // namespace coif::pipeline
