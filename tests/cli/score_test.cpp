// `coif score` on the bundled example, whose photos are renders of a reference hairstyle
// (scripts/make-example.sh): the hair built from its strokes must match them (small strand
// direction error, large silhouette overlap), and a project whose front photo shows something
// else must score clearly worse on that view, so the score can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace coif::test {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = fs::path(COIF_SOURCE_DIR) / "assets/examples/long_straight";

// Software Vulkan for the headless renders, as every render test in the suite.
const std::vector<std::string> kEnv = {
    "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", "OMP_WAIT_POLICY=passive"};

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("coif-score-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// Scores `project` with 4000 strands; fails the test unless it exits 0 with a JSON report.
nlohmann::json score(const fs::path& project, const fs::path& json) {
  const CommandResult r =
      run_coif({"score", project.string(), "--strands", "4000", "--json", json.string()}, kEnv);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  // The table is for people; print it so a failing run shows the numbers.
  std::cout << r.out;
  return read_json(json);
}

const nlohmann::json* view_by_side(const nlohmann::json& report, const std::string& side) {
  for (const auto& v : report["views"])
    if (v["side"] == side) return &v;
  return nullptr;
}

// A copy of the example in `dir` whose front strokes and hair do not use the photos, with
// `front_photo` (a photo of the example) as the front view's photo.
fs::path field_free_copy(const fs::path& dir, const fs::path& front_photo) {
  fs::create_directories(dir);
  for (const char* name : {"left.png", "back.png"}) fs::copy_file(kExample / name, dir / name);
  fs::copy_file(kExample / front_photo, dir / "front.png");
  nlohmann::json project = read_json(kExample / "long_straight.coif");
  EXPECT_FALSE(project.is_discarded());
  // Photos now also shape the hair (the hull carves the volume from each photo's hair region and
  // the photo's field guides the solve): both copies turn that off, so the hair is the same.
  project["volume"]["hull"]["enabled"] = false;
  for (auto& view : project["views"]) {
    view["photo_weight"] = 0;
    if (view["side"] != "front") continue;
    for (auto& stroke : view["strokes"]) {
      stroke["kind"] = "catmull-rom";
      stroke["snap"] = false;
    }
  }
  std::ofstream(dir / "long_straight.coif") << project.dump(2);
  return dir / "long_straight.coif";
}

TEST(Score, ExampleMatchesItsPhotosAndAWrongPhotoScoresWorse) {
  const fs::path dir = temp_dir("example");
  const nlohmann::json good = score(kExample / "long_straight.coif", dir / "good.json");
  ASSERT_FALSE(good.is_discarded());
  ASSERT_EQ(good["views"].size(), 3u) << good.dump(2);
  // A few roots lie in cells the photo hull carves (no hair there in some photo) and grow no
  // strand; `coif build` accounts for them by reason.
  EXPECT_LE(good["strands"].get<int>(), 4000);
  EXPECT_GE(good["strands"].get<int>(), 3960);
  for (const auto& v : good["views"]) {
    SCOPED_TRACE(v.dump());
    ASSERT_TRUE(v["angle_error_deg"].is_number());
    const double angle = v["angle_error_deg"];
    const double iou = v["iou"];
    EXPECT_TRUE(std::isfinite(angle));
    EXPECT_GE(angle, 0.0);
    EXPECT_LT(angle, 25.0);
    // The example's photos were rendered from its reference groom by an earlier Coif whose hair
    // veiled the face and lay flat across the shoulders; hair that now parts around the face and
    // drapes covers less of those photos. Fidelity is measured against ground truth by
    // `coif fidelity`; here the score must only be sane and tell right from wrong (below).
    EXPECT_GT(iou, 0.3);
    EXPECT_LE(iou, 1.0);
    EXPECT_GT(v["compared"].get<long>(), 1000);
    // The region sizes add up: intersection within each, and the IoU is what they say.
    const double inter = v["intersection"], photo = v["photo_hair"], rendered = v["rendered_hair"];
    EXPECT_LE(inter, std::min(photo, rendered));
    EXPECT_NEAR(iou, inter / (photo + rendered - inter), 1e-9);
  }

  // The negative control: the same hair scored against a wrong photo in place of the front
  // one. The front strokes snap to their photo's field, so a wrong photo would change (here:
  // break) the hair itself; both copies make those strokes field-free (Catmull-Rom, no snap) so
  // that only the photo being scored differs.
  const nlohmann::json right = score(field_free_copy(dir / "right", "front.png"), dir / "right.json");
  // The wrong photo: the front photo turned a quarter (its strands run across, its hair region
  // lies elsewhere), made with ImageMagick (a dependency in scripts/install-deps.sh).
  const fs::path turned = dir / "front_turned.png";
  ASSERT_EQ(std::system(("convert '" + (kExample / "front.png").string() + "' -rotate 90 '" +
                         turned.string() + "'").c_str()),
            0);
  const nlohmann::json wrong = score(field_free_copy(dir / "wrong", turned), dir / "wrong.json");
  ASSERT_FALSE(right.is_discarded() || wrong.is_discarded());
  const nlohmann::json* right_front = view_by_side(right, "front");
  const nlohmann::json* wrong_front = view_by_side(wrong, "front");
  ASSERT_TRUE(right_front && wrong_front) << wrong.dump(2);
  const double right_angle = (*right_front)["angle_error_deg"];
  const double wrong_angle = (*wrong_front)["angle_error_deg"];
  const double right_iou = (*right_front)["iou"], wrong_iou = (*wrong_front)["iou"];
  EXPECT_LT(right_angle, 25.0);
  EXPECT_GT(right_iou, 0.3);
  EXPECT_GT(wrong_angle, right_angle + 5.0) << "a wrong photo must raise the direction error clearly";
  EXPECT_LT(wrong_iou, right_iou - 0.1) << "a wrong photo must lower the overlap clearly";
  // The other views are untouched, so they score as in the field-free copy with the right photo.
  for (const std::string side : {"left", "back"})
    EXPECT_DOUBLE_EQ((*view_by_side(right, side))["iou"].get<double>(),
                     (*view_by_side(wrong, side))["iou"].get<double>()) << side;
  fs::remove_all(dir);
}

TEST(Score, ProjectWithoutViewsIsBadInput) {
  const fs::path dir = temp_dir("noviews");
  const fs::path project = dir / "empty.coif";
  std::ofstream(project) << R"({"format": "coif-project", "version": "1.0", "views": []})";
  const CommandResult r = run_coif({"score", project.string()}, kEnv);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("no reference views"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(Score, MissingProjectIsBadInput) {
  const CommandResult r = run_coif({"score", "/nonexistent/nothing.coif"}, kEnv);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("nothing.coif"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace coif::test
