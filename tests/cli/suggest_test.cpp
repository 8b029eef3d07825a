// `coif suggest` through the real binary: on the chin bob example (photos from the fidelity
// suite, aligned, with hull masks) with its strokes removed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "coif/project/project_io.h"
#include "coif/project/validate.h"
#include "run_command.h"
#include "support/temp_dir.h"

namespace coif::test {
namespace {

namespace fs = std::filesystem;

// The example's photos with a project holding no strokes and no surfaces.
fs::path stroke_free_example(const TempDir& dir) {
  const fs::path src = fs::path(COIF_SOURCE_DIR) / "assets/examples/chin_bob";
  for (const char* f : {"front.png", "left.png", "back.png"}) fs::copy_file(src / f, dir / f);
  auto doc = project::load_project(src / "chin_bob.coif");
  EXPECT_TRUE(doc) << doc.error().message;
  for (project::View& v : doc->views) v.strokes.clear();
  doc->surfaces.clear();
  EXPECT_TRUE(project::save_project(*doc, dir / "bare.coif"));
  return dir / "bare.coif";
}

TEST(CliSuggest, AddsKStrokesWithTheirSurfacesToOneView) {
  TempDir dir;
  const fs::path bare = stroke_free_example(dir);
  const fs::path out = dir / "suggested.coif";
  const CommandResult r =
      run_coif({"suggest", bare.string(), "--view", "front", "--count", "6", "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("views[0] (front.png): 6 stroke(s) in 3 surface(s)"), std::string::npos) << r.out;
  auto doc = project::load_project(out);
  ASSERT_TRUE(doc) << doc.error().message;
  ASSERT_EQ(doc->views.size(), 3u);
  EXPECT_EQ(doc->views[0].strokes.size(), 6u);
  EXPECT_TRUE(doc->views[1].strokes.empty());
  EXPECT_TRUE(doc->views[2].strokes.empty());
  ASSERT_EQ(doc->surfaces.size(), 3u);
  for (const project::Surface& s : doc->surfaces) {
    ASSERT_EQ(s.strokes.size(), 2u);
    for (const project::StrokeRef& ref : s.strokes) EXPECT_EQ(ref.view, 0);
  }
  // Every stroke is in a surface, inside the photo, and `coif check` is quiet about it.
  for (const project::Stroke& s : doc->views[0].strokes)
    for (const glm::dvec2& p : s.points) {
      EXPECT_GE(p.x, 0);
      EXPECT_GE(p.y, 0);
      EXPECT_LT(p.x, 640);
      EXPECT_LT(p.y, 640);
    }
  const CommandResult check = run_coif({"check", out.string()});
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  EXPECT_EQ((check.out + check.err).find("no surface"), std::string::npos) << check.out << check.err;
  // The input project is untouched.
  auto again = project::load_project(bare);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->views[0].strokes.empty());
}

TEST(CliSuggest, InPlaceKeepsABackupAndIsDeterministic) {
  TempDir dir;
  const fs::path bare = stroke_free_example(dir);
  fs::copy_file(bare, dir / "copy.coif");
  ASSERT_EQ(run_coif({"suggest", bare.string(), "--view", "back", "--count", "4", "--in-place"}).status, 0);
  EXPECT_TRUE(fs::exists(dir / "bare.coif.bak"));
  ASSERT_EQ(run_coif({"suggest", (dir / "copy.coif").string(), "--view", "2", "--count", "4",
                      "--in-place"}).status, 0);
  auto a = project::load_project(bare);
  auto b = project::load_project(dir / "copy.coif");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->views[2].strokes.size(), 4u);
  EXPECT_EQ(a->views[2].strokes, b->views[2].strokes);
}

TEST(CliSuggest, BadArgumentsAreNamed) {
  TempDir dir;
  const fs::path bare = stroke_free_example(dir);
  CommandResult r = run_coif({"suggest", bare.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--out FILE or --in-place"), std::string::npos) << r.err;
  r = run_coif({"suggest", bare.string(), "--view", "top", "--in-place"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--view"), std::string::npos) << r.err;
  r = run_coif({"suggest", bare.string(), "--count", "0", "--in-place"});
  EXPECT_EQ(r.status, 1);
  fs::create_directories(dir / "elsewhere");
  r = run_coif({"suggest", bare.string(), "--out", (dir / "elsewhere" / "x.coif").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("its own folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "elsewhere" / "x.coif"));
  r = run_coif({"suggest", (dir / "missing.coif").string(), "--in-place"});
  EXPECT_EQ(r.status, 1);
}

}  // namespace
}  // namespace coif::test
