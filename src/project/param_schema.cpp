// The document's parameter tables (one ParamDesc per field of the stage parameter structs) and
// the functions every user of a table shares: range wording, value checks, bound get/set.
#include "coif/project/param_schema.h"

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "coif/project/param_binding.h"

namespace coif::project {

using binding::bind;

std::string_view to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Float: return "float";
    case ParamType::Enum: return "enum";
    case ParamType::String: return "string";
    case ParamType::Path: return "path";
    case ParamType::Vec2: return "vec2";
    case ParamType::Vec3: return "vec3";
    case ParamType::Color: return "color";
    case ParamType::FloatList: return "float list";
  }
  return "?";
}

namespace {

constexpr double kIntMax = 2147483647.0;

std::string unit_suffix(const ParamDesc& d) {
  return d.unit.empty() ? std::string() : " " + std::string(d.unit);
}

int vector_size(ParamType t) {
  switch (t) {
    case ParamType::Vec2: return 2;
    case ParamType::Vec3:
    case ParamType::Color: return 3;
    default: return 0;
  }
}

std::string shape_of(ParamType t) {
  switch (t) {
    case ParamType::Vec2: return "[x, y]";
    case ParamType::Vec3: return "[x, y, z]";
    case ParamType::Color: return "[r, g, b]";
    default: return "";
  }
}

std::string options_text(const ParamDesc& d, MessageStyle style) {
  std::string list;
  for (std::size_t i = 0; i < d.options.size(); ++i) {
    if (style == MessageStyle::Tool) list += i ? ", " : "";
    else list += i ? (i + 1 == d.options.size() ? " or " : ", ") : "";
    list += fmt::format("\"{}\"", d.options[i]);
  }
  return style == MessageStyle::Tool ? "one of " + list : list;
}

bool bounded_below(const ParamDesc& d) { return std::isfinite(d.min); }
bool bounded_above(const ParamDesc& d) {
  return std::isfinite(d.max) && !(d.type == ParamType::Int && d.max >= kIntMax);
}

}  // namespace

std::string format_value(const ParamValue& v) {
  switch (v.index()) {
    case 0: return std::get<bool>(v) ? "true" : "false";
    case 1: return fmt::format("{}", std::get<double>(v));
    case 2: return fmt::format("\"{}\"", std::get<std::string>(v));
    default: {
      std::string s = "[";
      const auto& a = std::get<std::vector<double>>(v);
      for (std::size_t i = 0; i < a.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", a[i]);
      return s + "]";
    }
  }
}

std::string range_text(const ParamDesc& d, MessageStyle style) {
  const bool lo = bounded_below(d), hi = bounded_above(d);
  if (style == MessageStyle::Tool) {
    if (d.type == ParamType::Int && lo && hi) return fmt::format("in [{}, {}]", d.min, d.max);
    std::string s;
    if (lo) s += fmt::format("{} {}", d.min_open ? ">" : ">=", d.min);
    if (hi) s += fmt::format("{}{} {}", lo ? " and " : "", d.max_open ? "<" : "<=", d.max);
    return s;
  }
  const std::string u = unit_suffix(d);
  if (d.type == ParamType::Int) return fmt::format("from {} to {}", d.min, d.max);
  if (lo && hi) {
    if (!d.min_open && !d.max_open) return fmt::format("from {} to {}{}", d.min, d.max, u);
    if (d.min_open && !d.max_open)
      return fmt::format("greater than {} and at most {}{}", d.min, d.max, u);
    if (!d.min_open && d.max_open)
      return fmt::format("at least {} and less than {}{}", d.min, d.max, u);
    return fmt::format("between {} and {}{} (both excluded)", d.min, d.max, u);
  }
  if (lo) return fmt::format("{} {}{}", d.min_open ? "greater than" : "at least", d.min, u);
  if (hi) return fmt::format("{} {}{}", d.max_open ? "less than" : "at most", d.max, u);
  return "";
}

bool in_range(const ParamDesc& d, double v) {
  if (!std::isfinite(v)) return false;
  if (d.min_open ? v <= d.min : v < d.min) return false;
  if (d.max_open ? v >= d.max : v > d.max) return false;
  return true;
}

std::string check_value(const ParamDesc& d, const ParamValue& v, MessageStyle style) {
  const bool tool = style == MessageStyle::Tool;
  const std::string found = ", found " + format_value(v);
  const std::string what = d.what.empty() ? std::string("a value") : std::string(d.what);
  auto number_expected = [&](bool whole) {
    const std::string range = range_text(d, style);
    std::string s;
    if (tool) s = fmt::format("expected {}{}{}", whole ? "an integer" : "a number", range.empty() ? "" : " ", range);
    else if (whole) s = fmt::format("expected {}, a whole number {}", what, range);
    else s = fmt::format("expected {}{}{}", what, range.empty() ? "" : " ", range);
    if (!d.zero_means.empty()) s += fmt::format(" (or 0: {})", d.zero_means);
    return s;
  };
  switch (d.type) {
    case ParamType::Bool:
      return std::holds_alternative<bool>(v) ? "" : "expected true or false" + found;
    case ParamType::Int:
    case ParamType::Float: {
      const bool whole = d.type == ParamType::Int;
      const double* x = std::get_if<double>(&v);
      if (!x) return number_expected(whole) + found;
      if (!d.zero_means.empty() && *x == 0.0) return "";
      if (!in_range(d, *x) || (whole && std::floor(*x) != *x)) return number_expected(whole) + found;
      return "";
    }
    case ParamType::Enum: {
      const std::string* s = std::get_if<std::string>(&v);
      for (std::string_view o : d.options)
        if (s && *s == o) return "";
      return "expected " + options_text(d, style) + found;
    }
    case ParamType::String:
    case ParamType::Path:
      return std::holds_alternative<std::string>(v) ? "" : "expected a string" + found;
    case ParamType::Vec2:
    case ParamType::Vec3:
    case ParamType::Color: {
      const int n = vector_size(d.type);
      const auto* a = std::get_if<std::vector<double>>(&v);
      bool ok = a && static_cast<int>(a->size()) == n;
      bool finite = ok;
      for (std::size_t i = 0; ok && i < a->size(); ++i) finite = finite && std::isfinite((*a)[i]);
      if (tool && !finite) {
        const std::string f = a ? fmt::format("an array of {} numbers", a->size()) : format_value(v);
        return fmt::format("expected an array of {} finite numbers, found {}", n, f);
      }
      if (!ok) return fmt::format("expected {} (numbers){}", shape_of(d.type), found);
      for (double x : *a)
        if (!in_range(d, x))
          return fmt::format("expected {} with every element {}{}", shape_of(d.type),
                             range_text(d, style), found);
      return "";
    }
    case ParamType::FloatList: {
      const auto* a = std::get_if<std::vector<double>>(&v);
      if (!a) return "expected an array of numbers" + found;
      if (static_cast<int>(a->size()) < d.min_count || static_cast<int>(a->size()) > d.max_count)
        return fmt::format("expected {} to {} {}, found {}", d.min_count, d.max_count, d.items,
                           a->size());
      for (std::size_t i = 0; i < a->size(); ++i)
        if (!in_range(d, (*a)[i]))
          return fmt::format("element {}: expected {} {}, found {}", i, what, range_text(d, style),
                             (*a)[i]);
      return "";
    }
  }
  return "";
}

ParamValue get_bound(const ParamDesc& d, const void* object) {
  ParamValue v = d.get(object);
  if (d.type == ParamType::Enum) {
    const int i = static_cast<int>(std::get<double>(v));
    return std::string(i >= 0 && i < static_cast<int>(d.options.size()) ? d.options[i] : "");
  }
  return v;
}

void set_bound(const ParamDesc& d, void* object, const ParamValue& value) {
  if (d.type == ParamType::Enum) {
    const std::string* s = std::get_if<std::string>(&value);
    for (std::size_t i = 0; s && i < d.options.size(); ++i)
      if (*s == d.options[i]) d.set(object, static_cast<double>(i));
    return;
  }
  d.set(object, value);
}

const ParamDesc* find_param(std::span<const ParamDesc> group, std::string_view name) {
  for (const ParamDesc& d : group)
    if (d.name == name) return &d;
  return nullptr;
}

bool relevant_in(const ParamDesc& d, std::span<const ParamDesc> group, const void* object) {
  return relevant(d, [&](std::string_view key) -> std::optional<ParamValue> {
    const ParamDesc* k = find_param(group, key);
    if (!k) return std::nullopt;
    return get_bound(*k, object);
  });
}

// ---------------------------------------------------------------------------------------------
// The document's tables. Ranges are the ones the loader has always enforced (they were
// limits.h's constants); `what` keeps the messages' wording.

namespace {

using T = ParamType;

std::vector<ParamDesc> light_params(const Light& dflt) {
  const auto vec = [](const glm::dvec3& v) { return std::vector<double>{v.x, v.y, v.z}; };
  return {
      bind<&Light::position>({.name = "position", .type = T::Vec3, .default_value = vec(dflt.position),
                              .min = -1e5, .max = 1e5, .unit = "cm",
                              .help = "where the light is, world cm", .what = "a coordinate"}),
      bind<&Light::color>({.name = "color", .type = T::Color, .default_value = vec(dflt.color),
                           .min = 0.0, .max = 1.0, .help = "linear RGB",
                           .what = "a colour component"}),
      bind<&Light::intensity>({.name = "intensity", .type = T::Float, .default_value = dflt.intensity,
                               .min = 0.0, .max = 1000.0, .help = "brightness multiplier",
                               .what = "an intensity"}),
  };
}

template <class S, S Parameters::*M>
ParamGroup parameters_group(std::string_view path, std::string_view title, std::string_view help,
                            Stage stage, std::vector<ParamDesc> params) {
  ParamGroup g{path, title, help, stage, std::move(params)};
  g.locate = [](Document& d) -> void* { return &(d.parameters.*M); };
  g.clocate = [](const Document& d) -> const void* { return &(d.parameters.*M); };
  return g;
}

std::vector<ParamGroup> make_groups() {
  std::vector<ParamGroup> out;
  out.push_back(parameters_group<SketchParams, &Parameters::sketch>(
      "parameters.sketch", "Sketch", "lifting strokes into 3D", Stage::Sketch,
      {bind<&SketchParams::thickness>(
          {.name = "thickness", .type = T::Float, .default_value = 1.0, .min = 0.0, .max = 20.0,
           .unit = "cm", .help = "hair layer above the skin that strokes are lifted into",
           .what = "a hair layer thickness"})}));
  out.push_back(parameters_group<ImagingParams, &Parameters::imaging>(
      "parameters.imaging", "Imaging", "2D orientation field of the photos", Stage::Imaging,
      {bind<&ImagingParams::window>(
           {.name = "window", .type = T::Float, .default_value = 4.0, .min = 0.0, .max = 100.0,
            .min_open = true, .unit = "px", .help = "structure-tensor smoothing sigma",
            .what = "a window"}),
       bind<&ImagingParams::scales>(
           {.name = "scales", .type = T::FloatList,
            .default_value = std::vector<double>{1.0, 2.0, 4.0}, .min = 0.0, .max = 64.0,
            .min_open = true, .unit = "px", .help = "gradient sigmas, one orientation per scale",
            .what = "a scale", .min_count = 1, .max_count = 8, .items = "scales"})}));
  out.push_back(parameters_group<FieldParams, &Parameters::field>(
      "parameters.field", "Field", "3D orientation field solve", Stage::Field,
      {bind<&FieldParams::solver>({.name = "solver", .type = T::Enum,
                                   .default_value = std::string("multigrid"),
                                   .help = "preconditioner of the conjugate gradient solve",
                                   .options = {"multigrid", "jacobi"}}),
       bind<&FieldParams::tolerance>({.name = "tolerance", .type = T::Float, .default_value = 1e-6,
                                      .min = 0.0, .max = 1.0, .min_open = true, .max_open = true,
                                      .help = "relative residual the solve stops at",
                                      .what = "a tolerance"}),
       bind<&FieldParams::max_iterations>(
           {.name = "max_iterations", .type = T::Int, .default_value = 1000.0, .min = 1,
            .max = 1'000'000, .help = "iterations before the solve gives up",
            .what = "an iteration count"})}));
  out.push_back(parameters_group<GrowthParams, &Parameters::growth>(
      "parameters.growth", "Growth", "strands grown from follicles on the scalp", Stage::Growth,
      {bind<&GrowthParams::strand_count>(
           {.name = "strand_count", .type = T::Int, .default_value = 20000.0, .min = 1,
            .max = kMaxStrandCount, .help = "follicles drawn on the scalp",
            .what = "a strand count"}),
       bind<&GrowthParams::sampling>(
           {.name = "sampling", .type = T::Enum, .default_value = std::string("jittered"),
            .help = "how follicles are drawn on the scalp uv square",
            .options = {"uniform", "random", "jittered"}}),
       bind<&GrowthParams::length>({.name = "length", .type = T::Float, .default_value = 25.0,
                                    .min = 0.0, .max = 500.0, .min_open = true, .unit = "cm",
                                    .help = "strand length", .what = "a length"}),
       bind<&GrowthParams::length_map>(
           {.name = "length_map", .type = T::Path, .default_value = std::string(),
            .help = "grey image over scalp uv scaling the length by 0..1 (\"\" = none)"}),
       bind<&GrowthParams::density_map>(
           {.name = "density_map", .type = T::Path, .default_value = std::string(),
            .help = "grey image over scalp uv: keep probability of a follicle (\"\" = none)"}),
       bind<&GrowthParams::points_per_strand>(
           {.name = "points_per_strand", .type = T::Int, .default_value = 32.0, .min = 2,
            .max = 1000, .help = "points of every grown strand",
            .what = "a number of points per strand"}),
       bind<&GrowthParams::root_radius>(
           {.name = "root_radius", .type = T::Float, .default_value = 0.006, .min = 0.0,
            .max = 1.0, .min_open = true, .unit = "cm", .help = "strand radius at the root",
            .what = "a radius"}),
       bind<&GrowthParams::tip_radius>(
           {.name = "tip_radius", .type = T::Float, .default_value = 0.002, .min = 0.0,
            .max = 1.0, .min_open = true, .unit = "cm", .help = "strand radius at the tip",
            .what = "a radius"}),
       bind<&GrowthParams::length_jitter>(
           {.name = "length_jitter", .type = T::Float, .default_value = 0.12, .min = 0.0,
            .max = 1.0, .max_open = true,
            .help = "fraction each strand is shortened by at most (seeded), so ends feather",
            .what = "a length jitter fraction"})}));
  {
    ParamGroup key{"parameters.render.key_light", "Key light", "the main light", Stage::Render,
                   light_params(RenderParams{}.key_light)};
    key.locate = [](Document& d) -> void* { return &d.parameters.render.key_light; };
    key.clocate = [](const Document& d) -> const void* { return &d.parameters.render.key_light; };
    out.push_back(std::move(key));
    ParamGroup fill{"parameters.render.fill_light", "Fill light", "the light that lifts the shadows",
                    Stage::Render, light_params(RenderParams{}.fill_light)};
    fill.locate = [](Document& d) -> void* { return &d.parameters.render.fill_light; };
    fill.clocate = [](const Document& d) -> const void* { return &d.parameters.render.fill_light; };
    out.push_back(std::move(fill));
  }
  out.push_back(parameters_group<RenderParams, &Parameters::render>(
      "parameters.render", "Render", "shading of the hair", Stage::Render,
      {bind<&RenderParams::hair_color>(
          {.name = "hair_color", .type = T::Color,
           .default_value = std::vector<double>{0.11, 0.055, 0.028}, .min = 0.0, .max = 1.0,
           .help = "linear RGB of the hair", .what = "a colour component"})}));

  ParamGroup volume{"volume", "Volume", "the voxel grid hair grows in", Stage::Volume,
                    {bind<&Volume::cell_size>({.name = "cell_size", .type = T::Float,
                                               .default_value = 1.0, .min = 0.05, .max = 50.0,
                                               .unit = "cm", .help = "voxel edge",
                                               .what = "a cell size"})}};
  volume.locate = [](Document& d) -> void* { return &d.volume; };
  volume.clocate = [](const Document& d) -> const void* { return &d.volume; };
  out.push_back(std::move(volume));
  const auto vec3 = [](double x) { return std::vector<double>{x, x, x}; };
  ParamGroup bounds{
      "volume.bounds", "Bounds", "the grid's extent", Stage::Volume,
      {bind<&Bounds::mode>({.name = "mode", .type = T::Enum, .default_value = std::string("auto"),
                            .help = "auto: around the head and surfaces; explicit: min and max",
                            .options = {"auto", "explicit"}, .required = true}),
       bind<&Bounds::margin>({.name = "margin", .type = T::Float, .default_value = 2.0, .min = 0.0,
                              .max = 100.0, .unit = "cm",
                              .help = "space around the head and surfaces", .what = "a margin",
                              .when_key = "mode", .when_values = {"auto"}}),
       bind<&Bounds::min>({.name = "min", .type = T::Vec3, .default_value = vec3(-20.0),
                           .min = -1e5, .max = 1e5, .unit = "cm", .help = "lowest corner",
                           .what = "a coordinate", .required = true, .when_key = "mode",
                           .when_values = {"explicit"}}),
       bind<&Bounds::max>({.name = "max", .type = T::Vec3, .default_value = vec3(20.0),
                           .min = -1e5, .max = 1e5, .unit = "cm",
                           .help = "highest corner (> min on every axis)", .what = "a coordinate",
                           .required = true, .when_key = "mode", .when_values = {"explicit"}})}};
  bounds.locate = [](Document& d) -> void* { return &d.volume.bounds; };
  bounds.clocate = [](const Document& d) -> const void* { return &d.volume.bounds; };
  out.push_back(std::move(bounds));
  // The hull's masks are the lift's bound too, so a hull change re-lifts the sketch (dirty.cpp).
  ParamGroup hull{
      "volume.hull", "Visual hull", "cells outside a photo's hair mask are walls", Stage::Sketch,
      {bind<&Hull::enabled>({.name = "enabled", .type = T::Bool, .default_value = true,
                             .help = "carve the volume by the photos' hair masks"}),
       bind<&Hull::margin>({.name = "margin", .type = T::Float, .default_value = 0.7, .min = 0.0,
                            .max = 50.0, .unit = "cm",
                            .help = "the masks are dilated by this before carving",
                            .what = "a hull margin"})}};
  hull.locate = [](Document& d) -> void* { return &d.volume.hull; };
  hull.clocate = [](const Document& d) -> const void* { return &d.volume.hull; };
  out.push_back(std::move(hull));
  return out;
}

bool split_path(std::string_view path, std::string_view& group, std::string_view& name) {
  const auto dot = path.rfind('.');
  if (dot == std::string_view::npos) return false;
  group = path.substr(0, dot);
  name = path.substr(dot + 1);
  return true;
}

}  // namespace

std::span<const ParamGroup> document_groups() {
  static const std::vector<ParamGroup> groups = make_groups();
  return groups;
}

const ParamGroup* find_group(std::string_view path) {
  for (const ParamGroup& g : document_groups())
    if (g.path == path) return &g;
  return nullptr;
}

ParamRef find_document_param(std::string_view path) {
  std::string_view group, name;
  if (!split_path(path, group, name)) return {};
  const ParamGroup* g = find_group(group);
  if (!g) return {};
  const ParamDesc* d = find_param(g->params, name);
  return d ? ParamRef{g, d} : ParamRef{};
}

Result<ParamValue> get_param(const Document& doc, std::string_view path) {
  const ParamRef r = find_document_param(path);
  if (!r.desc) return bad_input(fmt::format("{}: no such parameter", path));
  return get_bound(*r.desc, r.group->clocate(doc));
}

Status set_param(Document& doc, std::string_view path, const ParamValue& value) {
  const ParamRef r = find_document_param(path);
  if (!r.desc)
    return bad_input(fmt::format("{}: no such parameter (see `coif params` for the list)", path));
  const std::string problem = check_value(*r.desc, value, MessageStyle::Document);
  if (!problem.empty()) return bad_input(fmt::format("{}: {}", path, problem));
  set_bound(*r.desc, r.group->locate(doc), value);
  return {};
}

std::string markdown_reference(std::span<const ParamTable> tables) {
  std::string out;
  auto cell = [](std::string s) {
    std::string e;
    for (char c : s) e += c == '|' ? std::string("\\|") : std::string(1, c);
    return e;
  };
  for (const ParamTable& t : tables) {
    out += fmt::format("### {} (`{}`)\n\n{}\n\n", t.title, t.path, t.help);
    out += "| key | type | default | range | unit | what it does |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const ParamDesc& d : t.params) {
      std::string type(to_string(d.type));
      if (d.type == ParamType::Enum) {
        type.clear();
        for (std::size_t i = 0; i < d.options.size(); ++i)
          type += fmt::format("{}`{}`", i ? ", " : "", d.options[i]);
      }
      std::string range = range_text(d, MessageStyle::Tool);
      if (d.type == ParamType::FloatList)
        range = fmt::format("{}-{} values{}{}", d.min_count, d.max_count, range.empty() ? "" : ", each ", range);
      if (!d.zero_means.empty()) range += fmt::format(" (0: {})", d.zero_means);
      std::string help(d.help);
      if (!d.when_key.empty()) {
        help += fmt::format(" (only with {} ", d.when_key);
        for (std::size_t i = 0; i < d.when_values.size(); ++i)
          help += fmt::format("{}`{}`", i ? " or " : "", d.when_values[i]);
        help += ")";
      }
      if (d.required) help += " (required)";
      out += fmt::format("| `{}` | {} | `{}` | {} | {} | {} |\n", d.name, cell(type),
                         cell(format_value(d.default_value)), cell(range), d.unit, cell(help));
    }
    out += "\n";
  }
  return out;
}

}  // namespace coif::project
