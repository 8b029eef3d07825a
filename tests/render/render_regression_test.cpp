// Regression images: five canonical scenes rendered on lavapipe with the validation layer on, by
// both raster paths, compared with tests/render/references/*.png (linked list, the default) and
// references/compute/*.png by OpenImageIO's idiff at the thresholds in
// tests/render/references/README.md, and the two paths with each other. A failing comparison keeps the new image and a diff image
// in the build tree (the path is printed). Refresh the references with
//   COIF_UPDATE_REFERENCES=1 ctest -R RenderRegression
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/render/hair_renderer.h"
#include "coif/render/image_io.h"
#include "hair_test_scenes.h"
#include "vulkan_test_env.h"

#ifndef COIF_RENDER_REGRESSION_OUT
#define COIF_RENDER_REGRESSION_OUT "render_regression_out"
#endif

namespace coif::render {
namespace {

using testing::HairStyle;

namespace fs = std::filesystem;

const fs::path kReferences = fs::path(COIF_SOURCE_DIR) / "tests/render/references";
// Keep in step with tests/render/references/README.md.
constexpr const char* kIdiffThresholds = "-fail 0.004 -failpercent 0.02 -hardfail 0.012";
constexpr const char* kCrossPathThresholds = "-fail 0.02 -failpercent 1.5 -hardfail 0.3";

struct Case {
  const char* name;
  HairStyle style;
  int strands;
  ViewPreset view;
  bool shadows;
  bool close_up;
};

// Test names and ctest listings show the scene's name, not the bytes of the struct.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class RenderRegression : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    log_ = std::make_shared<ValidationLog>();
    auto r = HairRenderer::create(testing::validated_lavapipe_options(log_));
    ASSERT_TRUE(r) << r.error().message;
    renderer_ = new HairRenderer(std::move(*r));
    head_ = new testing::SphereMesh(testing::make_sphere({0, 0, 0}, 8.0f, 32, 48));
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete head_;
    EXPECT_EQ(log_->count(), 0) << testing::describe(*log_);
  }
  static inline std::shared_ptr<ValidationLog> log_;
  static inline HairRenderer* renderer_ = nullptr;
  static inline testing::SphereMesh* head_ = nullptr;
};

Result<Image> render_case(HairRenderer& renderer, const testing::SphereMesh& head, const Case& c,
                          RasterMode mode) {
  const Strands hair = testing::make_hair(c.style, c.strands, 8.0f, 20240501u, 0.06f);
  RenderSettings s;
  s.width = 256;
  s.height = 256;
  s.raster = mode;
  s.shadow.enabled = c.shadows;
  s.shadow.map_size = 512;
  const glm::vec3 lo{-10.0f, -15.0f, -10.0f}, hi{10.0f, 9.5f, 10.0f};
  Camera cam = frame_bounds(c.view, lo, hi, 1.0f);
  if (c.close_up) {
    // The silhouette of the hair on the subject's left side, a few centimetres across: fibres
    // several pixels wide, where anti-aliased edges and the transparency show.
    cam.target = {9.0f, 3.0f, 0.0f};
    cam.eye = cam.target + glm::vec3(0.0f, 0.0f, 22.0f);
    cam.fov_y_degrees = 12.0f;
  }
  // The key light above and to the right of the camera, the fill low on its left, so every
  // view is lit from the front like a studio turntable.
  {
    const glm::vec3 f = forward(cam), right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    const float d = glm::length(cam.eye - cam.target) + 20.0f;
    s.key.position = cam.target - f * d + right * (0.5f * d) + glm::vec3(0, 0.8f * d, 0);
    s.fill.position = cam.target - f * d - right * (0.8f * d) - glm::vec3(0, 0.1f * d, 0);
  }
  return renderer.render(testing::make_scene(&hair, &head), cam, s);
}

// Compares `img` with `ref` through idiff at `thresholds`; writes the image, the diff and the
// report under the build tree as `stem`.*. With COIF_UPDATE_REFERENCES=1 writes `ref` instead
// and skips.
void expect_like(const Image& img, const fs::path& ref, const std::string& stem, const char* thresholds,
                 bool may_update) {
  if (const char* update = std::getenv("COIF_UPDATE_REFERENCES");
      may_update && update && std::string(update) == "1") {
    fs::create_directories(ref.parent_path());
    ASSERT_TRUE(write_png(img, ref)) << ref;
    GTEST_SKIP() << "reference written: " << ref;
  }
  const fs::path out_dir = fs::path(COIF_RENDER_REGRESSION_OUT);
  fs::create_directories(out_dir);
  const fs::path out = out_dir / (stem + ".png");
  const fs::path diff = out_dir / (stem + ".diff.png");
  const fs::path report = out_dir / (stem + ".idiff.txt");
  auto written = write_png(img, out);
  ASSERT_TRUE(written) << written.error().message;
  ASSERT_TRUE(fs::exists(ref)) << ref << " is missing: run COIF_UPDATE_REFERENCES=1 ctest -R RenderRegression";
  std::error_code ec;
  fs::remove(diff, ec);
  const std::string cmd = fmt::format("idiff {} \"{}\" \"{}\" -o \"{}\" > \"{}\" 2>&1", thresholds,
                                      ref.string(), out.string(), diff.string(), report.string());
  const int status = std::system(cmd.c_str());
  ASSERT_NE(status, -1) << "could not run idiff (install openimageio-tools)";
  const int code = WEXITSTATUS(status);
  // idiff: 0 = pass, 1 = pass with warnings, 2 = fail, 3 = different size, 4 = file error.
  EXPECT_LE(code, 1) << stem << ": differs from " << ref << "\n  new image: " << out
                     << "\n  diff image: " << diff << "\n  report: " << report
                     << "\n  if the change is intended: COIF_UPDATE_REFERENCES=1 ctest -R RenderRegression";
  if (code <= 1) fs::remove(diff, ec);
}

// The default path, the per-pixel linked list, against references/<scene>.png.
TEST_P(RenderRegression, MatchesReference) {
  const Case& c = GetParam();
  ASSERT_NE(renderer_, nullptr);
  auto img = render_case(*renderer_, *head_, c, RasterMode::LinkedList);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->stats.dropped_fragments, 0u);
  EXPECT_EQ(log_->count(), 0) << testing::describe(*log_);
  expect_like(*img, kReferences / (std::string(c.name) + ".png"), c.name, kIdiffThresholds, true);
}

// The compute rasteriser against references/compute/<scene>.png.
TEST_P(RenderRegression, ComputeMatchesItsReference) {
  const Case& c = GetParam();
  ASSERT_NE(renderer_, nullptr);
  auto img = render_case(*renderer_, *head_, c, RasterMode::Compute);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->stats.dropped_fragments, 0u);
  EXPECT_EQ(log_->count(), 0) << testing::describe(*log_);
  expect_like(*img, kReferences / "compute" / (std::string(c.name) + ".png"),
              std::string(c.name) + ".compute", kIdiffThresholds, true);
}

// The two paths against each other, rendered now: the compute rasteriser must give the linked
// list's image up to its own sampling of the ribbons (a pixel's centre against the segment's span
// instead of the two triangles of a quad, so a few edge and joint pixels differ).
TEST_P(RenderRegression, ComputeMatchesTheLinkedList) {
  const Case& c = GetParam();
  ASSERT_NE(renderer_, nullptr);
  auto ppll = render_case(*renderer_, *head_, c, RasterMode::LinkedList);
  ASSERT_TRUE(ppll) << ppll.error().message;
  auto compute = render_case(*renderer_, *head_, c, RasterMode::Compute);
  ASSERT_TRUE(compute) << compute.error().message;
  const fs::path out_dir = fs::path(COIF_RENDER_REGRESSION_OUT);
  fs::create_directories(out_dir);
  const fs::path ref = out_dir / (std::string(c.name) + ".ppll_now.png");
  ASSERT_TRUE(write_png(*ppll, ref));
  expect_like(*compute, ref, std::string(c.name) + ".compute_vs_ppll", kCrossPathThresholds, false);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, RenderRegression,
    ::testing::Values(Case{"straight_three_quarter", HairStyle::Straight, 2000, ViewPreset::ThreeQuarter, true, false},
                      Case{"wavy_back", HairStyle::Wavy, 2000, ViewPreset::Back, true, false},
                      Case{"curly_front", HairStyle::Curly, 1500, ViewPreset::Front, true, false},
                      Case{"straight_left_unshadowed", HairStyle::Straight, 2000, ViewPreset::Left, false, false},
                      Case{"close_up_edge", HairStyle::Straight, 2000, ViewPreset::Front, true, true}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace coif::render
