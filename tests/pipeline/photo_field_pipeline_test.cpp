// The field stage with the photos' soft targets (issue 13): an aligned photo with a hair matte
// guides the field on the hull's visible layer, views[i].photo_weight 0 turns it off, and a
// project with photos and no strokes builds from the photos, the scalp and the body.
#include <cmath>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "coif/pipeline/pipeline.h"
#include "test_project.h"

namespace coif::pipeline {
namespace {

double size_of(const StageReport& r, const std::string& name) {
  for (const auto& [k, v] : r.sizes)
    if (k == name) return v;
  ADD_FAILURE() << "no size " << name;
  return -1;
}

// small_project's front photo replaced by an RGBA matte (a disc of hair) with stripes running
// steeply down-left in the photo: a confident orientation everywhere on the hair.
project::Document striped_project(const std::filesystem::path& dir) {
  project::Document doc = test::small_project(dir);
  imaging::Image photo = imaging::make_image(64, 64, 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float stripes = 0.5f + 0.5f * float(std::sin(1.3 * x + 0.3 * y));
      for (int c = 0; c < 3; ++c) photo.at(x, y, c) = stripes;
      photo.at(x, y, 3) = std::hypot(x + 0.5 - 32.0, y + 0.5 - 24.0) <= 20.0 ? 1.0f : 0.0f;
    }
  EXPECT_TRUE(imaging::write_image(photo, dir / "front.png"));
  return doc;
}

TEST(PhotoFieldPipeline, ThePhotoGuidesTheFieldAndWeightZeroTurnsItOff) {
  test::TempDir dir("photo_field");
  project::Document doc = striped_project(dir.path);
  Pipeline on(doc);
  ASSERT_TRUE(on.update());
  const double cells = size_of(on.report(PipelineStage::Field), "photo_cells");
  EXPECT_GT(cells, 20.0);
  EXPECT_EQ(size_of(on.report(PipelineStage::Field), "photo_views"), 1.0);
  for (auto& v : doc.views) v.photo_weight = 0.0;
  Pipeline off(doc);
  ASSERT_TRUE(off.update());
  EXPECT_EQ(size_of(off.report(PipelineStage::Field), "photo_cells"), 0.0);
  EXPECT_EQ(size_of(off.report(PipelineStage::Field), "photo_views"), 0.0);
  // The targets changed the field somewhere, and weight 0 is exactly the strokes-only solve.
  const auto& a = on.field().direction;
  const auto& b = off.field().direction;
  ASSERT_EQ(a.size(), b.size());
  double moved = 0;
  for (size_t i = 0; i < a.size(); ++i) moved = std::max(moved, double(glm::length(a[i] - b[i])));
  EXPECT_GT(moved, 0.2);
}

TEST(PhotoFieldPipeline, PhotosOnlyProjectBuilds) {
  test::TempDir dir("photo_field_only");
  project::Document doc = striped_project(dir.path);
  for (auto& v : doc.views) v.strokes.clear();
  doc.surfaces.clear();
  Pipeline p(doc);
  ASSERT_TRUE(p.update());
  EXPECT_GT(size_of(p.report(PipelineStage::Field), "photo_cells"), 20.0);
  EXPECT_GT(p.strands().offsets.size(), 1u) << "strands grown from photos, scalp and body";
}

}  // namespace
}  // namespace coif::pipeline
