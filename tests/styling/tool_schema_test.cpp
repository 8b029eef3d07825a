// The styling tools' tables (tool_schema.h) against the tools: the declared defaults are the
// parameter structs' own, every description binds its own member, every key a step could give
// before the tables existed is still taken, and a new step runs.
#include "coif/styling/tool_schema.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "coif/styling/styling_step.h"
#include "fixtures.h"
#include "support/param_values.h"

namespace coif::styling {
namespace {

using project::ParamDesc;
using project::ParamType;
using project::ParamValue;

/// The prepared step's parameter struct, for get_bound.
const void* params_of(const PreparedStep& p) {
  return std::visit([](const auto& x) -> const void* { return &x; }, p.call);
}

/// d's other value; from "0 = the median" into the range proper.
ParamValue other_value(const ParamDesc& d) {
  if (!d.zero_means.empty() && d.default_value == ParamValue(0.0))
    return d.type == ParamType::Int ? d.min : 0.5 * d.max;
  return test::other_value(d);
}

project::StylingStep step_of(const ToolInfo& t, project::Params params = {}) {
  project::StylingStep s;
  s.tool = std::string(t.id);
  s.params = std::move(params);
  return s;
}

TEST(ToolSchema, EveryToolIsDescribed) {
  std::set<std::string_view> ids;
  for (const ToolInfo& t : tools()) {
    EXPECT_TRUE(ids.insert(t.id).second) << t.id;
    EXPECT_FALSE(t.display_name.empty()) << t.id;
    EXPECT_FALSE(t.help.empty()) << t.id;
    EXPECT_EQ(find_tool(t.id), &t);
    std::set<std::string_view> names;
    for (const ParamDesc& d : t.params) {
      EXPECT_TRUE(names.insert(d.name).second) << t.id << "." << d.name << " twice";
      EXPECT_FALSE(d.help.empty()) << t.id << "." << d.name;
      EXPECT_EQ(check_value(d, d.default_value, project::MessageStyle::Tool), "") << t.id << "." << d.name;
      if (!d.when_key.empty()) {
        EXPECT_NE(project::find_param(t.params, d.when_key), nullptr);
      }
    }
  }
  // Every tool the stage runs is in the list (styling_step.h's ToolCall).
  EXPECT_EQ(tools().size(), std::variant_size_v<ToolCall>);
  EXPECT_EQ(find_tool("comb"), nullptr);
}

// The keys each tool took before the tables (styling_step.h's list): existing projects use them.
TEST(ToolSchema, KeysOfExistingProjectsAreTaken) {
  const std::map<std::string, std::set<std::string>> keys = {
      {"cut", {"mode", "length", "plane_point", "plane_normal", "center", "radius", "feather"}},
      {"extend", {"length", "follow_field", "max_step"}},
      {"density", {"region", "uv_min", "uv_max", "uv_center", "uv_radius", "density", "length",
                   "points", "root_radius", "tip_radius"}},
      {"resample", {"points"}},
      {"wisps", {"k", "strength", "exponent", "feature_points", "iterations"}},
      {"perturb", {"force", "wind", "amplitude", "noise_scale", "noise_terms", "stiffness",
                   "max_angle"}},
      {"curl", {"model", "radius", "period", "radius_jitter", "period_jitter", "roller_radius",
                "stiffness", "min_period", "root_blend", "preserve_length", "samples_per_turn",
                "max_points"}},
      {"wave", {"period", "amplitude", "spread", "band_axis", "root_blend", "preserve_length",
                "samples_per_period", "max_points"}},
  };
  for (const auto& [tool, expected] : keys) {
    const ToolInfo* t = find_tool(tool);
    ASSERT_NE(t, nullptr) << tool;
    std::set<std::string> got;
    for (const ParamDesc& d : t->params) got.insert(std::string(d.name));
    EXPECT_EQ(got, expected) << tool;
  }
}

TEST(ToolSchema, DefaultsAreTheStructsDefaults) {
  for (const ToolInfo& t : tools()) {
    const auto prep = prepare_step(step_of(t), 0, 1);
    ASSERT_TRUE(prep) << t.id << ": " << prep.error().message;
    for (const ParamDesc& d : t.params)
      EXPECT_EQ(project::get_bound(d, params_of(*prep)), d.default_value)
          << t.id << "." << d.name << ": declared " << project::format_value(d.default_value)
          << ", the struct has " << project::format_value(project::get_bound(d, params_of(*prep)));
  }
}

TEST(ToolSchema, EachDescriptionBindsItsOwnMember) {
  for (const ToolInfo& t : tools())
    for (const ParamDesc& d : t.params) {
      const ParamValue v = other_value(d);
      const auto prep = prepare_step(step_of(t, {{std::string(d.name), v}}), 0, 1);
      ASSERT_TRUE(prep) << t.id << "." << d.name << " = " << project::format_value(v) << ": "
                        << prep.error().message;
      EXPECT_EQ(project::get_bound(d, params_of(*prep)), v) << t.id << "." << d.name;
      for (const ParamDesc& o : t.params) {
        if (&o == &d) continue;
        EXPECT_EQ(project::get_bound(o, params_of(*prep)), o.default_value)
            << "setting " << t.id << "." << d.name << " changed " << o.name;
      }
    }
}

TEST(ToolSchema, OutOfRangeNamesStepParameterAndRange) {
  for (const ToolInfo& t : tools())
    for (const ParamDesc& d : t.params) {
      if (d.type != ParamType::Int && d.type != ParamType::Float) continue;
      double bad;
      if (std::isfinite(d.min)) bad = d.min_open ? d.min : d.min - 1.0;
      else continue;
      if (bad == 0.0 && !d.zero_means.empty()) bad = -1.0;
      const auto prep = prepare_step(step_of(t, {{std::string(d.name), bad}}), 4, 1);
      ASSERT_FALSE(prep) << t.id << "." << d.name << " = " << bad << " was accepted";
      const std::string want = "styling[4].params." + std::string(d.name) + ": expected " +
                               (d.type == ParamType::Int ? "an integer " : "a number ") +
                               range_text(d, project::MessageStyle::Tool);
      EXPECT_EQ(prep.error().message.rfind(want, 0), 0u) << prep.error().message << "\nwant " << want;
    }
}

TEST(ToolSchema, NewStepsHoldEveryRelevantDefaultAndRun) {
  for (const ToolInfo& t : tools()) {
    const project::StylingStep st = new_step(t.id);
    EXPECT_EQ(st.tool, t.id);
    for (const ParamDesc& d : t.params) {
      EXPECT_EQ(st.params.count(std::string(d.name)) == 1, param_relevant(d, st.params))
          << t.id << "." << d.name;
      EXPECT_EQ(param_value(d, st.params), d.default_value);
    }
    EXPECT_EQ(check_params(t, st.params, "styling[0].params"), "") << t.id;
    ASSERT_TRUE(prepare_step(st, 0, 1)) << t.id;
  }
  // The ones that need no head, field or volume run on plain strands.
  for (const char* id : {"cut", "resample", "wisps", "curl", "wave"}) {
    Strands s = test::hanging_strands(30, 12);
    ASSERT_TRUE(apply_styling_step(s, new_step(id), 0, ToolContext{})) << id;
    EXPECT_TRUE(validate(s)) << id;
  }
  // A cut's plane parameters show only in plane mode.
  project::StylingStep cut = new_step("cut");
  const ParamDesc* normal = project::find_param(find_tool("cut")->params, "plane_normal");
  EXPECT_FALSE(param_relevant(*normal, cut.params));
  cut.params["mode"] = std::string("plane");
  EXPECT_TRUE(param_relevant(*normal, cut.params));
  EXPECT_EQ(new_step("comb").params.size(), 0u);
}

TEST(ToolSchema, CheckParamsNamesTheKey) {
  const ToolInfo& wisps = *find_tool("wisps");
  EXPECT_EQ(check_params(wisps, {{"k", 0.5}}, "styling[2].params"),
            "styling[2].params.k: expected an integer >= 1, found 0.5");
  EXPECT_EQ(check_params(wisps, {{"strength", std::string("a lot")}}, "p"),
            "p.strength: expected a number >= 0 and <= 1, found \"a lot\"");
  EXPECT_EQ(check_params(wisps, {{"kk", 3.0}}, "p"),
            "p.kk: unknown parameter of tool \"wisps\"; it takes: k, strength, exponent, "
            "feature_points, iterations");
  const ToolInfo& density = *find_tool("density");
  EXPECT_EQ(check_params(density, {{"points", 0.0}}, "p"), "") << "0 = the median";
  EXPECT_EQ(check_params(density, {{"points", 1.0}}, "p"),
            "p.points: expected an integer in [2, 100000] (or 0: the median of the region's "
            "strands), found 1");
}

// The user guide's parameter reference is `coif params --markdown`: regenerate it when a table
// changes (the guide's section lies between the BEGIN/END markers, headings one level down).
TEST(ToolSchema, TheGuidesReferenceIsCurrent) {
  std::ifstream in(std::string(COIF_SOURCE_DIR) + "/docs/user-guide.md");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string guide = text.str();
  const std::string begin = "<!-- BEGIN coif params --markdown -->\n";
  const std::string end = "\n<!-- END coif params --markdown -->";
  const auto a = guide.find(begin), b = guide.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string tables = project::markdown_reference(parameter_tables());
  std::string md;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    if ((i == 0 || tables[i - 1] == '\n') && tables.compare(i, 4, "### ") == 0) md += '#';
    md += tables[i];
  }
  while (!md.empty() && md.back() == '\n') md.pop_back();
  EXPECT_EQ(guide.substr(a + begin.size(), b - a - begin.size()), md)
      << "docs/user-guide.md is out of date: replace its reference with `coif params --markdown` "
         "(headings one level down)";
}

}  // namespace
}  // namespace coif::styling
