// `coif build` as a library call: the output has the requested strand count, the report has
// every stage, bad input is refused before any work.
#include "coif/pipeline/build_command.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coif/io/strands_io.h"
#include "coif/pipeline/pipeline.h"
#include "coif/project/project_io.h"
#include "test_project.h"

namespace coif::pipeline {
namespace {

TEST(RunBuild, WritesTheRequestedStrandCountAndAReport) {
  test::TempDir dir("build");
  const auto doc = test::small_project(dir.path);
  ASSERT_TRUE(project::save_project(doc, dir.path / "hair.coif"));
  BuildArgs args;
  args.project = dir.path / "hair.coif";
  args.out = dir.path / "hair.glb";
  args.strands = 900;
  args.report = dir.path / "report.json";
  auto summary = run_build(args);
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ(summary->strands, 900u);

  auto back = io::read_strands(args.out);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->strand_count(), 900u);
  EXPECT_EQ(back->point_count(), 900u * 12u);

  std::ifstream in(*args.report);
  std::stringstream text;
  text << in.rdbuf();
  const auto report = nlohmann::json::parse(text.str());
  const auto& stages = report.at("stages");
  ASSERT_EQ(stages.size(), std::size_t(kPipelineStageCount + 1));
  const char* names[] = {"head", "imaging", "sketch", "surfaces", "volume",
                         "field", "growth", "styling", "export"};
  for (std::size_t i = 0; i < stages.size(); ++i) {
    EXPECT_EQ(stages[i].at("stage"), names[i]);
    EXPECT_GE(stages[i].at("seconds").get<double>(), 0.0);
  }
  EXPECT_EQ(stages[6].at("sizes").at("strands").get<double>(), 900.0);
  EXPECT_GT(stages[4].at("sizes").at("cells").get<double>(), 0.0);
  EXPECT_GT(stages[5].at("sizes").at("unknowns").get<double>(), 0.0);
  EXPECT_GT(stages[5].at("sizes").at("iterations").get<double>(), 0.0);
  EXPECT_EQ(stages[8].at("sizes").at("points").get<double>(), 900.0 * 12);
}

TEST(RunBuild, RefusesBadInputBeforeWork) {
  test::TempDir dir("build_bad");
  BuildArgs args;
  args.project = dir.path / "missing.coif";
  args.out = dir.path / "hair.glb";
  auto r = run_build(args);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::NotFound);

  args.out = dir.path / "hair.obj";
  r = run_build(args);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().message.find(".glb"), std::string::npos);

  args.out = dir.path / "no_such_folder" / "hair.glb";
  r = run_build(args);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("--out"), std::string::npos);

  args.out = dir.path / "hair.glb";
  args.strands = 0;
  const auto doc = test::small_project(dir.path);
  ASSERT_TRUE(project::save_project(doc, dir.path / "hair.coif"));
  args.project = dir.path / "hair.coif";
  r = run_build(args);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("--strands"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(args.out));
}

// A styling step the styling stage would refuse fails the build before the first stage runs
// (not after growth), names the project file and the step, and writes nothing.
TEST(RunBuild, RefusesABadStylingStepBeforeAnyStage) {
  test::TempDir dir("build_bad_step");
  auto doc = test::small_project(dir.path);
  project::StylingStep step;
  step.tool = "frizz";
  doc.styling.push_back(step);
  ASSERT_TRUE(project::save_project(doc, dir.path / "hair.coif"));
  EXPECT_FALSE(check_stage_inputs(doc).empty());
  BuildArgs args;
  args.project = dir.path / "hair.coif";
  args.out = dir.path / "hair.glb";
  auto r = run_build(args);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().message.find("hair.coif"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("styling[0].tool"), std::string::npos) << r.error().message;
  EXPECT_FALSE(std::filesystem::exists(args.out));

  // The pipeline itself: no stage ran, and nothing is marked clean.
  Pipeline p(doc);
  ASSERT_FALSE(p.update());
  for (const StageReport& rep : p.reports()) EXPECT_FALSE(rep.ran_last_update) << to_string(rep.stage);
  EXPECT_EQ(p.dirty(), project::kAllStages);
}

// A .hair build gets its sidecar: the project's colour, the head it grew on, and a scalp uv whose
// v stays within [0, 1] on every scalp face (the hairline is v = 1) and passes 1 off the scalp.
TEST(RunBuild, HairOutputGetsASidecarWithTheHeadAndItsScalpUv) {
  test::TempDir dir("build_sidecar");
  auto doc = test::small_project(dir.path);
  doc.parameters.render.hair_color = {0.3, 0.2, 0.1};
  ASSERT_TRUE(project::save_project(doc, dir.path / "hair.coif"));
  BuildArgs args;
  args.project = dir.path / "hair.coif";
  args.out = dir.path / "hair.hair";
  args.strands = 300;
  auto summary = run_build(args);
  ASSERT_TRUE(summary) << summary.error().message;

  std::ifstream in(dir.path / "hair.hair.json");
  std::stringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str());
  EXPECT_EQ(j.at("hair"), "hair.hair");
  EXPECT_EQ(j.at("strand_count"), 300);
  EXPECT_EQ(j.at("point_count"), summary->points);
  EXPECT_FLOAT_EQ(j.at("hair_color")[0].get<float>(), 0.3f);
  const auto head = head::HeadModel::canonical();
  ASSERT_TRUE(head) << head.error().message;
  const std::size_t V = head->mesh().n_vertices(), T = head->mesh().n_faces();
  EXPECT_EQ(j.at("head").at("vertex_count"), V);
  EXPECT_EQ(j.at("head").at("triangle_count"), T);

  std::ifstream ply_in(dir.path / j.at("head").at("file").get<std::string>(), std::ios::binary);
  const std::string ply((std::istreambuf_iterator<char>(ply_in)), std::istreambuf_iterator<char>());
  const std::size_t at = ply.find("end_header\n") + 11;
  ASSERT_EQ(ply.size() - at, 32 * V + 14 * T);
  auto f32 = [&](std::size_t o) {
    float f;
    std::memcpy(&f, ply.data() + o, 4);  // little-endian host (x86-64, arm64)
    return f;
  };
  std::size_t scalp_faces = 0, off_scalp = 0;
  for (std::size_t f = 0; f < T; ++f) {
    const std::size_t o = at + 32 * V + 14 * f;
    const bool scalp = ply[o + 13] == 1;
    EXPECT_EQ(scalp, head->is_scalp_face(int(f)));
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v;
      std::memcpy(&v, ply.data() + o + 1 + 4 * k, 4);
      ASSERT_LT(v, V);
      const float u = f32(at + 32 * v + 24), t = f32(at + 32 * v + 28);
      EXPECT_GE(u, 0.0f);
      EXPECT_LE(u, 1.0f);
      if (scalp) EXPECT_LE(t, 1.0f + 1e-4f) << "scalp face " << f;
      off_scalp += !scalp && t > 1.0f;
    }
    scalp_faces += scalp;
  }
  EXPECT_GT(scalp_faces, 0u);
  EXPECT_GT(off_scalp, 0u);
}

}  // namespace
}  // namespace coif::pipeline
