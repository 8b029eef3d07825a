#pragma once
// Project styling steps -> tool calls. A step (project/document.h: tool name, params map, seed,
// selection) is turned into one tool's parameter struct with every value checked first, its
// selection evaluated to a mask, and the tool run. Errors name the step and the parameter as
// their JSON path: `styling[2].params.k: expected an integer >= 1, found 0.5`.
//
// Tools and their params: declared once in tool_schema.h (name, type, default, range, unit,
// help, bound member); `coif params --markdown` prints them. A key a step leaves out takes the
// default of the tool's parameter struct.
// The step's seed (or the seed derived for its index) is the tool's seed.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/project/document.h"
#include "coif/styling/context.h"
#include "coif/styling/curl.h"
#include "coif/styling/cut.h"
#include "coif/styling/density.h"
#include "coif/styling/extend.h"
#include "coif/styling/perturb.h"
#include "coif/styling/resample.h"
#include "coif/styling/selection.h"
#include "coif/styling/wave.h"
#include "coif/styling/wisps.h"

namespace coif::styling {

/// One tool's validated parameters.
using ToolCall = std::variant<CutParams, ExtendParams, DensityParams, ResampleParams, WispParams,
                              PerturbParams, CurlParams, WaveParams>;

struct PreparedStep {
  ToolCall call;
  SelectionSpec selection;
};

/// Names of the tools, as written in a step's "tool".
std::span<const std::string_view> tool_names();

/// Checks a step and converts it (no strands needed): unknown tool, unknown parameter, wrong
/// type or range. `index` names the step in messages; `seed` becomes the tool's seed.
Result<PreparedStep> prepare_step(const project::StylingStep& step, std::size_t index,
                                  std::uint64_t seed);

/// Seed of step `index`: its own, else derive_seed(ctx.project_seed, "styling", index)
/// (equal to project::styling_seed of the document the steps come from).
std::uint64_t step_seed(const project::StylingStep& step, std::size_t index,
                        const ToolContext& ctx);

/// Runs one step. On error the strands are unchanged.
Status apply_styling_step(Strands& strands, const project::StylingStep& step, std::size_t index,
                          const ToolContext& ctx);

/// Replays the steps in order. All or nothing: every step is checked before any runs, the
/// steps run on a copy, and the strands are replaced only when all succeed.
Status apply_styling_steps(Strands& strands, std::span<const project::StylingStep> steps,
                           const ToolContext& ctx);

}  // namespace coif::styling
