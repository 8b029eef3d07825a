// project_io.h: round trips, unknown keys, versions and migration, and every kind of bad input.
#include "coif/project/project_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "coif/core/log.h"
#include "test_util.h"

namespace coif::project {
namespace {

using test::Json;
using test::sample_document;
using test::sample_json;

/// Parses JSON that must be refused and returns the message.
std::string error_of(const Json& j, std::string_view source = "bad.coif") {
  auto r = parse_project(j.dump(2), source);
  EXPECT_FALSE(r) << "accepted:\n" << j.dump(2);
  return r ? std::string() : r.error().message;
}
std::string error_of_text(const std::string& text, std::string_view source = "bad.coif") {
  auto r = parse_project(text, source);
  EXPECT_FALSE(r) << "accepted:\n" << text;
  return r ? std::string() : r.error().message;
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(ProjectIo, RoundTripKeepsEveryField) {
  const Document d = sample_document();
  ASSERT_TRUE(validate(d)) << validate(d).error().message;
  const std::string first = to_json(d);
  auto back = parse_project(first);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(*back == d);
  EXPECT_EQ(to_json(*back), first);  // same document, same bytes
}

TEST(ProjectIo, DefaultDocumentRoundTrips) {
  const Document d;
  auto back = parse_project(to_json(d));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(*back == d);
}

TEST(ProjectIo, MinimalFileGetsDefaults) {
  auto d = parse_project(R"({"format": "coif-project", "version": "1.0"})");
  ASSERT_TRUE(d) << d.error().message;
  const Document defaults;
  EXPECT_TRUE(*d == defaults);
  EXPECT_EQ(d->volume.cell_size, 1.0);
  EXPECT_EQ(d->parameters.field.solver, SolverKind::Multigrid);
}

TEST(ProjectIo, OutputIsPrettyPrintedWithTwoSpaces) {
  const std::string text = to_json(sample_document());
  EXPECT_EQ(text.rfind("{\n  \"format\": \"coif-project\",\n  \"version\": \"1.0\",\n", 0), 0u)
      << text.substr(0, 80);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\n      \"photo\": \"front.png\""), std::string::npos);
  // Points stay on one line each.
  EXPECT_NE(text.find("[380.5, 190.25]"), std::string::npos);
  EXPECT_EQ(text.find('\t'), std::string::npos);
}

TEST(ProjectIo, DoublesRoundTripExactly) {
  Document d = sample_document();
  d.views[0].strokes[0].points[1] = {0.1 + 0.2, 1e-300};
  d.views[0].alignment.translation = {std::nextafter(1.0, 2.0), -12345.6789012345678};
  auto back = parse_project(to_json(d));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->views[0].strokes[0].points[1], d.views[0].strokes[0].points[1]);
  EXPECT_EQ(back->views[0].alignment.translation, d.views[0].alignment.translation);
}

TEST(ProjectIo, UnknownKeysSurviveAtEveryLevel) {
  Json j = sample_json();
  j["from_the_future"] = {{"a", 1}, {"b", {true, nullptr}}};
  j["views"][0]["camera"] = "iphone";
  j["views"][0]["alignment"]["skew"] = 0.01;
  j["views"][0]["strokes"][1]["color"] = {1, 0, 0};
  j["views"][0]["strokes"][0]["depths"][0]["confidence"] = 0.5;
  j["surfaces"][0]["strokes"][0]["note"] = "first";
  j["parameters"]["field"]["omega"] = 1.2;
  j["parameters"]["render"]["key_light"]["shadow"] = {{"bias", 0.01}};
  j["volume"]["edits"][0]["author"] = "me";
  j["styling"][1]["selection"]["falloff"] = 2;
  j["seeds"]["render"] = 99;
  j["views"][0]["mask"]["preview"] = true;
  j["views"][0]["mask"]["edits"][1]["pressure"] = 0.5;
  j["volume"]["hull"]["soft"] = "yes";

  auto d = parse_project(j.dump());
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->extras.at("from_the_future"), R"({"a":1,"b":[true,null]})");
  EXPECT_EQ(d->views[0].extras.at("camera"), R"("iphone")");
  EXPECT_EQ(d->views[0].strokes[1].extras.at("color"), "[1,0,0]");
  EXPECT_EQ(d->parameters.render.key_light.extras.at("shadow"), R"({"bias":0.01})");
  EXPECT_EQ(d->styling[1].selection.extras.at("falloff"), "2");

  const std::string saved = to_json(*d);
  auto again = parse_project(saved);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_TRUE(*again == *d);
  EXPECT_EQ(to_json(*again), saved);
  // Every unknown key written back where it was.
  const Json out = Json::parse(saved);
  EXPECT_EQ(out["from_the_future"], j["from_the_future"]);
  EXPECT_EQ(out["views"][0]["alignment"]["skew"], 0.01);
  EXPECT_EQ(out["views"][0]["strokes"][0]["depths"][0]["confidence"], 0.5);
  EXPECT_EQ(out["surfaces"][0]["strokes"][0]["note"], "first");
  EXPECT_EQ(out["parameters"]["field"]["omega"], 1.2);
  EXPECT_EQ(out["volume"]["edits"][0]["author"], "me");
  EXPECT_EQ(out["seeds"]["render"], 99);
  EXPECT_EQ(out["views"][0]["mask"]["preview"], true);
  EXPECT_EQ(out["views"][0]["mask"]["edits"][1]["pressure"], 0.5);
  EXPECT_EQ(out["volume"]["hull"]["soft"], "yes");
}

TEST(ProjectIo, ParamsKeepTheirTypes) {
  auto d = parse_project(to_json(sample_document()));
  ASSERT_TRUE(d);
  const Params& p = d->templates[0].params;
  EXPECT_EQ(std::get<double>(p.at("radius")), 4.5);
  EXPECT_EQ(std::get<bool>(p.at("flip")), true);
  EXPECT_EQ(std::get<std::string>(p.at("style")), "tight");
  EXPECT_EQ(std::get<std::vector<double>>(p.at("profile")), (std::vector<double>{0, 0.5, 1}));
  // Whole numbers are written as integers.
  EXPECT_NE(to_json(*d).find("\"turns\": 3\n"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Versions

TEST(ProjectIo, NewerMajorVersionIsRefused) {
  Json j = sample_json();
  j["version"] = "2.1";
  EXPECT_EQ(error_of(j),
            "bad.coif: version: written by a newer Coif (format 2.x); this build reads 1.x: "
            "update Coif");
}

TEST(ProjectIo, NewerMinorVersionLoadsWithAWarning) {
  Json j = sample_json();
  j["version"] = "1.7";
  j["new_feature"] = {{"enabled", true}};
  log::ScopedCapture capture;
  std::vector<Problem> warnings;
  auto d = parse_project(j.dump(), "new.coif", {}, &warnings);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(capture.count(log::Level::Warning), 1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].message.find("format 1.7"), std::string::npos) << warnings[0].message;
  EXPECT_NE(capture.text().find("new.coif: version: written by a newer Coif"), std::string::npos)
      << capture.text();
  EXPECT_EQ(d->extras.at("new_feature"), R"({"enabled":true})");
  // Saving writes the version this build knows, with the unknown key kept.
  const Json out = Json::parse(to_json(*d));
  EXPECT_EQ(out["version"], "1.0");
  EXPECT_EQ(out["new_feature"]["enabled"], true);
}

TEST(ProjectIo, BadVersionStrings) {
  for (const Json& v : {Json(1.0), Json("1"), Json("one.two"), Json("1.0.3"), Json("")}) {
    Json j = sample_json();
    j["version"] = v;
    const std::string e = error_of(j);
    EXPECT_EQ(e.rfind("bad.coif: version: expected a \"MAJOR.MINOR\" string such as \"1.0\"", 0),
              0u) << e;
  }
}

TEST(ProjectIo, MigratesFormat09) {
  const std::string v09 = R"({
    "format": "coif-project",
    "version": "0.9",
    "seed": 77,
    "cell_size": 0.5,
    "photos": [
      {"file": "front.jpg", "side": "front",
       "align": {"scale": 0.05, "rotation": 0.5, "translation": [-10, 12]},
       "strokes": [{"ctrl": [[1, 2], [3, 4], [5, 6]], "kind": "catmull-rom"}]},
      {"file": "back.jpg", "side": "back", "strokes": []}
    ],
    "surfaces": [],
    "parameters": {"growth": {"strand_count": 5000}}
  })";
  log::ScopedCapture capture;
  auto d = parse_project(v09, "old.coif");
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(capture.count(log::Level::Warning), 1);
  EXPECT_NE(capture.text().find("format 0.9 migrated to 1.0"), std::string::npos);
  ASSERT_EQ(d->views.size(), 2u);
  EXPECT_EQ(d->views[0].photo, "front.jpg");
  EXPECT_EQ(d->views[1].side, ViewSide::Back);
  EXPECT_NEAR(d->views[0].alignment.rotation, 0.5 * 180.0 / M_PI, 1e-12);  // radians -> degrees
  EXPECT_EQ(d->views[0].alignment.scale, 0.05);
  ASSERT_EQ(d->views[0].strokes.size(), 1u);
  EXPECT_EQ(d->views[0].strokes[0].points[2], glm::dvec2(5, 6));
  EXPECT_EQ(d->views[0].strokes[0].kind, SplineKind::CatmullRom);
  EXPECT_EQ(d->seeds.project, 77u);
  EXPECT_EQ(d->volume.cell_size, 0.5);
  EXPECT_EQ(d->parameters.growth.strand_count, 5000);
  EXPECT_TRUE(d->extras.empty());  // every old key was renamed, none left over
  const Json out = Json::parse(to_json(*d));
  EXPECT_EQ(out["version"], "1.0");
  EXPECT_TRUE(out.contains("views"));
  EXPECT_FALSE(out.contains("photos"));
}

TEST(ProjectIo, ErrorsInA09FileUseItsOwnNames) {
  const std::string v09 = R"({"format": "coif-project", "version": "0.9",
    "photos": [{"file": "f.jpg", "side": "front", "strokes": [{"ctrl": [[1, 2], "x"]}]}]})";
  EXPECT_EQ(error_of_text(v09),
            "bad.coif: photos[0].strokes[0].ctrl[1]: expected [x, y] (numbers), found the string "
            "\"x\"");
  const std::string missing = R"({"format": "coif-project", "version": "0.9",
    "photos": [{"side": "front"}]})";
  EXPECT_NE(error_of_text(missing).find("photos[0].file: required key missing"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Bad input: syntax

TEST(ProjectIo, TruncatedJsonReportsLineAndColumn) {
  const std::string full = to_json(sample_document());
  const std::string cut = full.substr(0, full.find("\"strokes\""));  // mid-way through views[0]
  const int lines = static_cast<int>(std::count(cut.begin(), cut.end(), '\n')) + 1;
  const std::string e = error_of_text(cut, "cut.coif");
  EXPECT_EQ(e.rfind(fmt::format("cut.coif: line {}, column ", lines), 0), 0u) << e;
  EXPECT_NE(e.find("invalid JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST(ProjectIo, SyntaxErrorInTheMiddle) {
  const std::string text = "{\n  \"format\": \"coif-project\",\n  \"version\": \"1.0\"\n  \"name\": \"x\"\n}\n";
  const std::string e = error_of_text(text);
  EXPECT_EQ(e.rfind("bad.coif: line 4, column 8: invalid JSON: syntax error", 0), 0u) << e;
  EXPECT_EQ(e.find("truncated"), std::string::npos) << e;
}

TEST(ProjectIo, EmptyFileAndNonObjects) {
  EXPECT_NE(error_of_text("").find("the file is empty"), std::string::npos);
  EXPECT_EQ(error_of_text("[1, 2]"),
            "bad.coif: expected a JSON object {...} at the top level of a Coif project, found an "
            "array of 2 elements");
  EXPECT_NE(error_of_text(R"({"format": "coif-project", "version": "1.0", "name": 1e400})")
                .find("number overflow"), std::string::npos);
}

TEST(ProjectIo, FormatKeyIsChecked) {
  Json j = sample_json();
  j.erase("format");
  EXPECT_EQ(error_of(j), "bad.coif: format: required key missing: expected \"coif-project\" (is "
                         "this a Coif project file?)");
  j["format"] = "gltf";
  EXPECT_EQ(error_of(j), "bad.coif: format: expected \"coif-project\", found the string \"gltf\" "
                         "(is this a Coif project file?)");
  j = sample_json();
  j.erase("version");
  EXPECT_NE(error_of(j).find("version: required key missing"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Bad input: types, required keys, enums

TEST(ProjectIo, WrongTypesNameThePathAndWhatWasFound) {
  struct Case {
    std::function<void(Json&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[](Json& j) { j["views"][1]["strokes"][0]["points"][0] = "12"; },
       "views[1].strokes[0].points[0]: expected [x, y] (numbers), found the string \"12\""},
      {[](Json& j) { j["views"][0]["strokes"][1]["points"][1] = {1, 2, 3}; },
       "views[0].strokes[1].points[1]: expected [x, y] (numbers), found an array of 3 elements"},
      {[](Json& j) { j["views"][0]["strokes"][1]["points"][1] = {1, "2"}; },
       "views[0].strokes[1].points[1]: expected [x, y] (numbers), found an array whose element "
       "1 is the string \"2\""},
      {[](Json& j) { j["views"][0]["strokes"][0]["snap"] = 1; },
       "views[0].strokes[0].snap: expected true or false, found 1"},
      {[](Json& j) { j["volume"]["cell_size"] = "big"; },
       "volume.cell_size: expected a number, found the string \"big\""},
      {[](Json& j) { j["views"] = {{"photo", "a.png"}}; },
       "views: expected an array of views, found an object"},
      {[](Json& j) { j["views"][1] = "left.png"; },
       "views[1]: expected an object, found the string \"left.png\""},
      {[](Json& j) { j["parameters"]["render"]["hair_color"] = {0.1, 0.2}; },
       "parameters.render.hair_color: expected [r, g, b] (numbers), found an array of 2 elements"},
      {[](Json& j) { j["seeds"]["project"] = -3; },
       "seeds.project: expected a seed, a whole number from 0 to 18446744073709551615, found -3"},
      {[](Json& j) { j["styling"][0]["params"]["length"] = {{"cm", 20}}; },
       "styling[0].params.length: expected a number, true/false, a string or an array of "
       "numbers, found an object"},
      {[](Json& j) { j["surfaces"][0]["strokes"][0]["view"] = 0.5; },
       "surfaces[0].strokes[0].view: expected an index, a whole number from 0 to 1000000000, "
       "found 0.5"},
      {[](Json& j) { j["name"] = nullptr; }, "name: expected a string, found null"},
      {[](Json& j) { j["views"][0]["mask"] = "auto"; },
       "views[0].mask: expected an object, found the string \"auto\""},
      {[](Json& j) { j["views"][0]["mask"]["edits"][0]["points"][0] = 5; },
       "views[0].mask.edits[0].points[0]: expected [x, y] (numbers), found 5"},
      {[](Json& j) { j["volume"]["hull"]["enabled"] = "yes"; },
       "volume.hull.enabled: expected true or false, found the string \"yes\""},
  };
  for (const Case& c : cases) {
    Json j = sample_json();
    c.edit(j);
    EXPECT_EQ(error_of(j), "bad.coif: " + c.message);
  }
}

TEST(ProjectIo, MissingRequiredKeys) {
  Json j = sample_json();
  j["views"][0].erase("photo");
  EXPECT_EQ(error_of(j), "bad.coif: views[0].photo: required key missing: expected the photo's "
                         "path, relative to the project file");
  j = sample_json();
  j["views"][1]["strokes"][0].erase("points");
  EXPECT_EQ(error_of(j), "bad.coif: views[1].strokes[0].points: required key missing: expected "
                         "an array of [x, y] control points in photo pixels");
  j = sample_json();
  j["styling"][2].erase("tool");
  EXPECT_NE(error_of(j).find("styling[2].tool: required key missing"), std::string::npos);
  j = sample_json();
  j["head"].erase("scalp");
  EXPECT_NE(error_of(j).find("head.scalp: required key missing for a head of kind \"mesh\""),
            std::string::npos);
  j = sample_json();
  j["volume"]["bounds"].erase("max");
  EXPECT_EQ(error_of(j), "bad.coif: volume.bounds.max: required key missing: expected [x, y, z]");
}

TEST(ProjectIo, MaskAndHullKeys) {
  // Files written before masks existed get the defaults: auto masks, the hull on.
  auto d = parse_project(R"({"format": "coif-project", "version": "1.0",
      "views": [{"photo": "f.png", "side": "front"}], "volume": {"cell_size": 1.0}})");
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->views[0].mask.source, MaskSource::Auto);
  EXPECT_TRUE(d->views[0].mask.edits.empty());
  EXPECT_TRUE(d->volume.hull.enabled);
  // 0.7 cm since the fidelity suite's diagnosis (issue #12): 2 cm let the hull stand 2 cm
  // outside the photos' outline.
  EXPECT_EQ(d->volume.hull.margin, 0.7);
  // A stroke's mode and radius default; its points are required.
  auto e = parse_project(R"({"format": "coif-project", "version": "1.0",
      "views": [{"photo": "f.png", "side": "front",
                 "mask": {"source": "alpha", "edits": [{"points": [[1, 2]]}]}}]})");
  ASSERT_TRUE(e) << e.error().message;
  EXPECT_EQ(e->views[0].mask.source, MaskSource::Alpha);
  ASSERT_EQ(e->views[0].mask.edits.size(), 1u);
  EXPECT_EQ(e->views[0].mask.edits[0].mode, MaskEditMode::Add);
  EXPECT_EQ(e->views[0].mask.edits[0].radius, 10.0);
  Json j = sample_json();
  j["views"][0]["mask"]["edits"][0].erase("points");
  EXPECT_EQ(error_of(j), "bad.coif: views[0].mask.edits[0].points: required key missing: "
                         "expected an array of [x, y] brush positions in photo pixels");
  j = sample_json();
  j["views"][0]["mask"]["source"] = "grabcut";
  EXPECT_EQ(error_of(j), "bad.coif: views[0].mask.source: expected \"auto\", \"alpha\", "
                         "\"segment\" or \"none\", found the string \"grabcut\"");
  j = sample_json();
  j["views"][0]["mask"]["edits"][1]["mode"] = "erase";
  EXPECT_EQ(error_of(j), "bad.coif: views[0].mask.edits[1].mode: expected \"add\" or "
                         "\"remove\", found the string \"erase\"");
}

TEST(ProjectIo, UnknownEnumValues) {
  Json j = sample_json();
  j["views"][0]["side"] = "top";
  EXPECT_EQ(error_of(j), "bad.coif: views[0].side: expected \"front\", \"back\", \"left\", "
                         "\"right\" or \"other\", found the string \"top\"");
  j = sample_json();
  j["views"][0]["strokes"][0]["kind"] = "bezier";
  EXPECT_EQ(error_of(j), "bad.coif: views[0].strokes[0].kind: expected \"hermite\" or "
                         "\"catmull-rom\", found the string \"bezier\"");
  j = sample_json();
  j["views"][0]["strokes"][0]["kind"] = "catmullrom";
  EXPECT_NE(error_of(j).find("did you mean \"catmull-rom\"?"), std::string::npos);
  j = sample_json();
  j["parameters"]["field"]["solver"] = "cholesky";
  EXPECT_NE(error_of(j).find("parameters.field.solver: expected \"multigrid\" or \"jacobi\""),
            std::string::npos);
  j = sample_json();
  j["volume"]["edits"][3]["op"] = "select_cylinder";
  EXPECT_NE(error_of(j).find("volume.edits[3].op: expected \"select_box\""), std::string::npos);
  j = sample_json();
  j["parameters"]["growth"]["sampling"] = "poisson";
  EXPECT_NE(error_of(j).find("parameters.growth.sampling"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Bad input: values

TEST(ProjectIo, OutOfRangeValues) {
  struct Case {
    std::function<void(Json&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[](Json& j) { j["volume"]["cell_size"] = -1.0; },
       "volume.cell_size: expected a cell size from 0.05 to 50 cm, found -1"},
      {[](Json& j) { j["volume"]["cell_size"] = 0.0; },
       "volume.cell_size: expected a cell size from 0.05 to 50 cm, found 0"},
      {[](Json& j) { j["parameters"]["growth"]["strand_count"] = 0; },
       "parameters.growth.strand_count: expected a strand count, a whole number from 1 to "
       "2000000, found 0"},
      {[](Json& j) { j["parameters"]["growth"]["strand_count"] = 1e12; },
       "parameters.growth.strand_count: expected a strand count, a whole number from 1 to "
       "2000000, found 1000000000000"},
      {[](Json& j) { j["parameters"]["growth"]["strand_count"] = 2.5; },
       "parameters.growth.strand_count: expected a strand count, a whole number from 1 to "
       "2000000, found 2.5"},
      {[](Json& j) { j["parameters"]["growth"]["points_per_strand"] = 1; },
       "parameters.growth.points_per_strand: expected a number of points per strand, a whole "
       "number from 2 to 1000, found 1"},
      {[](Json& j) { j["parameters"]["growth"]["length"] = -35; },
       "parameters.growth.length: expected a length greater than 0 and at most 500 cm, found -35"},
      {[](Json& j) { j["parameters"]["field"]["tolerance"] = 1.0; },
       "parameters.field.tolerance: expected a tolerance between 0 and 1 (both excluded), "
       "found 1"},
      {[](Json& j) { j["views"][0]["alignment"]["scale"] = 0; },
       "views[0].alignment.scale: expected a scale greater than 0 and at most 1000000 cm per "
       "pixel, found 0"},
      {[](Json& j) { j["parameters"]["render"]["hair_color"] = {0.1, 1.5, 0.2}; },
       "parameters.render.hair_color: expected [r, g, b] with every element from 0 to 1, found "
       "[0.1, 1.5, 0.2]"},
      {[](Json& j) { j["views"][0]["strokes"][1]["points"] = {{1, 2}}; },
       "views[0].strokes[1].points: expected 2 to 10000 control points, found 1"},
      {[](Json& j) { j["views"][0]["alignment"]["landmarks"].erase(1); },
       "views[0].alignment.landmarks: expected none or 2 to 4 landmark pairs, found 1"},
      {[](Json& j) { j["surfaces"][0]["strokes"][1]["stroke"] = 99; },
       "surfaces[0].strokes[1].stroke: expected a stroke index of view 0 from 0 to 1, found 99"},
      {[](Json& j) { j["surfaces"][0]["strokes"][2]["view"] = 5; },
       "surfaces[0].strokes[2].view: expected a view index from 0 to 1, found 5"},
      {[](Json& j) { j["surfaces"][0]["strokes"][1] = {{"view", 0}, {"stroke", 0}}; },
       "surfaces[0].strokes[1]: stroke 0 of view 0 is listed twice; remove the duplicate"},
      {[](Json& j) { j["views"][0]["strokes"][0]["depths"][0]["view"] = 0; },
       "views[0].strokes[0].depths[0].view: expected another view than the stroke's own (depth "
       "cannot be seen in view 0), found 0"},
      {[](Json& j) { j["views"][0]["strokes"][0]["depths"][1]["point"] = 9; },
       "views[0].strokes[0].depths[1].point: expected a control point index from 0 to 3, found 9"},
      {[](Json& j) { j["volume"]["bounds"]["min"] = {20, -30, -15}; },
       "volume.bounds.max: expected max > min on every axis, found min [20, -30, -15] and max "
       "[15, 15, 15]; swap the values that are the wrong way round"},
      {[](Json& j) { j["volume"]["cell_size"] = 0.05; j["volume"]["bounds"]["max"] = {100, 100, 100}; },
       "volume.cell_size: 0.05 cm cells over the explicit bounds make 2300x2600x2300 = 1.38e+10 "
       "cells, more than the limit of 134217728; use larger cells or smaller bounds"},
      {[](Json& j) { j["volume"]["edits"][1]["radius"] = -2; },
       "volume.edits[1].radius: expected a radius greater than 0 and at most 10000 cm, found -2"},
      {[](Json& j) { j["styling"][0]["tool"] = "Cut Hair"; },
       "styling[0].tool: expected a tool name of lower-case letters, digits, '_' or '-', e.g. "
       "\"cut\", found \"Cut Hair\""},
      {[](Json& j) { j["head"]["scalp"]["uv_range"] = {0.5, 0.2, 0.4, 0.8}; },
       "head.scalp.uv_range: expected [u0, v0, u1, v1] with 0 <= u0 < u1 <= 1 and 0 <= v0 < v1 "
       "<= 1, found [0.5, 0.2, 0.4, 0.8]"},
      {[](Json& j) { j["head"]["scalp"]["vertices"] = {1, 2, 3}; },
       "head.scalp: expected either \"vertices\" or \"uv_range\", found both: keep one"},
      {[](Json& j) { j["parameters"]["imaging"]["scales"] = Json::array(); },
       "parameters.imaging.scales: expected 1 to 8 scales, found 0"},
      {[](Json& j) { j["views"][0]["mask"]["edits"][1]["radius"] = 0; },
       "views[0].mask.edits[1].radius: expected a brush radius greater than 0 and at most 2000 "
       "px, found 0"},
      {[](Json& j) { j["views"][0]["mask"]["edits"][0]["radius"] = 2500; },
       "views[0].mask.edits[0].radius: expected a brush radius greater than 0 and at most 2000 "
       "px, found 2500"},
      {[](Json& j) { j["views"][0]["mask"]["edits"][0]["points"] = Json::array(); },
       "views[0].mask.edits[0].points: expected 1 to 100000 brush positions [x, y] in photo "
       "pixels, found 0; remove the empty stroke"},
      {[](Json& j) { j["views"][0]["mask"]["edits"][0]["points"][1] = {1e9, 0}; },
       "views[0].mask.edits[0].points[1]: expected [x, y] with every element from -1000000 to "
       "1000000 px, found [1000000000, 0]"},
      {[](Json& j) { j["volume"]["hull"]["margin"] = -1; },
       "volume.hull.margin: expected a hull margin from 0 to 50 cm, found -1"},
  };
  for (const Case& c : cases) {
    Json j = sample_json();
    c.edit(j);
    EXPECT_EQ(error_of(j), "bad.coif: " + c.message);
  }
}

TEST(ProjectIo, NonFiniteValuesInMemoryAreRefused) {
  Document d = sample_document();
  d.views[0].alignment.scale = std::numeric_limits<double>::quiet_NaN();
  auto s = validate(d);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message,
            "views[0].alignment.scale: expected a scale greater than 0 and at most 1000000 cm per "
            "pixel, found nan");
  d = sample_document();
  d.views[1].strokes[0].points[2].y = std::numeric_limits<double>::infinity();
  s = validate(d);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "views[1].strokes[0].points[2]: expected [x, y] with every element "
                               "from -1000000 to 1000000 px, found [50, inf]");
  d = sample_document();
  d.templates[0].params["radius"] = std::nan("");
  EXPECT_FALSE(validate(d));
}

TEST(ProjectIo, StructuralProblemsComeBeforeValueProblems) {
  // A range error early and a type error late: load reports the type error (the first problem
  // of the structural pass); check_project reports both.
  Json j = sample_json();
  j["views"][0]["alignment"]["scale"] = -1;
  j["styling"][0]["seed"] = "seven";
  EXPECT_NE(error_of(j).find("styling[0].seed: expected a seed"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Files

TEST(ProjectIo, LoadReportsMissingPhotosByResolvedPath) {
  test::TempDir dir;
  Document d = sample_document();
  d.head = Head{};
  d.parameters.growth.length_map.clear();
  d.parameters.growth.density_map.clear();
  ASSERT_TRUE(save_project(d, dir / "hair.coif"));
  test::write_file(dir / "front.png", "not really a png");

  auto r = load_project(dir / "hair.coif");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::NotFound);
  const std::string resolved = (dir.path() / "photos" / "left.png").string();
  EXPECT_EQ(r.error().message.rfind((dir / "hair.coif").string() + ": views[1].photo: photo not "
                                    "found: " + resolved, 0), 0u) << r.error().message;

  LoadOptions lenient;
  lenient.check_files = false;
  auto ok = load_project(dir / "hair.coif", lenient);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(ok->base_dir, dir.path());
  const std::vector<Problem> missing = check_files(*ok);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].path, "views[1].photo");

  test::write_file(dir / "photos" / "left.png", "x");
  auto all = load_project(dir / "hair.coif");
  ASSERT_TRUE(all) << all.error().message;
  EXPECT_TRUE(*all == d);
}

TEST(ProjectIo, CheckFilesCoversMeshAndMaps) {
  test::TempDir dir;
  Document d = sample_document();
  d.base_dir = dir.path();
  std::vector<std::string> paths;
  for (const Problem& p : check_files(d)) paths.push_back(p.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"head.mesh", "views[0].photo", "views[1].photo",
                                             "parameters.growth.length_map",
                                             "parameters.growth.density_map"}));
  std::filesystem::create_directories(dir / "front.png");  // a folder, not a photo
  const auto problems = check_files(d);
  EXPECT_NE(problems[1].message.find("is not a regular file"), std::string::npos);
}

TEST(ProjectIo, LoadNamesTheFileWhenItCannotBeRead) {
  test::TempDir dir;
  auto r = load_project(dir / "nope.coif");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::NotFound);
  EXPECT_EQ(r.error().message.rfind((dir / "nope.coif").string() + ": project file not found", 0),
            0u) << r.error().message;
  auto folder = load_project(dir.path());
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().message.find("is a folder"), std::string::npos);
}

}  // namespace
}  // namespace coif::project
