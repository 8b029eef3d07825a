// Styling-step selections in project files (document.h, struct Selection): every kind round
// trips byte for byte with its keys in a fixed order, "test" defaults per kind, unknown keys are
// kept, and every field's bad values are refused with the field's JSON path.
#include "coif/project/project_io.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "test_util.h"

namespace coif::project {
namespace {

using test::Json;
using test::sample_document;

/// A perspective-ish world -> clip matrix with every element distinct and non-trivial, so a
/// transposed or shuffled read would not compare equal.
std::array<double, 16> some_matrix() {
  return {1.25, 0.0, 0.01, 0.0,  0.0,  1.8, 0.02, 0.0,
          0.1,  0.2, -1.0, -1.0, 0.35, -2.5, 40.0, 45.5};
}

Selection screen_rect() {
  Selection s;
  s.kind = SelectionKind::ScreenRect;
  s.view_projection = some_matrix();
  s.viewport = {800, 600};
  s.rect = {10.5, 20.25, 300, 410.125};
  return s;
}
Selection screen_lasso() {
  Selection s;
  s.kind = SelectionKind::ScreenLasso;
  s.view_projection = some_matrix();
  s.viewport = {1280, 720};
  s.polygon = {{100.5, 80}, {420, 95.25}, {390, 500}, {0.1 + 0.2, 333}};
  s.test = SelectionTest::Any;
  return s;
}
Selection screen_circle() {
  Selection s;
  s.kind = SelectionKind::ScreenCircle;
  s.view_projection = some_matrix();
  s.viewport = {640, 480};
  s.pixel_center = {320.5, 240.75};
  s.radius = 36.5;
  s.invert = true;
  return s;
}
Selection uv_rect() {
  Selection s;
  s.kind = SelectionKind::UvRect;
  s.uv_min = {0.125, 0.2};
  s.uv_max = {0.75, 0.9};
  return s;
}
Selection uv_circle() {
  Selection s;
  s.kind = SelectionKind::UvCircle;
  s.uv_center = {0.5, 0.625};
  s.uv_radius = 0.2;
  s.test = SelectionTest::Root;
  return s;
}
Selection none() {
  Selection s;
  s.kind = SelectionKind::None;
  s.invert = true;
  return s;
}

Document with_selection(const Selection& sel) {
  Document d = sample_document();
  d.styling[1].selection = sel;
  return d;
}

/// The keys of styling[1].selection in the written file, in order.
std::vector<std::string> written_keys(const Document& d) {
  const Json j = Json::parse(to_json(d));
  std::vector<std::string> keys;
  for (auto it = j["styling"][1]["selection"].begin(); it != j["styling"][1]["selection"].end();
       ++it)
    keys.push_back(it.key());
  return keys;
}

std::string error_of(const Json& j) {
  auto r = parse_project(j.dump(2), "bad.coif");
  EXPECT_FALSE(r) << "accepted:\n" << j.dump(2);
  return r ? std::string() : r.error().message;
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(ProjectSelection, EveryKindRoundTripsByteIdentical) {
  struct Case {
    Selection sel;
    std::vector<std::string> keys;
  };
  const std::vector<Case> cases = {
      {none(), {"kind", "invert"}},
      {screen_rect(), {"kind", "view_projection", "viewport", "rect", "invert"}},
      {screen_lasso(), {"kind", "view_projection", "viewport", "polygon", "test", "invert"}},
      {screen_circle(), {"kind", "view_projection", "viewport", "center", "radius", "invert"}},
      {uv_rect(), {"kind", "uv_min", "uv_max", "invert"}},
      {uv_circle(), {"kind", "uv_center", "uv_radius", "test", "invert"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.sel.kind)));
    const Document d = with_selection(c.sel);
    ASSERT_TRUE(validate(d)) << validate(d).error().message;
    const std::string first = to_json(d);
    auto back = parse_project(first);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_TRUE(back->styling[1].selection == c.sel);
    EXPECT_TRUE(*back == d);
    EXPECT_EQ(to_json(*back), first);  // same document, same bytes
    EXPECT_EQ(written_keys(d), c.keys);
  }
}

TEST(ProjectSelection, MatrixIsWrittenColumnMajorOnOneLine) {
  const std::string text = to_json(with_selection(screen_rect()));
  // Element 4 * column + row: the translation column (12..14) comes last.
  EXPECT_NE(text.find("\"view_projection\": [1.25, 0.0, 0.01, 0.0, 0.0, 1.8, 0.02, 0.0, 0.1, "
                      "0.2, -1.0, -1.0, 0.35, -2.5, 40.0, 45.5]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"viewport\": [800.0, 600.0]"), std::string::npos);
  EXPECT_NE(text.find("\"rect\": [10.5, 20.25, 300.0, 410.125]"), std::string::npos);
}

TEST(ProjectSelection, HandWrittenLassoFileReadsAndRoundTrips) {
  Json j = Json::parse(to_json(sample_document()));
  j["styling"][1]["selection"] = Json::parse(R"({
      "kind": "screen_lasso",
      "view_projection": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
      "viewport": [200, 100],
      "polygon": [[10, 10], [190, 10], [100, 90]],
      "brush_hardness": 0.5,
      "invert": false})");
  auto d = parse_project(j.dump(2));
  ASSERT_TRUE(d) << d.error().message;
  const Selection& s = d->styling[1].selection;
  EXPECT_EQ(s.kind, SelectionKind::ScreenLasso);
  EXPECT_EQ(s.viewport, glm::dvec2(200, 100));
  ASSERT_EQ(s.polygon.size(), 3u);
  EXPECT_EQ(s.polygon[2], glm::dvec2(100, 90));
  EXPECT_FALSE(s.test.has_value());
  EXPECT_EQ(effective_test(s), SelectionTest::Root);
  EXPECT_EQ(s.extras.at("brush_hardness"), "0.5");  // unknown key kept
  const std::string saved = to_json(*d);
  auto again = parse_project(saved);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(to_json(*again), saved);
  EXPECT_EQ(Json::parse(saved)["styling"][1]["selection"]["brush_hardness"], 0.5);
}

// ---------------------------------------------------------------------------------------------
// "test" defaults

TEST(ProjectSelection, TestDefaultsPerKind) {
  Selection s;
  const std::vector<std::pair<SelectionKind, SelectionTest>> defaults = {
      {SelectionKind::Box, SelectionTest::Any},          {SelectionKind::Sphere, SelectionTest::Any},
      {SelectionKind::ScreenRect, SelectionTest::Root},  {SelectionKind::ScreenLasso, SelectionTest::Root},
      {SelectionKind::ScreenCircle, SelectionTest::Root}, {SelectionKind::UvRect, SelectionTest::Root},
      {SelectionKind::UvCircle, SelectionTest::Root},
  };
  for (const auto& [kind, test] : defaults) {
    s.kind = kind;
    s.test.reset();
    EXPECT_EQ(effective_test(s), test) << to_string(kind);
  }
  s.kind = SelectionKind::Box;
  s.test = SelectionTest::Root;
  EXPECT_EQ(effective_test(s), SelectionTest::Root);
  s.kind = SelectionKind::ScreenLasso;
  s.test = SelectionTest::Any;
  EXPECT_EQ(effective_test(s), SelectionTest::Any);
}

TEST(ProjectSelection, TestIsWrittenOnlyWhenSet) {
  // Files written before "test" existed stay byte-identical.
  EXPECT_EQ(to_json(sample_document()).find("\"test\""), std::string::npos);
  Document d = sample_document();
  d.styling[0].selection.test = SelectionTest::Root;  // a box testing roots only
  const std::string text = to_json(d);
  EXPECT_NE(text.find("\"test\": \"root\""), std::string::npos);
  auto back = parse_project(text);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->styling[0].selection.test, SelectionTest::Root);
}

// ---------------------------------------------------------------------------------------------
// Bad input

TEST(ProjectSelection, EveryFieldIsChecked) {
  struct Case {
    Selection sel;
    std::function<void(Json&)> edit;  // of styling[1].selection
    std::string message;
  };
  const std::vector<Case> cases = {
      {screen_lasso(), [](Json& s) { s["polygon"] = {{1, 2}, {3, 4}}; },
       "styling[1].selection.polygon: expected at least 3 [x, y] points, found 2"},
      {screen_lasso(), [](Json& s) { s["polygon"][1] = {1, 2, 3}; },
       "styling[1].selection.polygon[1]: expected [x, y] (numbers), found an array of 3 "
       "elements"},
      {screen_lasso(), [](Json& s) { s["polygon"][2] = {5, 2e6}; },
       "styling[1].selection.polygon[2]: expected [x, y] with every element from -1000000 to "
       "1000000 px, found [5, 2000000]"},
      {screen_lasso(), [](Json& s) { s["polygon"] = "around the fringe"; },
       "styling[1].selection.polygon: expected an array of [x, y] points in pixels, found the "
       "string \"around the fringe\""},
      {screen_lasso(), [](Json& s) { s.erase("polygon"); },
       "styling[1].selection.polygon: required key missing: expected an array of [x, y] points "
       "in pixels"},
      {screen_rect(), [](Json& s) { s["viewport"] = {0, 600}; },
       "styling[1].selection.viewport: expected [w, h] with every element greater than 0 and "
       "at most 100000 px, found [0, 600]"},
      {screen_circle(), [](Json& s) { s.erase("viewport"); },
       "styling[1].selection.viewport: required key missing: expected [w, h] in pixels"},
      {screen_rect(), [](Json& s) { s["view_projection"] = {1, 0, 0, 1}; },
       "styling[1].selection.view_projection: expected 16 numbers (a 4x4 matrix, column-major) "
       "(numbers), found an array of 4 elements"},
      {screen_rect(), [](Json& s) { s.erase("view_projection"); },
       "styling[1].selection.view_projection: required key missing: expected the view's "
       "world-to-clip matrix, 16 numbers column-major"},
      {screen_rect(),
       [](Json& s) { s["view_projection"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}; },
       "styling[1].selection.view_projection: expected a view-projection matrix whose last row "
       "(elements 3, 7, 11, 15 in column-major order) is not all zero; store the view's "
       "world-to-clip matrix"},
      {screen_rect(), [](Json& s) { s["rect"] = {300, 20, 10, 400}; },
       "styling[1].selection.rect: expected x0 < x1 and y0 < y1, found [300, 20, 10, 400]; swap "
       "the corners that are the wrong way round"},
      {screen_rect(), [](Json& s) { s["rect"] = {10, 20, 10, 400}; },
       "styling[1].selection.rect: expected x0 < x1 and y0 < y1, found [10, 20, 10, 400]; swap "
       "the corners that are the wrong way round"},
      {screen_rect(), [](Json& s) { s["rect"] = {10, 20, 30}; },
       "styling[1].selection.rect: expected [x0, y0, x1, y1] (numbers), found an array of 3 "
       "elements"},
      {screen_circle(), [](Json& s) { s["radius"] = 0; },
       "styling[1].selection.radius: expected a radius greater than 0 and at most 1000000 px, "
       "found 0"},
      {screen_circle(), [](Json& s) { s["center"] = {1, 2, 3}; },
       "styling[1].selection.center: expected [x, y] (numbers), found an array of 3 elements"},
      {uv_rect(), [](Json& s) { s["uv_max"] = {1.5, 0.9}; },
       "styling[1].selection.uv_max: expected [u, v] with every element from 0 to 1, found "
       "[1.5, 0.9]"},
      {uv_rect(), [](Json& s) { s["uv_min"] = {-0.1, 0.2}; },
       "styling[1].selection.uv_min: expected [u, v] with every element from 0 to 1, found "
       "[-0.1, 0.2]"},
      {uv_rect(), [](Json& s) { s["uv_min"] = {0.8, 0.2}; },
       "styling[1].selection.uv_max: expected uv_max > uv_min on both axes, found uv_min [0.8, "
       "0.2] and uv_max [0.75, 0.9]; swap the values that are the wrong way round"},
      {uv_circle(), [](Json& s) { s["uv_center"] = {0.5, 1.25}; },
       "styling[1].selection.uv_center: expected [u, v] with every element from 0 to 1, found "
       "[0.5, 1.25]"},
      {uv_circle(), [](Json& s) { s["uv_radius"] = -0.1; },
       "styling[1].selection.uv_radius: expected a uv radius greater than 0 and at most 2, "
       "found -0.1"},
      {uv_circle(), [](Json& s) { s.erase("uv_radius"); },
       "styling[1].selection.uv_radius: required key missing: expected a number"},
      {uv_circle(), [](Json& s) { s["test"] = "any"; },
       "styling[1].selection.test: a \"uv_circle\" selection tests each strand's root on the "
       "scalp only; remove \"test\" or set it to \"root\""},
      {screen_lasso(), [](Json& s) { s["test"] = "tips"; },
       "styling[1].selection.test: expected \"root\" or \"any\", found the string \"tips\""},
  };
  for (const Case& c : cases) {
    Json j = Json::parse(to_json(with_selection(c.sel)));
    c.edit(j["styling"][1]["selection"]);
    EXPECT_EQ(error_of(j), "bad.coif: " + c.message);
  }
}

TEST(ProjectSelection, UnknownKindListsEveryKind) {
  Json j = Json::parse(to_json(sample_document()));
  j["styling"][1]["selection"]["kind"] = "lasso";
  EXPECT_EQ(error_of(j),
            "bad.coif: styling[1].selection.kind: expected \"all\", \"box\", \"sphere\", "
            "\"strands\", \"none\", \"screen_rect\", \"screen_lasso\", \"screen_circle\", "
            "\"uv_rect\" or \"uv_circle\", found the string \"lasso\"");
  j["styling"][1]["selection"]["kind"] = "screen_laso";
  EXPECT_NE(error_of(j).find("did you mean \"screen_lasso\"?"), std::string::npos);
}

TEST(ProjectSelection, NonFiniteValuesInMemoryAreRefused) {
  Document d = with_selection(screen_lasso());
  d.styling[1].selection.view_projection[13] = std::numeric_limits<double>::quiet_NaN();
  auto s = validate(d);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "styling[1].selection.view_projection[13]: expected a finite "
                               "number (16 numbers, column-major), found nan");
  d = with_selection(screen_circle());
  d.styling[1].selection.radius = std::numeric_limits<double>::infinity();
  s = validate(d);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "styling[1].selection.radius: expected a radius greater than 0 "
                               "and at most 1000000 px, found inf");
  d = with_selection(uv_rect());
  d.styling[1].selection.uv_max.y = std::nan("");
  EXPECT_FALSE(validate(d));
}

}  // namespace
}  // namespace coif::project
