#include "coif/styling/styling_step.h"

#include "coif/styling/body_collision.h"
#include "coif/styling/tool_schema.h"

#include <vector>

#include <fmt/format.h>

#include "coif/project/document.h"

namespace coif::styling {

namespace {

// A step's params into the tool's struct: every value was checked against the tool's table
// (check_params), so the bound setters only convert.
template <class P>
P bound_params(const ToolInfo& tool, const project::Params& params, std::uint64_t seed) {
  P p;
  if constexpr (requires { p.seed; }) p.seed = seed;
  for (const project::ParamDesc& d : tool.params) {
    const auto it = params.find(std::string(d.name));
    if (it != params.end()) project::set_bound(d, &p, it->second);
  }
  return p;
}

}  // namespace

std::span<const std::string_view> tool_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const ToolInfo& t : tools()) n.push_back(t.id);
    return n;
  }();
  return names;
}

Result<PreparedStep> prepare_step(const project::StylingStep& step, std::size_t index,
                                  std::uint64_t seed) {
  const std::string sp = fmt::format("styling[{}]", index);
  const ToolInfo* tool = find_tool(step.tool);
  if (!tool) {
    std::string list;
    for (const ToolInfo& t : tools()) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", t.id);
    return bad_input(fmt::format("{}.tool: unknown styling tool \"{}\"; expected one of {}", sp, step.tool, list));
  }
  if (std::string problem = check_params(*tool, step.params, sp + ".params"); !problem.empty())
    return bad_input(std::move(problem));
  PreparedStep out;
  out.selection = from_project(step.selection);
  auto tool_error = [&](const Error& e) {
    // The tool's own cross-field checks ("cut: ...") get the step's path too.
    Error copy = e;
    return copy.prepend(sp + ".params");
  };
  const std::string_view id = tool->id;
  if (id == "cut") {
    const auto p = bound_params<CutParams>(*tool, step.params, seed);
    if (auto s = check(p); !s) return tool_error(s.error());
    out.call = p;
  } else if (id == "extend") {
    out.call = bound_params<ExtendParams>(*tool, step.params, seed);
  } else if (id == "density") {
    const auto p = bound_params<DensityParams>(*tool, step.params, seed);
    if (auto s = check(p); !s) return tool_error(s.error());
    out.call = p;
  } else if (id == "resample") {
    out.call = bound_params<ResampleParams>(*tool, step.params, seed);
  } else if (id == "wisps") {
    out.call = bound_params<WispParams>(*tool, step.params, seed);
  } else if (id == "perturb") {
    out.call = bound_params<PerturbParams>(*tool, step.params, seed);
  } else if (id == "curl") {
    out.call = bound_params<CurlParams>(*tool, step.params, seed);
  } else if (id == "wave") {
    const auto p = bound_params<WaveParams>(*tool, step.params, seed);
    if (auto s = check(p); !s) return tool_error(s.error());
    out.call = p;
  } else {
    return bad_input(fmt::format("{}.tool: tool \"{}\" has a table but no parameter struct "
                                 "(styling_step.cpp)", sp, id));
  }
  return out;
}

std::uint64_t step_seed(const project::StylingStep& step, std::size_t index, const ToolContext& ctx) {
  return step.seed ? *step.seed : project::derive_seed(ctx.project_seed, "styling", index);
}

namespace {

Status run(Strands& strands, const PreparedStep& prep, std::size_t index, const ToolContext& ctx) {
  const std::string sp = fmt::format("styling[{}]", index);
  auto mask = select(strands, prep.selection, ctx.head, sp + ".selection");
  if (!mask) return mask.error();
  auto prefix = [&](Status s) -> Status {
    if (s) return s;
    Error e = s.error();
    return e.prepend(sp);
  };
  return std::visit(
      [&](const auto& p) -> Status {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, CutParams>) return prefix(cut(strands, *mask, p));
        if constexpr (std::is_same_v<P, ExtendParams>) return prefix(extend(strands, *mask, p, ctx));
        if constexpr (std::is_same_v<P, ResampleParams>) return prefix(resample(strands, *mask, p));
        if constexpr (std::is_same_v<P, CurlParams>) return prefix(curl(strands, *mask, p));
        if constexpr (std::is_same_v<P, WaveParams>) return prefix(wave(strands, *mask, p));
        if constexpr (std::is_same_v<P, DensityParams>) {
          auto r = adjust_density(strands, *mask, p, ctx);
          return r ? Status{} : prefix(r.error());
        }
        if constexpr (std::is_same_v<P, WispParams>) {
          auto r = make_wisps(strands, *mask, p);
          return r ? Status{} : prefix(r.error());
        }
        if constexpr (std::is_same_v<P, PerturbParams>) {
          auto r = perturb(strands, *mask, p, ctx);
          return r ? Status{} : prefix(r.error());
        }
      },
      prep.call);
}

}  // namespace

Status apply_styling_step(Strands& strands, const project::StylingStep& step, std::size_t index,
                          const ToolContext& ctx) {
  auto prep = prepare_step(step, index, step_seed(step, index, ctx));
  if (!prep) return prep.error();
  Strands work = strands;
  COIF_TRY(run(work, *prep, index, ctx));
  if (ctx.head) push_out_of_body(work, *ctx.head);
  strands = std::move(work);
  return {};
}

Status apply_styling_steps(Strands& strands, std::span<const project::StylingStep> steps,
                           const ToolContext& ctx) {
  // Disabled steps are skipped, not removed: the others keep their index, so their derived
  // seeds (and so their results) do not change when one is switched off.
  std::vector<std::pair<std::size_t, PreparedStep>> prepared;
  prepared.reserve(steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!steps[i].enabled) continue;
    auto prep = prepare_step(steps[i], i, step_seed(steps[i], i, ctx));
    if (!prep) return prep.error();
    prepared.emplace_back(i, std::move(*prep));
  }
  Strands work = strands;
  for (auto& [i, step] : prepared) {
    COIF_TRY(run(work, step, i, ctx));
    // After every step, so the next tool starts from hair that lies outside the body.
    if (ctx.head) push_out_of_body(work, *ctx.head);
  }
  strands = std::move(work);
  return {};
}

}  // namespace coif::styling
