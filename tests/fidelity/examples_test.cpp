// The bundled examples that come from the fidelity suite (assets/examples/<style>/, made by
// scripts/make-fidelity-examples.sh): each loads with its photos, is the suite's kind of project
// (three opaque photos, at most 20 strokes woven in pairs, no template) and passes the checks
// `coif check` runs before a build.
#include <filesystem>
#include <string>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "coif/pipeline/pipeline.h"
#include "coif/project/project_io.h"

namespace coif::fidelity {
namespace {

namespace fs = std::filesystem;

class BundledExample : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledExample, LoadsWithItsPhotosAsTheSuiteMadeIt) {
  const fs::path dir = fs::path(COIF_SOURCE_DIR) / "assets" / "examples" / GetParam();
  auto doc = project::load_project(dir / (GetParam() + ".coif"));
  ASSERT_TRUE(doc) << doc.error().message;
  EXPECT_TRUE(project::check_files(*doc).empty());
  EXPECT_TRUE(pipeline::check_stage_inputs(*doc).empty());
  EXPECT_TRUE(doc->templates.empty());
  ASSERT_EQ(doc->views.size(), 3u);
  std::size_t strokes = 0;
  for (const auto& view : doc->views) {
    strokes += view.strokes.size();
    auto in = OIIO::ImageInput::open((dir / view.photo).string());
    ASSERT_TRUE(in) << view.photo;
    EXPECT_EQ(in->spec().nchannels, 3) << view.photo << ": a photo has no alpha";
  }
  EXPECT_GE(strokes, 2u);
  EXPECT_LE(strokes, 20u);
  EXPECT_GE(doc->surfaces.size(), 1u);
  for (const auto& surface : doc->surfaces) EXPECT_EQ(surface.strokes.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Fidelity, BundledExample,
                         ::testing::Values("chin_bob", "ponytail", "side_swept"));

}  // namespace
}  // namespace coif::fidelity
