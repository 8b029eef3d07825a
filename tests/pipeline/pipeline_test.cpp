#include <algorithm>
// The Pipeline recomputes exactly the stages an edit dirties.
#include "coif/pipeline/pipeline.h"

#include <cstring>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "coif/project/validate.h"
#include "coif/sketch/sketch.h"
#include "test_project.h"

namespace coif::pipeline {
namespace {

using project::Stage;

struct Runs {
  int v[kPipelineStageCount];
};
Runs runs(const Pipeline& p) {
  Runs r;
  for (int i = 0; i < kPipelineStageCount; ++i) r.v[i] = p.report(PipelineStage(i)).runs;
  return r;
}
// Stages whose run count went up between two snapshots, as a bit mask of PipelineStage.
unsigned reran(const Runs& before, const Runs& after) {
  unsigned m = 0;
  for (int i = 0; i < kPipelineStageCount; ++i)
    if (after.v[i] != before.v[i]) {
      EXPECT_EQ(after.v[i], before.v[i] + 1) << to_string(PipelineStage(i));
      m |= 1u << i;
    }
  return m;
}
constexpr unsigned bit(PipelineStage s) { return 1u << int(s); }
constexpr unsigned from(PipelineStage s) {
  return ((1u << kPipelineStageCount) - 1) & ~(bit(s) - 1);
}

class PipelineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("pipeline");
    auto doc = test::small_project(dir_->path);
    ASSERT_TRUE(project::validate(doc)) << project::validate(doc).error().message;
    pipeline_ = new Pipeline(doc);
    auto s = pipeline_->update();
    ASSERT_TRUE(s) << s.error().message;
  }
  static void TearDownTestSuite() {
    delete pipeline_;
    delete dir_;
  }
  static test::TempDir* dir_;
  static Pipeline* pipeline_;
};
test::TempDir* PipelineTest::dir_ = nullptr;
Pipeline* PipelineTest::pipeline_ = nullptr;

TEST_F(PipelineTest, FirstUpdateRunsEveryStageOnce) {
  Pipeline& p = *pipeline_;
  // (Order of tests: this one reads the state after SetUpTestSuite only if it runs first; the
  // other tests only ever add runs, so check "at least once" and the outputs.)
  for (int i = 0; i < kPipelineStageCount; ++i)
    EXPECT_GE(p.report(PipelineStage(i)).runs, 1) << to_string(PipelineStage(i));
  EXPECT_EQ(p.dirty(), 0u);
  EXPECT_EQ(p.view_fields().size(), 1u);
  EXPECT_FALSE(p.view_fields()[0].empty());
  EXPECT_GE(p.surface_views().size(), 1u);  // the template
  EXPECT_GT(volume::count_cells(p.volume()).surface, 0);
  EXPECT_EQ(p.field().direction.size(), std::size_t(p.volume().grid.count()));
  EXPECT_GT(p.grown_strands().strand_count(), 1400u);
  EXPECT_LE(p.grown_strands().strand_count(), 1500u);
  EXPECT_TRUE(validate(p.strands()));
  for (std::size_t i = 0; i < p.grown_strands().strand_count(); ++i)
    ASSERT_EQ(p.grown_strands().points_in(i), 12u);
}

TEST_F(PipelineTest, NothingDirtyRecomputesNothing) {
  Pipeline& p = *pipeline_;
  const Runs before = runs(p);
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), 0u);
}

TEST_F(PipelineTest, GrowthParameterEditRecomputesGrowthAndStyling) {
  Pipeline& p = *pipeline_;
  const Runs before = runs(p);
  const Strands old = p.grown_strands();
  project::GrowthParams g = p.document().parameters.growth;
  g.length = 10.0;
  ASSERT_TRUE(p.apply(project::SetParameters{g}));
  EXPECT_EQ(p.dirty(), project::from_stage(Stage::Growth));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), bit(PipelineStage::Growth) | bit(PipelineStage::Styling));
  EXPECT_LT(p.report(PipelineStage::Growth).sizes.back().second, 10.0 + 1e-9);  // mean length
  EXPECT_NE(old.positions, p.grown_strands().positions);
}

TEST_F(PipelineTest, SeedEditRegrowsDifferentHair) {
  Pipeline& p = *pipeline_;
  const Strands old = p.grown_strands();
  const Runs before = runs(p);
  project::Seeds seeds = p.document().seeds;
  seeds.growth = 777;
  ASSERT_TRUE(p.apply(project::SetSeeds{seeds}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), bit(PipelineStage::Growth) | bit(PipelineStage::Styling));
  EXPECT_NE(old.positions, p.grown_strands().positions);
  // And back: bit-identical to before.
  seeds.growth.reset();
  ASSERT_TRUE(p.apply(project::SetSeeds{seeds}));
  ASSERT_TRUE(p.update());
  const Strands again = p.grown_strands();
  seeds.growth = 777;
  ASSERT_TRUE(p.apply(project::SetSeeds{seeds}));
  ASSERT_TRUE(p.update());
  seeds.growth.reset();
  ASSERT_TRUE(p.apply(project::SetSeeds{seeds}));
  ASSERT_TRUE(p.update());
  ASSERT_EQ(again.positions.size(), p.grown_strands().positions.size());
  EXPECT_EQ(0, std::memcmp(again.positions.data(), p.grown_strands().positions.data(),
                           again.positions.size() * sizeof(glm::vec3)));
}

TEST_F(PipelineTest, StrokeEditRecomputesFromSketchWithoutReloadingPhotos) {
  Pipeline& p = *pipeline_;
  const Runs before = runs(p);
  ASSERT_NE(p.sketch(), nullptr);
  const auto control_before = p.sketch()->views.at(0).strokes.at(0).photo.control;
  project::SetStrokePoints move;
  move.view = 0;
  move.stroke = 0;
  move.points = p.document().views[0].strokes[0].points;
  move.points[1].x -= 2.0;
  move.edit = project::PointEdit::Move;
  move.point = 1;
  ASSERT_TRUE(p.apply(move));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), from(PipelineStage::Sketch));
  // The sketch the pipeline lends out is the new one.
  ASSERT_NE(p.sketch(), nullptr);
  EXPECT_NE(p.sketch()->views.at(0).strokes.at(0).photo.control, control_before);
  // The field re-solve started from the previous solution (same grid).
  const auto& sizes = p.report(PipelineStage::Field).sizes;
  const auto warm = std::find_if(sizes.begin(), sizes.end(),
                                 [](const auto& kv) { return kv.first == "warm"; });
  ASSERT_NE(warm, sizes.end()) << "the field report has no \"warm\" size";
  EXPECT_EQ(warm->second, 1.0);
}

TEST_F(PipelineTest, TemplateEditRecomputesFromSurfaces) {
  Pipeline& p = *pipeline_;
  const Runs before = runs(p);
  project::TemplateTransform t = p.document().templates[0].transform;
  t.translate.z -= 0.5;
  ASSERT_TRUE(p.apply(project::SetTemplateTransform{0, t}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), from(PipelineStage::Surfaces));
}

TEST_F(PipelineTest, VolumeEditDeletesCellsAndRecomputesFromVolume) {
  Pipeline& p = *pipeline_;
  const Runs before = runs(p);
  project::VolumeEdit select;
  select.op = project::VolumeOp::SelectBox;
  select.shape = project::RegionShape::Box;
  select.min = glm::dvec3(-100, -100, -100);
  select.max = glm::dvec3(100, 0, 100);  // everything below y = 0
  project::VolumeEdit del;
  del.op = project::VolumeOp::DeleteSelected;
  ASSERT_TRUE(p.apply(project::AddVolumeEdit{select}));
  ASSERT_TRUE(p.apply(project::AddVolumeEdit{del}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), from(PipelineStage::Volume));
  EXPECT_GT(volume::count_cells(p.volume()).deleted, 0);
  for (const glm::vec3& x : p.grown_strands().positions) {
    const auto c = p.volume().grid.cell_of(glm::dvec3(x));
    ASSERT_FALSE(p.volume().marks[p.volume().grid.index(c)] & volume::kDeleted);
  }
}

TEST_F(PipelineTest, FailedStageStaysDirtyAndRecovers) {
  Pipeline& p = *pipeline_;
  project::GrowthParams g = p.document().parameters.growth;
  g.length_map = "missing.png";
  ASSERT_TRUE(p.apply(project::SetParameters{g}));
  const Runs before = runs(p);
  auto s = p.update();
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, ErrorKind::NotFound);
  EXPECT_NE(s.error().message.find("length_map"), std::string::npos) << s.error().message;
  EXPECT_EQ(reran(before, runs(p)), 0u);
  EXPECT_EQ(p.dirty(), project::from_stage(Stage::Growth));
  g.length_map.clear();
  ASSERT_TRUE(p.apply(project::SetParameters{g}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), bit(PipelineStage::Growth) | bit(PipelineStage::Styling));
}

TEST_F(PipelineTest, StylingStepEditRecomputesStylingOnly) {
  Pipeline& p = *pipeline_;
  const Runs before = runs(p);
  project::StylingStep cut;
  cut.tool = "cut";
  cut.params["mode"] = std::string("length");
  cut.params["length"] = 4.0;
  ASSERT_TRUE(p.apply(project::AddStylingStep{cut}));
  auto s = p.update();
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(reran(before, runs(p)), bit(PipelineStage::Styling));
  if (!p.report(PipelineStage::Styling).available) GTEST_SKIP() << "no styling stage in this build";
  ASSERT_EQ(p.strands().strand_count(), p.grown_strands().strand_count());
  for (std::size_t i = 0; i < p.strands().strand_count(); ++i) {
    const auto pts = p.strands().strand_positions(i);
    double len = 0;
    for (std::size_t k = 1; k < pts.size(); ++k) len += glm::length(glm::dvec3(pts[k] - pts[k - 1]));
    // Points the cut leaves under the skin of hair lying on it are put back on the skin after
    // the step (styling/body_collision.h), which may lengthen a strand by a hair's breadth.
    ASSERT_LE(len, 4.0 * 1.0025) << "strand " << i;
  }
  ASSERT_TRUE(p.apply(project::RemoveStylingStep{0}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(p.strands().positions, p.grown_strands().positions);
}

TEST_F(PipelineTest, PhotoEditReloadsPhotos) {
  Pipeline& p = *pipeline_;
  const Runs before = runs(p);
  ASSERT_TRUE(p.apply(project::SetViewPhoto{0, "front.png"}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(reran(before, runs(p)), from(PipelineStage::Imaging));
}

}  // namespace
}  // namespace coif::pipeline

namespace coif::pipeline {
namespace {

// A view whose photo was added before any stroke has no orientation field (imaging skips views
// nothing snaps in); its first snapping stroke dirties only the sketch, and the pipeline must
// compute the field then instead of failing on it.
TEST(PipelineFirstStroke, TheFirstSnappingStrokeOfAViewGetsItsField) {
  test::TempDir dir("pipeline-first-stroke");
  project::Document doc = test::small_project(dir.path);
  std::vector<project::Stroke> strokes = doc.views[0].strokes;
  doc.views[0].strokes.clear();
  doc.surfaces.clear();
  Pipeline p(doc);
  ASSERT_TRUE(p.update());
  ASSERT_TRUE(p.view_fields().empty() || p.view_fields()[0].empty());
  ASSERT_TRUE(p.apply(project::AddStroke{0, strokes[0]}));
  auto s = p.update();
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(p.view_fields().size(), 1u);
  EXPECT_FALSE(p.view_fields()[0].empty());
}

}  // namespace
}  // namespace coif::pipeline
