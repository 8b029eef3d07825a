// The document's parameter tables (param_schema.h) against the structs they bind and the file
// format: every parameter round-trips, out-of-range values name their path and range, the
// declared defaults are the structs' defaults, and SetParameter is one undoable edit.
#include "coif/project/param_schema.h"

#include <set>

#include <gtest/gtest.h>

#include "coif/project/dirty.h"
#include "coif/project/history.h"
#include "coif/project/project_io.h"
#include "support/param_values.h"
#include "test_util.h"

namespace coif::project {
namespace {

using test::Json;
using coif::test::other_value;

/// A document where `d` is relevant (its when_key set to the first value that makes it so).
Document document_for(const ParamGroup& g, const ParamDesc& d) {
  Document doc;
  if (!d.when_key.empty()) {
    const Status s = set_param(doc, std::string(g.path) + "." + std::string(d.when_key),
                               std::string(d.when_values.front()));
    EXPECT_TRUE(s) << s.error().message;
  }
  return doc;
}

std::string path_of(const ParamGroup& g, const ParamDesc& d) {
  return std::string(g.path) + "." + std::string(d.name);
}

TEST(ParamSchema, TablesAreComplete) {
  std::set<std::string> paths;
  for (const ParamGroup& g : document_groups()) {
    EXPECT_FALSE(g.title.empty()) << g.path;
    EXPECT_NE(g.locate, nullptr) << g.path;
    for (const ParamDesc& d : g.params) {
      const std::string p = path_of(g, d);
      EXPECT_TRUE(paths.insert(p).second) << p << " is declared twice";
      EXPECT_FALSE(d.help.empty()) << p << " has no help";
      EXPECT_NE(d.get, nullptr) << p;
      EXPECT_NE(d.set, nullptr) << p;
      const bool numeric = d.type == ParamType::Int || d.type == ParamType::Float ||
                           d.type == ParamType::Vec3 || d.type == ParamType::Color ||
                           d.type == ParamType::FloatList;
      if (numeric) {
        EXPECT_FALSE(d.what.empty()) << p << ": messages need a noun";
      }
      if (d.type == ParamType::Enum) {
        EXPECT_GE(d.options.size(), 2u) << p;
      }
      EXPECT_EQ(check_value(d, d.default_value, MessageStyle::Document), "") << p;
      if (!d.when_key.empty()) {
        const ParamDesc* k = find_param(g.params, d.when_key);
        ASSERT_NE(k, nullptr) << p << " depends on an unknown key";
        EXPECT_LT(k - g.params.data(), &d - g.params.data()) << p << ": its when_key must come first";
      }
      EXPECT_EQ(find_document_param(p).desc, &d);
    }
  }
  // Every stage parameter struct of document.h is described.
  for (const char* p : {"parameters.sketch.thickness", "parameters.imaging.scales",
                        "parameters.field.solver", "parameters.growth.length_jitter",
                        "parameters.render.hair_color", "parameters.render.key_light.intensity",
                        "parameters.render.fill_light.position", "volume.cell_size",
                        "volume.bounds.margin", "volume.hull.enabled"})
    EXPECT_NE(find_document_param(p).desc, nullptr) << p;
}

TEST(ParamSchema, DefaultsAreTheStructsDefaults) {
  const Document doc;
  for (const ParamGroup& g : document_groups())
    for (const ParamDesc& d : g.params)
      EXPECT_EQ(get_bound(d, g.clocate(doc)), d.default_value)
          << path_of(g, d) << ": declared " << format_value(d.default_value) << ", struct has "
          << format_value(get_bound(d, g.clocate(doc)));
}

TEST(ParamSchema, EveryParameterRoundTrips) {
  for (const ParamGroup& g : document_groups())
    for (const ParamDesc& d : g.params) {
      const std::string p = path_of(g, d);
      Document doc = document_for(g, d);
      const ParamValue v = other_value(d);
      ASSERT_TRUE(set_param(doc, p, v)) << p;
      ASSERT_EQ(*get_param(doc, p), v) << p;
      const auto back = parse_project(to_json(doc), "rt.coif", {});
      ASSERT_TRUE(back) << p << ": " << back.error().message;
      EXPECT_EQ(*get_param(*back, p), v) << p << " wrote " << format_value(v) << ", read "
                                         << format_value(*get_param(*back, p));
      EXPECT_TRUE(*back == doc) << p << ": the rest of the document changed";
    }
}

/// `path` ("a.b.c") in the JSON, created as needed.
Json& at_path(Json& j, const std::string& path) {
  Json* cur = &j;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    cur = &(*cur)[path.substr(start, dot == std::string::npos ? std::string::npos : dot - start)];
    if (dot == std::string::npos) return *cur;
    start = dot + 1;
  }
}

TEST(ParamSchema, OutOfRangeNamesPathAndRange) {
  int tested = 0;
  for (const ParamGroup& g : document_groups())
    for (const ParamDesc& d : g.params) {
      const bool scalar = d.type == ParamType::Int || d.type == ParamType::Float;
      const bool vector = d.type == ParamType::Vec2 || d.type == ParamType::Vec3 ||
                          d.type == ParamType::Color;
      if (!scalar && !vector) continue;
      double bad = 0;
      if (std::isfinite(d.max)) bad = d.max_open ? d.max : d.max + 1.0;
      else if (std::isfinite(d.min)) bad = d.min_open ? d.min : d.min - 1.0;
      else continue;
      const std::string p = path_of(g, d);
      Json j = Json::parse(to_json(document_for(g, d)));
      if (scalar) {
        at_path(j, p) = bad;
      } else {
        std::vector<double> a = std::get<std::vector<double>>(d.default_value);
        a.back() = bad;
        at_path(j, p) = a;
      }
      const auto r = parse_project(j.dump(), "bad.coif", {});
      ASSERT_FALSE(r) << p << " = " << bad << " was accepted";
      const std::string& m = r.error().message;
      EXPECT_EQ(m.rfind("bad.coif: " + p + ": expected ", 0), 0u) << m;
      EXPECT_NE(m.find(range_text(d, MessageStyle::Document)), std::string::npos)
          << m << "\nshould give the range " << range_text(d, MessageStyle::Document);
      ++tested;
    }
  EXPECT_GE(tested, 15);

  // A list's count and its elements.
  Json j = test::sample_json();
  j["parameters"]["imaging"]["scales"] = Json::array({1, 2, 3, 4, 5, 6, 7, 8, 9});
  auto r = parse_project(j.dump(), "bad.coif", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "bad.coif: parameters.imaging.scales: expected 1 to 8 scales, found 9");
  j["parameters"]["imaging"]["scales"] = Json::array({1, 100});
  r = parse_project(j.dump(), "bad.coif", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "bad.coif: parameters.imaging.scales[1]: expected a scale greater "
                               "than 0 and at most 64 px, found 100");
}

TEST(ParamSchema, IrrelevantKeysAreKeptNotRead) {
  // Auto bounds do not read min/max: they stay as unknown keys and are written back.
  Json j = test::sample_json();
  j["volume"]["bounds"] = Json::object({{"mode", "auto"}, {"margin", 3.0}, {"min", {1, 2, 3}}});
  const auto d = parse_project(j.dump(), "b.coif", {});
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->volume.bounds.min, glm::dvec3(-20.0));
  EXPECT_EQ(d->volume.bounds.extras.at("min"), "[1,2,3]");
  EXPECT_EQ(Json::parse(to_json(*d))["volume"]["bounds"]["min"], Json::parse("[1,2,3]"));
  // Explicit bounds require both corners.
  j["volume"]["bounds"] = Json::object({{"mode", "explicit"}, {"min", {1, 2, 3}}});
  const auto e = parse_project(j.dump(), "b.coif", {});
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().message, "b.coif: volume.bounds.max: required key missing: expected [x, y, z]");
}

TEST(ParamSchema, SetParameterIsOneCheckedUndoStep) {
  Document doc;
  History h;
  const Command c = SetParameter{"parameters.growth.length", 30.0};
  EXPECT_EQ(dirty_stages(c), from_stage(Stage::Growth));
  EXPECT_EQ(dirty_stages(SetParameter{"volume.hull.margin", 1.0}), from_stage(Stage::Sketch));
  EXPECT_EQ(dirty_stages(SetParameter{"parameters.render.hair_color", std::vector<double>{0, 0, 0}}),
            stage_bit(Stage::Render));
  ASSERT_TRUE(h.apply(doc, c));
  ASSERT_TRUE(h.apply(doc, SetParameter{"parameters.growth.length", 31.0}));
  EXPECT_EQ(doc.parameters.growth.length, 31.0);
  EXPECT_EQ(h.undo_count(), 1u) << "consecutive sets of one parameter merge";
  h.seal();
  ASSERT_TRUE(h.apply(doc, SetParameter{"parameters.field.solver", std::string("jacobi")}));
  EXPECT_EQ(doc.parameters.field.solver, SolverKind::Jacobi);
  EXPECT_EQ(h.undo_count(), 2u);
  h.undo(doc);
  h.undo(doc);
  EXPECT_TRUE(doc == Document{});

  const Status bad = h.apply(doc, SetParameter{"parameters.growth.length", -2.0});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("parameters.growth.length: expected a length greater than 0 "
                                     "and at most 500 cm, found -2"), std::string::npos)
      << bad.error().message;
  const Status unknown = h.apply(doc, SetParameter{"parameters.growth.lenght", 2.0});
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("parameters.growth.lenght: no such parameter"),
            std::string::npos);
  const Status type = h.apply(doc, SetParameter{"parameters.field.solver", std::string("cg")});
  ASSERT_FALSE(type);
  EXPECT_NE(type.error().message.find("expected \"multigrid\" or \"jacobi\", found \"cg\""),
            std::string::npos) << type.error().message;
  EXPECT_TRUE(doc == Document{});
}

TEST(ParamSchema, MarkdownListsEveryParameter) {
  std::vector<ParamTable> tables;
  for (const ParamGroup& g : document_groups())
    tables.push_back({std::string(g.title), std::string(g.path), std::string(g.help), g.params});
  const std::string md = markdown_reference(tables);
  for (const ParamGroup& g : document_groups())
    for (const ParamDesc& d : g.params)
      EXPECT_NE(md.find("| `" + std::string(d.name) + "` |"), std::string::npos) << d.name;
  EXPECT_NE(md.find("| `length` | float | `25` | > 0 and <= 500 | cm |"), std::string::npos) << md;
}

}  // namespace
}  // namespace coif::project
