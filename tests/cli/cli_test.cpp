// The `coif` command's contract: every subcommand has --help, and the exit status is 0 on
// success, 1 for bad input and 2 for an internal or environment failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>

#include "run_command.h"

namespace coif::test {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("coif-cli-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A small valid project with one front view whose photo exists next to it.
std::string minimal_project(const std::string& photo) {
  return R"({
  "format": "coif-project",
  "version": "1.0",
  "views": [
    {
      "side": "front",
      "photo": ")" + photo + R"(",
      "strokes": [
        {"kind": "catmull-rom", "points": [[500, 300], [520, 500], [540, 700]]}
      ]
    }
  ]
})";
}

TEST(Cli, HelpForEverySubcommandExitsZero) {
  for (const std::string sub :
       {"", "build", "head", "check", "info", "orient", "render", "splines", "surfaces"}) {
    std::vector<std::string> args;
    if (!sub.empty()) args.push_back(sub);
    args.push_back("--help");
    const CommandResult r = run_coif(args);
    EXPECT_EQ(r.status, 0) << "coif " << sub << " --help\n" << r.err;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

// With no subcommand `coif` opens the app; without a display that is an environment failure
// (exit 2) whose message says so, and `coif open` of a missing project is bad input naming it.
TEST(Cli, TheAppWithoutADisplaySaysSoAndAMissingProjectIsBadInput) {
  const std::vector<std::string> no_display{"DISPLAY=", "WAYLAND_DISPLAY="};
  const CommandResult app = run_coif({}, no_display);
  EXPECT_EQ(app.status, 2);
  EXPECT_NE(app.err.find("display"), std::string::npos) << app.err;
  const CommandResult missing = run_coif({"open", "/nonexistent/hair.coif"}, no_display);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("/nonexistent/hair.coif"), std::string::npos) << missing.err;
}

TEST(Cli, UnknownSubcommandOrFlagIsBadInput) {
  const CommandResult r = run_coif({"frobnicate"});
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(r.err.empty());
  EXPECT_EQ(run_coif({"head", "--no-such-flag"}).status, 1);
  EXPECT_EQ(run_coif({"--log-level", "loud", "info"}).status, 1);
}

TEST(Cli, HeadWritesAClosedTriangleMesh) {
  const fs::path dir = temp_dir("head");
  const fs::path out = dir / "head.obj";
  const CommandResult r = run_coif({"head", "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string obj = read_file(out);
  size_t vertices = 0, faces = 0;
  std::istringstream lines(obj);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("v ", 0) == 0) ++vertices;
    if (line.rfind("f ", 0) == 0) ++faces;
  }
  EXPECT_GT(vertices, 1000u);
  // A closed triangle mesh of genus 0 has F = 2V - 4.
  EXPECT_EQ(faces, 2 * vertices - 4);
  EXPECT_NE(r.out.find(out.string()), std::string::npos) << "says where it wrote: " << r.out;
  // Other formats OpenMesh writes.
  EXPECT_EQ(run_coif({"head", "--out", (dir / "head.ply").string()}).status, 0);
  EXPECT_TRUE(fs::file_size(dir / "head.ply") > 0);
  fs::remove_all(dir);
}

TEST(Cli, HeadRefusesBadOutputPaths) {
  const fs::path dir = temp_dir("head-bad");
  CommandResult r = run_coif({"head", "--out", (dir / "no" / "such" / "dir" / "head.obj").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("head.obj"), std::string::npos) << r.err;
  r = run_coif({"head", "--out", (dir / "head.xyz").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(".xyz"), std::string::npos) << r.err;
  EXPECT_EQ(run_coif({"head"}).status, 1) << "--out is required";
  fs::remove_all(dir);
}

TEST(Cli, CheckAcceptsAValidProject) {
  const fs::path dir = temp_dir("check-ok");
  // A real photo: check reads each photo's header as build would (a fake one is an error).
  fs::copy_file(fs::path(COIF_SOURCE_DIR) / "assets/examples/long_straight/front.png",
                dir / "front.png");
  write_file(dir / "ok.coif", minimal_project("front.png"));
  const CommandResult r = run_coif({"check", (dir / "ok.coif").string()});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  fs::remove_all(dir);
}

// Strokes act only through surfaces: one in no surface is named, with the fix, and the project
// still passes (a warning); once a surface uses it the warning goes.
TEST(Cli, CheckWarnsForAStrokeInNoSurface) {
  const fs::path dir = temp_dir("check-unused");
  // A real photo: check reads image headers.
  fs::copy_file(fs::path(COIF_SOURCE_DIR) / "assets/examples/long_straight/front.png",
                dir / "front.png");
  write_file(dir / "p.coif", minimal_project("front.png"));
  const CommandResult r = run_coif({"check", (dir / "p.coif").string()});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("warning: views[0].strokes[0]: this stroke belongs to no guide surface"),
            std::string::npos) << r.err;
  EXPECT_NE(r.out.find("ok (1 warning(s))"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(Cli, CheckReportsTheBadFieldByItsPath) {
  const fs::path dir = temp_dir("check-bad");
  // A real photo: check reads each photo's header as build would (a fake one is an error).
  fs::copy_file(fs::path(COIF_SOURCE_DIR) / "assets/examples/long_straight/front.png",
                dir / "front.png");
  std::string text = minimal_project("front.png");
  text.replace(text.find("[500, 300]"), 10, "[500]");
  write_file(dir / "bad.coif", text);
  CommandResult r = run_coif({"check", (dir / "bad.coif").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE((r.out + r.err).find("views[0].strokes[0].points[0]"), std::string::npos)
      << r.out << r.err;

  write_file(dir / "missing-photo.coif", minimal_project("nowhere.png"));
  r = run_coif({"check", (dir / "missing-photo.coif").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE((r.out + r.err).find("nowhere.png"), std::string::npos) << r.out << r.err;

  write_file(dir / "truncated.coif", text.substr(0, text.size() / 2));
  EXPECT_EQ(run_coif({"check", (dir / "truncated.coif").string()}).status, 1);

  r = run_coif({"check", (dir / "does-not-exist.coif").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("does-not-exist.coif"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// Styling steps are checked by the styling stage's own rules, so `check` passes exactly what
// `build` accepts: an unknown tool and an out-of-range parameter are errors naming the step.
TEST(Cli, CheckReportsABadStylingStep) {
  const fs::path dir = temp_dir("check-styling");
  // A real photo: check reads each photo's header as build would (a fake one is an error).
  fs::copy_file(fs::path(COIF_SOURCE_DIR) / "assets/examples/long_straight/front.png",
                dir / "front.png");
  std::string text = minimal_project("front.png");
  const std::string steps = R"(,
  "styling": [
    {"tool": "cut", "params": {"mode": "length", "length": 20}},
    {"tool": "frizz", "params": {}},
    {"tool": "wisps", "params": {"k": -3}}
  ]
})";
  text.replace(text.rfind('}'), 1, steps);
  write_file(dir / "styling.coif", text);
  const CommandResult r = run_coif({"check", (dir / "styling.coif").string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("styling[1].tool"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("frizz"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("styling[2]"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("styling[0]"), std::string::npos) << "a valid step is no problem: " << r.err;
  EXPECT_NE(r.err.find("2 error(s)"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

fs::path example_project() {
  return fs::path(COIF_SOURCE_DIR) / "assets" / "examples" / "long_straight" / "long_straight.coif";
}

// Width and height from a PNG's IHDR chunk.
std::pair<unsigned, unsigned> png_size(const fs::path& path) {
  const std::string b = read_file(path);
  if (b.size() < 24) return {0, 0};
  auto be = [&](size_t o) {
    return unsigned(static_cast<unsigned char>(b[o])) << 24 |
           unsigned(static_cast<unsigned char>(b[o + 1])) << 16 |
           unsigned(static_cast<unsigned char>(b[o + 2])) << 8 |
           unsigned(static_cast<unsigned char>(b[o + 3]));
  };
  return {be(16), be(20)};
}

TEST(Cli, RenderBuildsAProjectWithTheValidationLayerOn) {
  const fs::path dir = temp_dir("render");
  const fs::path png = dir / "hair.png";
  const CommandResult r =
      run_coif({"render", example_project().string(), "--strands", "1500", "--width", "192",
                "--height", "160", "--validation", "--aov", "orientation", "--out", png.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(png_size(png), (std::pair<unsigned, unsigned>{192, 160}));
  EXPECT_TRUE(fs::exists(dir / "hair_orientation.exr"));
  EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(Cli, RenderFromAViewLiesOverItsPhoto) {
  const fs::path dir = temp_dir("render-view");
  const fs::path png = dir / "front.png";
  const CommandResult r = run_coif({"render", example_project().string(), "--strands", "800",
                                    "--view", "front", "--out", png.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path photo = example_project().parent_path() / "front.png";
  EXPECT_EQ(png_size(png), png_size(photo));
  fs::remove_all(dir);
}

TEST(Cli, RenderRefusesBadInput) {
  const fs::path dir = temp_dir("render-bad");
  const std::string project = example_project().string();
  EXPECT_EQ(run_coif({"render", project, "--out", (dir / "x.jpg").string()}).status, 1);
  EXPECT_EQ(run_coif({"render", project, "--view", "top", "--out", (dir / "x.png").string()}).status,
            1);
  EXPECT_EQ(run_coif({"render", project, "--camera", "eye 1 2, target 0 0 0",
                      "--out", (dir / "x.png").string()}).status, 1);
  const CommandResult missing = run_coif({"render", (dir / "none.glb").string(),
                                          "--out", (dir / "x.png").string()});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("none.glb"), std::string::npos) << missing.err;
  EXPECT_EQ(run_coif({"render", (dir / "none.glb").string(), "--view", "front",
                      "--out", (dir / "x.png").string()}).status, 1);
  fs::remove_all(dir);
}

TEST(Cli, BuildWritesTheRequestedStrandsAndRefusesBadInput) {
  const fs::path dir = temp_dir("build");
  const fs::path glb = dir / "hair.glb";
  const CommandResult r = run_coif({"build", example_project().string(), "--strands", "700",
                                    "--out", glb.string(), "--report", (dir / "r.json").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_file(dir / "r.json").find("growth"), std::string::npos);
  EXPECT_NE(r.out.find("700 strands"), std::string::npos) << r.out;
  // Every strand asked for is accounted for: the summary's losses and the grown strands' ends
  // add up (issue #18: no silent drops).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"((\d+) of 700 strands)"))) << r.out;
  const long exported = std::stol(m[1].str());
  long lost = 0, ended = 0;
  for (const char* reason : {R"((\d+) roots not placed)", R"((\d+) roots dropped)",
                             R"((\d+) roots bald)", R"((\d+) removed by styling)"})
    if (std::regex_search(r.out, m, std::regex(reason))) lost += std::stol(m[1].str());
  for (const char* end : {R"(at their length (\d+))", R"(at the volume's edge (\d+))",
                          R"(stuck at a wall (\d+))", R"(stuck on the body (\d+))"})
    if (std::regex_search(r.out, m, std::regex(end))) ended += std::stol(m[1].str());
  EXPECT_EQ(exported + lost, 700) << r.out;
  long styled_away = 0;
  if (std::regex_search(r.out, m, std::regex(R"((\d+) removed by styling)")))
    styled_away = std::stol(m[1].str());
  EXPECT_EQ(ended, exported + styled_away) << r.out;  // every grown strand ended for a reason
  EXPECT_EQ(run_coif({"build", example_project().string(), "--out", (dir / "h.obj").string()})
                .status, 1);
  write_file(dir / "bad.coif", "{\"format\": \"coif-project\", \"version\": \"9.0\"}");
  const CommandResult future = run_coif({"build", (dir / "bad.coif").string(), "--out", glb.string()});
  EXPECT_EQ(future.status, 1);
  EXPECT_NE(future.err.find("newer"), std::string::npos) << future.err;
  fs::remove_all(dir);
}

TEST(Cli, InfoListsLibrariesAndTheLavapipeDevice) {
  const CommandResult r = run_coif({"info"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("CGAL"), std::string::npos);
  EXPECT_NE(r.out.find("OpenMesh"), std::string::npos);
  EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << r.out;
}

TEST(Cli, MissingVulkanIsAnInternalErrorWhenRequired) {
  const std::vector<std::string> no_driver{"VK_ICD_FILENAMES=/nonexistent/icd.json"};
  const CommandResult plain = run_coif({"info"}, no_driver);
  EXPECT_EQ(plain.status, 0) << "info reports a missing driver without failing";
  const CommandResult required = run_coif({"info", "--require-vulkan"}, no_driver);
  EXPECT_EQ(required.status, 2) << required.out << required.err;
  EXPECT_NE(required.err.find("VK_ICD_FILENAMES"), std::string::npos) << required.err;
}

}  // namespace
}  // namespace coif::test
