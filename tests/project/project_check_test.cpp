// check_project: every problem of a file at once, for `coif check`.
#include "coif/project/project_io.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace coif::project {
namespace {

std::vector<std::string> texts(const std::vector<Problem>& problems) {
  std::vector<std::string> out;
  for (const Problem& p : problems)
    out.push_back((p.severity == Severity::Error ? "error: " : "warning: ") + p.text());
  return out;
}

/// The sample without unknown keys (each would add a warning).
Document plain_sample() {
  Document d = test::sample_document();
  d.extras.clear();
  d.views[0].extras.clear();
  d.views[0].strokes[0].extras.clear();
  d.views[0].alignment.landmarks[1].extras.clear();
  d.views[1].strokes[0].depths[0].extras.clear();
  d.surfaces[0].strokes[2].extras.clear();
  d.parameters.growth.extras.clear();
  d.styling[1].extras.clear();
  return d;
}

TEST(ProjectCheck, CollectsEveryProblemInOrder) {
  test::TempDir dir;
  test::Json j = test::Json::parse(to_json(plain_sample()));
  j["views"][0]["side"] = "top";                             // structural
  j["views"][1]["strokes"][0]["points"][0] = "12";           // structural
  j["volume"]["cell_size"] = -1;                             // value
  j["parameters"]["growth"]["strand_count"] = 0;             // structural (integer range)
  j["views"][0]["alignment"]["scael"] = 2;                   // unknown key (typo)
  j["views"][1]["strokes"][0]["points"][1] = {1e300, 1e300}; // fine: finite, but out of range
  test::write_file(dir / "p.coif", j.dump(2));
  const std::vector<std::string> got = texts(check_project(dir / "p.coif"));
  const std::string mesh = (dir.path() / "meshes" / "head.obj").string();
  ASSERT_EQ(got.size(), 11u) << ::testing::PrintToString(got);
  EXPECT_EQ(got[0], "error: views[0].side: expected \"front\", \"back\", \"left\", \"right\" or "
                    "\"other\", found the string \"top\"");
  EXPECT_EQ(got[1], "error: views[1].strokes[0].points[0]: expected [x, y] (numbers), found the "
                    "string \"12\"");
  EXPECT_EQ(got[2].rfind("error: parameters.growth.strand_count:", 0), 0u) << got[2];
  EXPECT_EQ(got[3].rfind("error: views[1].strokes[0].points[1]: expected [x, y] with every", 0), 0u)
      << got[3];
  EXPECT_EQ(got[4], "error: volume.cell_size: expected a cell size from 0.05 to 50 cm, found -1");
  EXPECT_EQ(got[5].rfind("error: head.mesh: head mesh not found: " + mesh, 0), 0u) << got[5];
  EXPECT_EQ(got[6].rfind("error: views[0].photo: photo not found", 0), 0u) << got[6];
  EXPECT_EQ(got[7].rfind("error: views[1].photo: photo not found", 0), 0u) << got[7];
  EXPECT_EQ(got[10], "warning: views[0].alignment.scael: unknown key, kept as it is but not used "
                     "by this build; did you mean \"scale\"?");
}

TEST(ProjectCheck, ValueProblemsUnderABrokenFieldAreNotRepeated) {
  test::Json j = test::sample_json();
  j["views"][0]["strokes"][1]["points"] = "none";  // would also read as "0 points" by validate
  const auto problems = check_project_text(j.dump());
  std::size_t about_points = 0;
  for (const Problem& p : problems)
    if (p.path.rfind("views[0].strokes[1].points", 0) == 0) ++about_points;
  EXPECT_EQ(about_points, 1u) << ::testing::PrintToString(texts(problems));
}

TEST(ProjectCheck, CleanFileHasNoProblems) {
  test::TempDir dir;
  const Document d = plain_sample();
  ASSERT_TRUE(save_project(d, dir / "p.coif"));
  for (const char* f : {"front.png", "photos/left.png", "meshes/head.obj", "maps/length.png",
                        "maps/density.png"})
    test::write_file(dir / f, "x");
  EXPECT_TRUE(check_project(dir / "p.coif").empty())
      << ::testing::PrintToString(texts(check_project(dir / "p.coif")));
}

TEST(ProjectCheck, UnreadableOrInvalidFileGivesOneProblem) {
  test::TempDir dir;
  auto missing = check_project(dir / "none.coif");
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].kind, ErrorKind::NotFound);
  test::write_file(dir / "cut.coif", "{\"format\": \"coif-project\",");
  auto cut = check_project(dir / "cut.coif");
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NE(cut[0].message.find("line 1, column"), std::string::npos) << cut[0].message;
}

}  // namespace
}  // namespace coif::project
