// The styling tools' parameter tables: one ParamDesc per field of each tool's parameter struct,
// bound to the member it sets. Defaults are written out (not read from the structs) so that
// tests/project/param_schema_test.cpp can check them against the structs' own.
#include "coif/styling/tool_schema.h"

#include <fmt/format.h>

#include "coif/project/param_binding.h"
#include "coif/styling/curl.h"
#include "coif/styling/cut.h"
#include "coif/styling/density.h"
#include "coif/styling/extend.h"
#include "coif/styling/perturb.h"
#include "coif/styling/resample.h"
#include "coif/styling/wave.h"
#include "coif/styling/wisps.h"

namespace coif::styling {

namespace {

using project::ParamDesc;
using project::ParamValue;
using project::binding::bind;
using T = project::ParamType;
using Vec = std::vector<double>;

constexpr double kIntMax = 2147483647.0;

std::vector<ToolInfo> make_tools() {
  std::vector<ToolInfo> out;
  out.push_back(ToolInfo{
      "cut", "Cut", "shortens the selected strands: to a length, at a plane or at a ball", true,
      {bind<&CutParams::mode>({.name = "mode", .type = T::Enum, .default_value = std::string("length"),
                               .help = "length: keep that much from the root; plane / sphere: "
                                       "keep the part before the first crossing",
                               .options = {"length", "plane", "sphere"}}),
       bind<&CutParams::length>({.name = "length", .type = T::Float, .default_value = 10.0,
                                 .min = 0.0, .min_open = true, .unit = "cm",
                                 .help = "arc length kept from the root", .when_key = "mode",
                                 .when_values = {"length"}}),
       bind<&CutParams::plane_point>({.name = "plane_point", .type = T::Vec3,
                                      .default_value = Vec{0, 0, 0}, .unit = "cm",
                                      .help = "a point on the cutting plane, world cm",
                                      .when_key = "mode", .when_values = {"plane"}}),
       bind<&CutParams::plane_normal>({.name = "plane_normal", .type = T::Vec3,
                                       .default_value = Vec{0, 1, 0},
                                       .help = "the plane's normal (any length > 0); the side "
                                               "it points to is cut",
                                       .when_key = "mode", .when_values = {"plane"}}),
       bind<&CutParams::center>({.name = "center", .type = T::Vec3, .default_value = Vec{0, 0, 0},
                                 .unit = "cm", .help = "centre of the cutting ball, world cm",
                                 .when_key = "mode", .when_values = {"sphere"}}),
       bind<&CutParams::radius>({.name = "radius", .type = T::Float, .default_value = 1.0,
                                 .min = 0.0, .min_open = true, .unit = "cm",
                                 .help = "radius of the cutting ball", .when_key = "mode",
                                 .when_values = {"sphere"}}),
       bind<&CutParams::feather>({.name = "feather", .type = T::Float, .default_value = 0.0,
                                  .min = 0.0, .unit = "cm",
                                  .help = "depth of a feathered edge (seeded per strand; 0: an "
                                          "exact cut)"})}});
  out.push_back(ToolInfo{
      "extend", "Extend", "lengthens the selected strands along the field or their tips", false,
      {bind<&ExtendParams::length>({.name = "length", .type = T::Float, .default_value = 2.0,
                                    .min = 0.0, .min_open = true, .unit = "cm",
                                    .help = "length added to every selected strand"}),
       bind<&ExtendParams::follow_field>({.name = "follow_field", .type = T::Bool,
                                          .default_value = true,
                                          .help = "grow along the 3D orientation field where "
                                                  "there is one (else along the tip)"}),
       bind<&ExtendParams::max_step>({.name = "max_step", .type = T::Float, .default_value = 0.5,
                                      .min = 0.0, .min_open = true, .unit = "cm",
                                      .help = "longest new segment"})}});
  const std::string_view median = "the median of the region's strands";
  out.push_back(ToolInfo{
      "density", "Density", "adds or removes strands so a scalp region holds a density", true,
      {bind<&DensityParams::region, &UvRegion::shape>(
           {.name = "region", .type = T::Enum, .default_value = std::string("rect"),
            .help = "shape of the scalp region", .options = {"rect", "circle"}}),
       bind<&DensityParams::region, &UvRegion::min>(
           {.name = "uv_min", .type = T::Vec2, .default_value = Vec{0, 0},
            .help = "lowest scalp uv corner of the rectangle", .when_key = "region",
            .when_values = {"rect"}}),
       bind<&DensityParams::region, &UvRegion::max>(
           {.name = "uv_max", .type = T::Vec2, .default_value = Vec{1, 1},
            .help = "highest scalp uv corner of the rectangle (>= uv_min)", .when_key = "region",
            .when_values = {"rect"}}),
       bind<&DensityParams::region, &UvRegion::center>(
           {.name = "uv_center", .type = T::Vec2, .default_value = Vec{0.5, 0.5},
            .help = "scalp uv centre of the disc", .when_key = "region",
            .when_values = {"circle"}}),
       bind<&DensityParams::region, &UvRegion::radius>(
           {.name = "uv_radius", .type = T::Float, .default_value = 0.1, .min = 0.0,
            .min_open = true, .help = "radius of the disc in uv units", .when_key = "region",
            .when_values = {"circle"}}),
       bind<&DensityParams::density>({.name = "density", .type = T::Float, .default_value = 100.0,
                                      .min = 0.0, .max = 1e5, .unit = "strands/cm^2",
                                      .help = "target strands per cm^2 of scalp (a scalp holds "
                                              "about 100-300)"}),
       bind<&DensityParams::growth, &NewStrandShape::length>(
           {.name = "length", .type = T::Float, .default_value = 0.0, .min = 0.0, .max = 500.0,
            .min_open = true, .unit = "cm", .help = "length of added strands",
            .zero_means = median}),
       bind<&DensityParams::growth, &NewStrandShape::points>(
           {.name = "points", .type = T::Int, .default_value = 0.0, .min = 2, .max = 100000,
            .help = "points of added strands", .zero_means = median}),
       bind<&DensityParams::growth, &NewStrandShape::root_radius>(
           {.name = "root_radius", .type = T::Float, .default_value = 0.0, .min = 0.0,
            .max = 1.0, .min_open = true, .unit = "cm", .help = "root radius of added strands",
            .zero_means = median}),
       bind<&DensityParams::growth, &NewStrandShape::tip_radius>(
           {.name = "tip_radius", .type = T::Float, .default_value = 0.0, .min = 0.0,
            .max = 1.0, .min_open = true, .unit = "cm", .help = "tip radius of added strands",
            .zero_means = median})}});
  out.push_back(ToolInfo{
      "resample", "Resample", "gives the selected strands a new point count", false,
      {bind<&ResampleParams::points>({.name = "points", .type = T::Int, .default_value = 32.0,
                                      .min = 2, .max = 100000,
                                      .help = "points per strand, evenly spaced in arc length"})}});
  out.push_back(ToolInfo{
      "wisps", "Wisps", "clusters the selected strands (k-means) and pulls each cluster together",
      true,
      {bind<&WispParams::k>({.name = "k", .type = T::Int, .default_value = 100.0, .min = 1,
                             .max = kIntMax, .help = "number of wisps"}),
       bind<&WispParams::strength>({.name = "strength", .type = T::Float, .default_value = 0.7,
                                    .min = 0.0, .max = 1.0,
                                    .help = "pull towards the wisp's centre (1 collapses tips "
                                            "onto it)"}),
       bind<&WispParams::exponent>({.name = "exponent", .type = T::Float, .default_value = 1.0,
                                    .min = 0.0, .min_open = true,
                                    .help = "how fast the pull grows from root to tip"}),
       bind<&WispParams::feature_points>({.name = "feature_points", .type = T::Int,
                                          .default_value = 8.0, .min = 2, .max = 64,
                                          .help = "points per strand compared when clustering"}),
       bind<&WispParams::iterations>({.name = "iterations", .type = T::Int,
                                      .default_value = 10.0, .min = 1, .max = 1000,
                                      .help = "k-means iterations"})}});
  out.push_back(ToolInfo{
      "perturb", "Perturb", "bends the selected strands under wind or a smooth random force",
      true,
      {bind<&PerturbParams::kind>({.name = "force", .type = T::Enum,
                                   .default_value = std::string("wind"),
                                   .help = "wind: a constant force; noise: a smooth random field",
                                   .options = {"wind", "noise"}}),
       bind<&PerturbParams::wind>({.name = "wind", .type = T::Vec3, .default_value = Vec{0, 0, 1},
                                   .help = "force per cm of hair", .when_key = "force",
                                   .when_values = {"wind"}}),
       bind<&PerturbParams::amplitude>({.name = "amplitude", .type = T::Float,
                                        .default_value = 1.0, .min = 0.0,
                                        .help = "RMS force per cm of hair", .when_key = "force",
                                        .when_values = {"noise"}}),
       bind<&PerturbParams::noise_scale>({.name = "noise_scale", .type = T::Float,
                                          .default_value = 5.0, .min = 0.0, .min_open = true,
                                          .unit = "cm", .help = "typical wavelength of the noise",
                                          .when_key = "force", .when_values = {"noise"}}),
       bind<&PerturbParams::noise_terms>({.name = "noise_terms", .type = T::Int,
                                          .default_value = 16.0, .min = 1, .max = 256,
                                          .help = "sinusoids summed into the noise",
                                          .when_key = "force", .when_values = {"noise"}}),
       bind<&PerturbParams::stiffness>({.name = "stiffness", .type = T::Float,
                                        .default_value = 1000.0, .min = 0.0, .min_open = true,
                                        .unit = "force cm^2",
                                        .help = "bending stiffness EI: higher bends less"}),
       bind<&PerturbParams::max_angle>({.name = "max_angle", .type = T::Float,
                                        .default_value = 30.0, .min = 0.0, .max = 180.0,
                                        .min_open = true, .unit = "degrees",
                                        .help = "largest bend at one point"})}});
  out.push_back(ToolInfo{
      "curl", "Curl", "winds the selected strands into helices (constant, random or gravity)",
      true,
      {bind<&CurlParams::model>({.name = "model", .type = T::Enum,
                                 .default_value = std::string("gravity"),
                                 .help = "constant / random radius and period, or gravity: "
                                         "loose at the root, tight at the tip",
                                 .options = {"constant", "random", "gravity"}}),
       bind<&CurlParams::radius>({.name = "radius", .type = T::Float, .default_value = 0.5,
                                  .min = 0.0, .min_open = true, .unit = "cm",
                                  .help = "helix radius", .when_key = "model",
                                  .when_values = {"constant", "random"}}),
       bind<&CurlParams::period>({.name = "period", .type = T::Float, .default_value = 2.0,
                                  .min = 0.0, .min_open = true, .unit = "cm",
                                  .help = "length along the strand per turn", .when_key = "model",
                                  .when_values = {"constant", "random"}}),
       bind<&CurlParams::radius_jitter>({.name = "radius_jitter", .type = T::Float,
                                         .default_value = 0.3, .min = 0.0, .max = 0.999,
                                         .help = "relative spread of the radius per strand",
                                         .when_key = "model", .when_values = {"random"}}),
       bind<&CurlParams::period_jitter>({.name = "period_jitter", .type = T::Float,
                                         .default_value = 0.3, .min = 0.0, .max = 0.999,
                                         .help = "relative spread of the period per strand",
                                         .when_key = "model", .when_values = {"random"}}),
       bind<&CurlParams::roller_radius>({.name = "roller_radius", .type = T::Float,
                                         .default_value = 0.5, .min = 0.0, .min_open = true,
                                         .unit = "cm", .help = "radius of the roller the curl "
                                                               "was set on",
                                         .when_key = "model", .when_values = {"gravity"}}),
       bind<&CurlParams::stiffness>({.name = "stiffness", .type = T::Float,
                                     .default_value = 80.0, .min = 0.0, .min_open = true,
                                     .help = "how much the curl resists gravity's stretch",
                                     .when_key = "model", .when_values = {"gravity"}}),
       bind<&CurlParams::min_period>({.name = "min_period", .type = T::Float,
                                      .default_value = 0.5, .min = 0.0, .min_open = true,
                                      .unit = "cm", .help = "shortest period, every model"}),
       bind<&CurlParams::root_blend>({.name = "root_blend", .type = T::Float,
                                      .default_value = 1.0, .min = 0.0, .unit = "cm",
                                      .help = "length over which the curl grows from the root"}),
       bind<&CurlParams::preserve_length>({.name = "preserve_length", .type = T::Bool,
                                           .default_value = true,
                                           .help = "keep each strand's arc length (else its "
                                                   "axis length)"}),
       bind<&CurlParams::samples_per_turn>({.name = "samples_per_turn", .type = T::Int,
                                            .default_value = 12.0, .min = 4, .max = 1000,
                                            .help = "points per turn of the helix"}),
       bind<&CurlParams::max_points>({.name = "max_points", .type = T::Int,
                                      .default_value = 1024.0, .min = 2, .max = 100000,
                                      .help = "most points a curled strand may have"})}});
  out.push_back(ToolInfo{
      "wave", "Wave", "coherent waves: a sine across the hair's layer whose crests line up by "
                      "root height", true,
      {bind<&WaveParams::period>({.name = "period", .type = T::Float, .default_value = 4.0,
                                  .min = 0.0, .min_open = true, .unit = "cm",
                                  .help = "hair length per wave"}),
       bind<&WaveParams::amplitude>({.name = "amplitude", .type = T::Float, .default_value = 0.6,
                                     .min = 0.0, .unit = "cm",
                                     .help = "height of a wave (at most the period)"}),
       bind<&WaveParams::spread>({.name = "spread", .type = T::Float, .default_value = 0.0,
                                  .min = 0.0, .max = 1.0, .unit = "waves",
                                  .help = "random phase spread per strand (seeded)"}),
       bind<&WaveParams::band_axis>({.name = "band_axis", .type = T::Vec3,
                                     .default_value = Vec{0, 1, 0},
                                     .help = "phase gradient over the roots' positions: crests "
                                             "line up across it (unit, or 0 for none)"}),
       bind<&WaveParams::root_blend>({.name = "root_blend", .type = T::Float,
                                      .default_value = 1.0, .min = 0.0, .unit = "cm",
                                      .help = "length over which the wave grows from the root"}),
       bind<&WaveParams::preserve_length>({.name = "preserve_length", .type = T::Bool,
                                           .default_value = true,
                                           .help = "cut the wavy strand at its original length"}),
       bind<&WaveParams::samples_per_period>({.name = "samples_per_period", .type = T::Int,
                                              .default_value = 12.0, .min = 4, .max = 1000,
                                              .help = "points per wave"}),
       bind<&WaveParams::max_points>({.name = "max_points", .type = T::Int,
                                      .default_value = 1024.0, .min = 2, .max = 100000,
                                      .help = "most points a waved strand may have"})}});
  return out;
}

}  // namespace

std::span<const ToolInfo> tools() {
  static const std::vector<ToolInfo> all = make_tools();
  return all;
}

const ToolInfo* find_tool(std::string_view id) {
  for (const ToolInfo& t : tools())
    if (t.id == id) return &t;
  return nullptr;
}

ParamValue param_value(const ParamDesc& d, const project::Params& params) {
  const auto it = params.find(std::string(d.name));
  return it == params.end() ? d.default_value : it->second;
}

bool param_relevant(const ParamDesc& d, const project::Params& params) {
  return project::relevant(d, [&](std::string_view key) -> std::optional<ParamValue> {
    const auto it = params.find(std::string(key));
    if (it != params.end()) return it->second;
    const ToolInfo* owner = nullptr;
    for (const ToolInfo& t : tools())
      for (const ParamDesc& p : t.params)
        if (&p == &d) owner = &t;
    if (!owner) return std::nullopt;
    const ParamDesc* k = project::find_param(owner->params, key);
    return k ? std::optional<ParamValue>(k->default_value) : std::nullopt;
  });
}

std::vector<project::ParamTable> parameter_tables() {
  std::vector<project::ParamTable> tables;
  for (const project::ParamGroup& g : project::document_groups())
    tables.push_back({std::string(g.title), std::string(g.path), std::string(g.help), g.params});
  for (const ToolInfo& t : tools())
    tables.push_back({"Styling: " + std::string(t.display_name),
                      fmt::format("styling[i].params, \"tool\": \"{}\"", t.id),
                      std::string(t.help) + (t.seeded ? " (seeded by the step's seed)" : ""),
                      t.params});
  return tables;
}

project::StylingStep new_step(std::string_view tool, const project::Selection& selection) {
  project::StylingStep st;
  st.tool = std::string(tool);
  st.selection = selection;
  if (const ToolInfo* t = find_tool(tool))
    for (const ParamDesc& d : t->params)
      if (param_relevant(d, st.params)) st.params[std::string(d.name)] = d.default_value;
  return st;
}

std::string check_params(const ToolInfo& tool, const project::Params& params,
                         const std::string& path) {
  // The first problem in table order (the message a user fixes first), then unknown keys.
  for (const ParamDesc& d : tool.params) {
    const auto it = params.find(std::string(d.name));
    if (it == params.end()) continue;
    const std::string problem = check_value(d, it->second, project::MessageStyle::Tool);
    if (!problem.empty()) return fmt::format("{}.{}: {}", path, d.name, problem);
  }
  for (const auto& entry : params) {
    if (project::find_param(tool.params, entry.first)) continue;
    std::string known;
    for (const ParamDesc& d : tool.params) known += fmt::format("{}{}", known.empty() ? "" : ", ", d.name);
    return fmt::format("{}.{}: unknown parameter of tool \"{}\"; it takes: {}", path, entry.first,
                       tool.id, known);
  }
  return "";
}

}  // namespace coif::styling
