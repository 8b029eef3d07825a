// Ties (Document::ties) and part lines (Stroke::role, issue #18): read, written only when used,
// undone, and refused with their JSON path and the fix.
#include <gtest/gtest.h>

#include "coif/project/commands.h"
#include "coif/project/dirty.h"
#include "coif/project/history.h"
#include "coif/project/project_io.h"
#include "test_util.h"

namespace coif::project {
namespace {

Tie ponytail_tie() {
  Tie t;
  t.center = {0.0, 2.0, -12.0};
  t.normal = {0.0, -0.5, -1.0};
  t.radius = 1.8;
  t.region.kind = SelectionKind::UvRect;
  t.region.uv_min = {0.0, 0.0};
  t.region.uv_max = {1.0, 1.0};
  return t;
}

TEST(TieIo, TiesAndPartLinesRoundTripAndAreImplicitWhenUnused) {
  Document d = test::sample_document();
  const std::string plain = to_json(d);
  EXPECT_EQ(plain.find("\"ties\""), std::string::npos);
  EXPECT_EQ(plain.find("\"role\""), std::string::npos);
  d.ties.push_back(ponytail_tie());
  ASSERT_FALSE(d.views.empty());
  ASSERT_FALSE(d.views[0].strokes.empty());
  d.views[0].strokes.push_back(d.views[0].strokes[0]);
  d.views[0].strokes.back().role = StrokeRole::Part;
  const std::string text = to_json(d);
  auto back = parse_project(text);
  ASSERT_TRUE(back.has_value()) << back.error().message;
  EXPECT_EQ(back->ties, d.ties);
  EXPECT_EQ(back->views[0].strokes.back().role, StrokeRole::Part);
  EXPECT_EQ(back->views[0].strokes.front().role, StrokeRole::Guide);
  EXPECT_EQ(to_json(*back), text);
}

TEST(TieIo, BadTiesNameTheirPathAndTheFix) {
  test::Json j = test::Json::parse(to_json(test::sample_document()));
  j["ties"] = test::Json::array({{{"center", {0, 2, -12}}, {"normal", {0, 0, 0}}, {"radius", 1.5}}});
  auto r = parse_project(j.dump(), "hair.coif");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("ties[0].normal"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("zero vector"), std::string::npos) << r.error().message;
  j["ties"][0]["normal"] = {0, -1, 0};
  j["ties"][0]["radius"] = 0;
  r = parse_project(j.dump(), "hair.coif");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("ties[0].radius"), std::string::npos) << r.error().message;
  j["ties"][0]["radius"] = 2;
  j["ties"][0].erase("center");
  r = parse_project(j.dump(), "hair.coif");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("ties[0].center"), std::string::npos) << r.error().message;
  j["ties"][0]["center"] = {0, 2, -12};
  j["ties"][0]["region"] = {{"kind", "uv_circle"}, {"uv_center", {0.5, 0.5}}, {"uv_radius", -1}};
  r = parse_project(j.dump(), "hair.coif");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("ties[0].region"), std::string::npos) << r.error().message;
}

TEST(TieIo, APartLineInASurfaceIsRefused) {
  Document d = test::sample_document();
  ASSERT_FALSE(d.surfaces.empty());
  const StrokeRef ref = d.surfaces[0].strokes[0];
  d.views[std::size_t(ref.view)].strokes[std::size_t(ref.stroke)].role = StrokeRole::Part;
  auto r = parse_project(to_json(d), "hair.coif");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("surfaces[0].strokes[0]"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("part line"), std::string::npos) << r.error().message;
}

TEST(TieIo, SetTiesIsUndoneAndDirtiesTheVolume) {
  History h;
  Document d = test::sample_document();
  ASSERT_TRUE(h.apply(d, SetTies{{ponytail_tie()}}));
  EXPECT_EQ(d.ties.size(), 1u);
  EXPECT_TRUE(has_stage(dirty_stages(SetTies{}), Stage::Volume));
  EXPECT_FALSE(has_stage(dirty_stages(SetTies{}), Stage::Surfaces));
  EXPECT_NE(h.undo(d), 0u);
  EXPECT_TRUE(d.ties.empty());
}

}  // namespace
}  // namespace coif::project

namespace coif::project {
namespace {

// A depth override's "view" only records where it was set (the depth is along the stroke's own
// axis), so a file may leave it out; one that names a view is still checked.
TEST(DepthOverrideIo, TheViewIsOptionalAndOnlyWrittenWhenSaid) {
  Document d = test::sample_document();
  ASSERT_FALSE(d.views[0].strokes.empty());
  DepthOverride o;
  o.point = 0;
  o.depth = 3.5;
  d.views[0].strokes[0].depths = {o};
  const std::string text = to_json(d);
  auto back = parse_project(text);
  ASSERT_TRUE(back.has_value()) << back.error().message;
  EXPECT_EQ(back->views[0].strokes[0].depths[0].view, -1);
  EXPECT_EQ(back->views[0].strokes[0].depths[0].depth, 3.5);
  EXPECT_EQ(to_json(*back), text);
  d.views[0].strokes[0].depths[0].view = 0;  // the stroke's own view: refused
  auto bad = parse_project(to_json(d), "hair.coif");
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("depths[0].view"), std::string::npos) << bad.error().message;
}

}  // namespace
}  // namespace coif::project
