#pragma once
// Extend tool: lengthens the selected strands by `length` cm from their tips, following the 3D
// orientation field where the tip is inside the field's box (the field's vector is flipped
// when it points back against the strand, since a strand never folds onto itself in one step)
// and the tip tangent elsewhere or when no field is given. New points are spaced like the
// strand's own points (its mean segment length, capped by `max_step`), `length` cm in all
// (more where a point had to be moved out of the head). A new point that would fall inside the head is moved to the closest
// surface point plus kSurfaceOffset along the outward normal, and the direction of travel is
// turned to follow the surface (its normal component removed), so the strand slides over the
// skin. Radius and colour are re-tapered over the longer strand (strand_ops.h, retaper).
#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/context.h"
#include "coif/styling/selection.h"

namespace coif::styling {

struct ExtendParams {
  double length = 2.0;       ///< cm added to every selected strand, > 0
  bool follow_field = true;  ///< use ctx.field where available (else the tip tangent)
  double max_step = 0.5;     ///< cm, > 0: longest new segment
};

Status check(const ExtendParams& params);

/// Extends the selected strands in place (ctx.head and ctx.field optional).
Status extend(Strands& strands, const Mask& mask, const ExtendParams& params,
              const ToolContext& ctx);

}  // namespace coif::styling
