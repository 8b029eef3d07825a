#include "coif/styling/styling_step.h"

#include "coif/styling/body_collision.h"

#include <array>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "coif/project/document.h"

namespace coif::styling {

namespace {

constexpr std::array<std::string_view, 8> kTools = {"cut", "extend", "density", "resample",
                                                    "wisps", "perturb", "curl", "wave"};

std::string type_name(const project::ParamValue& v) {
  switch (v.index()) {
    case 0: return std::get<bool>(v) ? "true" : "false";
    case 1: return fmt::format("{}", std::get<double>(v));
    case 2: return fmt::format("\"{}\"", std::get<std::string>(v));
    default: return fmt::format("an array of {} numbers", std::get<std::vector<double>>(v).size());
  }
}

// Reads one step's params: every read marks its key, finish() reports keys nobody read. The
// first problem wins (the message a user fixes first).
class Reader {
 public:
  Reader(const project::Params& p, std::string path, std::string_view tool)
      : p_(p), path_(std::move(path)), tool_(tool) {}

  void number(const char* key, double& r, double lo, double hi, bool lo_open = false) {
    const auto* v = find(key);
    if (!v) return;
    const double* d = std::get_if<double>(v);
    const bool ok = d && std::isfinite(*d) && (lo_open ? *d > lo : *d >= lo) && *d <= hi;
    if (!ok) return fail(key, fmt::format("expected a number {} {}{}, found {}", lo_open ? ">" : ">=", lo,
                                          std::isinf(hi) ? "" : fmt::format(" and <= {}", hi), type_name(*v)));
    r = *d;
  }
  void integer(const char* key, int& r, int lo, int hi) {
    const auto* v = find(key);
    if (!v) return;
    const double* d = std::get_if<double>(v);
    const bool ok = d && std::isfinite(*d) && std::floor(*d) == *d && *d >= lo && *d <= hi;
    if (!ok) return fail(key, hi == INT32_MAX ? fmt::format("expected an integer >= {}, found {}", lo, type_name(*v))
                                              : fmt::format("expected an integer in [{}, {}], found {}", lo, hi, type_name(*v)));
    r = int(*d);
  }
  void boolean(const char* key, bool& r) {
    const auto* v = find(key);
    if (!v) return;
    const bool* b = std::get_if<bool>(v);
    if (!b) return fail(key, fmt::format("expected true or false, found {}", type_name(*v)));
    r = *b;
  }
  template <std::size_t N>
  void vec(const char* key, glm::vec<int(N), double>& r) {
    const auto* v = find(key);
    if (!v) return;
    const auto* a = std::get_if<std::vector<double>>(v);
    bool ok = a && a->size() == N;
    if (ok)
      for (double x : *a) ok = ok && std::isfinite(x);
    if (!ok) return fail(key, fmt::format("expected an array of {} finite numbers, found {}", N, type_name(*v)));
    for (std::size_t i = 0; i < N; ++i) r[int(i)] = (*a)[i];
  }
  // A string among `options`; returns its index, or `fallback` when the key is absent.
  int choice(const char* key, std::initializer_list<std::string_view> options, int fallback) {
    const auto* v = find(key);
    if (!v) return fallback;
    const auto* s = std::get_if<std::string>(v);
    int i = 0;
    for (std::string_view o : options) {
      if (s && *s == o) return i;
      ++i;
    }
    std::string list;
    for (std::string_view o : options) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", o);
    fail(key, fmt::format("expected one of {}, found {}", list, type_name(*v)));
    return fallback;
  }
  Status finish() {
    if (!error_.empty()) return bad_input(error_);
    for (const auto& [k, v] : p_)
      if (!used_.count(k)) {
        std::string known;
        for (const auto& u : asked_) known += fmt::format("{}{}", known.empty() ? "" : ", ", u);
        return bad_input(fmt::format("{}.{}: unknown parameter of tool \"{}\"; it takes: {}", path_, k, tool_, known));
      }
    return {};
  }

 private:
  const project::ParamValue* find(const char* key) {
    asked_.push_back(key);
    const auto it = p_.find(key);
    if (it == p_.end()) return nullptr;
    used_.insert(key);
    return &it->second;
  }
  void fail(const char* key, const std::string& msg) {
    if (error_.empty()) error_ = fmt::format("{}.{}: {}", path_, key, msg);
  }
  const project::Params& p_;
  std::string path_;
  std::string_view tool_;
  std::set<std::string> used_;
  std::vector<std::string> asked_;
  std::string error_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::span<const std::string_view> tool_names() { return kTools; }

Result<PreparedStep> prepare_step(const project::StylingStep& step, std::size_t index,
                                  std::uint64_t seed) {
  const std::string sp = fmt::format("styling[{}]", index);
  Reader r(step.params, sp + ".params", step.tool);
  PreparedStep out;
  out.selection = from_project(step.selection);
  auto tool_error = [&](const Error& e) {
    // The tool's own range checks ("cut: ...") get the step's path too.
    Error copy = e;
    return copy.prepend(sp + ".params");
  };
  if (step.tool == "cut") {
    CutParams p;
    p.mode = CutMode(r.choice("mode", {"length", "plane", "sphere"}, 0));
    r.number("length", p.length, 0.0, kInf, true);
    r.vec<3>("plane_point", p.plane_point);
    r.vec<3>("plane_normal", p.plane_normal);
    r.vec<3>("center", p.center);
    r.number("radius", p.radius, 0.0, kInf, true);
    r.number("feather", p.feather, 0.0, kInf);
    p.seed = seed;
    COIF_TRY(r.finish());
    if (auto s = check(p); !s) return tool_error(s.error());
    out.call = p;
  } else if (step.tool == "extend") {
    ExtendParams p;
    r.number("length", p.length, 0.0, kInf, true);
    r.boolean("follow_field", p.follow_field);
    r.number("max_step", p.max_step, 0.0, kInf, true);
    COIF_TRY(r.finish());
    out.call = p;
  } else if (step.tool == "density") {
    DensityParams p;
    p.seed = seed;
    p.region.shape = UvRegion::Shape(r.choice("region", {"rect", "circle"}, 0));
    r.vec<2>("uv_min", p.region.min);
    r.vec<2>("uv_max", p.region.max);
    r.vec<2>("uv_center", p.region.center);
    r.number("uv_radius", p.region.radius, 0.0, kInf, true);
    r.number("density", p.density, 0.0, 1e5);
    r.number("length", p.growth.length, 0.0, 500.0, true);
    r.integer("points", p.growth.points, 2, 100000);
    r.number("root_radius", p.growth.root_radius, 0.0, 1.0, true);
    r.number("tip_radius", p.growth.tip_radius, 0.0, 1.0, true);
    COIF_TRY(r.finish());
    if (auto s = check(p); !s) return tool_error(s.error());
    out.call = p;
  } else if (step.tool == "resample") {
    ResampleParams p;
    r.integer("points", p.points, 2, 100000);
    COIF_TRY(r.finish());
    out.call = p;
  } else if (step.tool == "wisps") {
    WispParams p;
    p.seed = seed;
    r.integer("k", p.k, 1, INT32_MAX);
    r.number("strength", p.strength, 0.0, 1.0);
    r.number("exponent", p.exponent, 0.0, kInf, true);
    r.integer("feature_points", p.feature_points, 2, 64);
    r.integer("iterations", p.iterations, 1, 1000);
    COIF_TRY(r.finish());
    out.call = p;
  } else if (step.tool == "perturb") {
    PerturbParams p;
    p.seed = seed;
    p.kind = ForceKind(r.choice("force", {"wind", "noise"}, 0));
    r.vec<3>("wind", p.wind);
    r.number("amplitude", p.amplitude, 0.0, kInf);
    r.number("noise_scale", p.noise_scale, 0.0, kInf, true);
    r.integer("noise_terms", p.noise_terms, 1, 256);
    r.number("stiffness", p.stiffness, 0.0, kInf, true);
    r.number("max_angle", p.max_angle, 0.0, 180.0, true);
    COIF_TRY(r.finish());
    out.call = p;
  } else if (step.tool == "curl") {
    CurlParams p;
    p.seed = seed;
    p.model = CurlModel(r.choice("model", {"constant", "random", "gravity"}, 2));
    r.number("radius", p.radius, 0.0, kInf, true);
    r.number("period", p.period, 0.0, kInf, true);
    r.number("radius_jitter", p.radius_jitter, 0.0, 0.999);
    r.number("period_jitter", p.period_jitter, 0.0, 0.999);
    r.number("roller_radius", p.roller_radius, 0.0, kInf, true);
    r.number("stiffness", p.stiffness, 0.0, kInf, true);
    r.number("min_period", p.min_period, 0.0, kInf, true);
    r.number("root_blend", p.root_blend, 0.0, kInf);
    r.boolean("preserve_length", p.preserve_length);
    r.integer("samples_per_turn", p.samples_per_turn, 4, 1000);
    r.integer("max_points", p.max_points, 2, 100000);
    COIF_TRY(r.finish());
    out.call = p;
  } else if (step.tool == "wave") {
    WaveParams p;
    p.seed = seed;
    r.number("period", p.period, 0.0, kInf, true);
    r.number("amplitude", p.amplitude, 0.0, kInf);
    r.number("spread", p.spread, 0.0, 1.0);
    r.vec<3>("band_axis", p.band_axis);
    r.number("root_blend", p.root_blend, 0.0, kInf);
    r.boolean("preserve_length", p.preserve_length);
    r.integer("samples_per_period", p.samples_per_period, 4, 1000);
    r.integer("max_points", p.max_points, 2, 100000);
    COIF_TRY(r.finish());
    if (auto s = check(p); !s) return tool_error(s.error());
    out.call = p;
  } else {
    std::string list;
    for (std::string_view t : kTools) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", t);
    return bad_input(fmt::format("{}.tool: unknown styling tool \"{}\"; expected one of {}", sp, step.tool, list));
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
  std::vector<PreparedStep> prepared;
  prepared.reserve(steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    auto prep = prepare_step(steps[i], i, step_seed(steps[i], i, ctx));
    if (!prep) return prep.error();
    prepared.push_back(std::move(*prep));
  }
  Strands work = strands;
  for (std::size_t i = 0; i < prepared.size(); ++i) {
    COIF_TRY(run(work, prepared[i], i, ctx));
    // After every step, so the next tool starts from hair that lies outside the body.
    if (ctx.head) push_out_of_body(work, *ctx.head);
  }
  strands = std::move(work);
  return {};
}

}  // namespace coif::styling
