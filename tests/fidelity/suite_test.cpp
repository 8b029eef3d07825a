// The runner end to end (include/coif/fidelity/suite.h), on lavapipe with the validation layer:
// one small groom's photos, project and truth are written, the project is built and scored,
// the numbers are finite and in range, the photos have no alpha channel, and the report
// tabulates them.
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "coif/fidelity/suite.h"
#include "coif/project/project_io.h"
#include "render/vulkan_test_env.h"

namespace coif::fidelity {
namespace {

namespace fs = std::filesystem;

TEST(Suite, OneSmallGroomEndToEnd) {
  const fs::path dir = fs::temp_directory_path() / "coif_fidelity_suite_test";
  fs::remove_all(dir);
  auto log = std::make_shared<render::ValidationLog>();
  SuiteOptions o;
  o.out_dir = dir / "out";
  o.images_dir = dir / "images";
  o.grooms = {"short_crop"};
  o.strands = 800;
  o.framing.size = 160;
  o.thumb = 64;
  o.render_context = render::testing::validated_lavapipe_options(log);
  auto run = run_suite(o);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(log->count(), 0) << render::testing::describe(*log);
  ASSERT_EQ(run->grooms.size(), 1u);
  const GroomResult& r = run->grooms[0];
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.truth_strands, 800);
  EXPECT_GT(r.rebuilt_strands, 0);
  EXPECT_LE(r.strokes, 20);
  for (const ViewMetrics& v : r.views) {
    EXPECT_TRUE(std::isfinite(v.direction_error_deg));
    EXPECT_GE(v.direction_error_deg, 0.0);
    EXPECT_LE(v.direction_error_deg, 90.0);
    EXPECT_GE(v.iou, 0.0);
    EXPECT_LE(v.iou, 1.0);
    EXPECT_GT(v.truth_pixels, 0);
  }
  EXPECT_GT(r.volume.truth_cells, 0);
  EXPECT_GE(r.volume.occupancy_iou, 0.0);
  EXPECT_LE(r.volume.occupancy_iou, 1.0);
  EXPECT_TRUE(std::isfinite(r.volume.truth_to_rebuilt_cm));
  EXPECT_TRUE(std::isfinite(r.volume.rebuilt_to_truth_cm));

  const fs::path groom = o.out_dir / "short_crop";
  for (const char* f : {"front.png", "left.png", "back.png", "short_crop.coif", "truth.hair"})
    EXPECT_TRUE(fs::is_regular_file(groom / f)) << f;
  // Photos as a camera gives them: RGB, no alpha for Coif to read the hair from.
  auto in = OIIO::ImageInput::open((groom / "front.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 3);
  EXPECT_EQ(in->spec().width, 160);
  // The written project loads and names its photos.
  auto doc = project::load_project(groom / "short_crop.coif");
  ASSERT_TRUE(doc) << doc.error().message;
  EXPECT_EQ(doc->views.size(), 3u);
  EXPECT_TRUE(fs::is_regular_file(r.picture));

  const std::string md = format_report(*run, o, "coif fidelity --grooms short_crop", dir / "fidelity.md");
  EXPECT_NE(md.find("## short_crop"), std::string::npos);
  EXPECT_NE(md.find("3D IoU"), std::string::npos);
  EXPECT_NE(md.find("images/short_crop.png"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(Suite, UnknownGroomFailsBeforeAnythingRuns) {
  SuiteOptions o;
  o.out_dir = fs::temp_directory_path() / "coif_fidelity_unknown";
  o.grooms = {"mullet"};
  auto run = run_suite(o);
  ASSERT_FALSE(run);
  EXPECT_NE(run.error().message.find("mullet"), std::string::npos);
  EXPECT_FALSE(fs::exists(o.out_dir));
}

}  // namespace
}  // namespace coif::fidelity
