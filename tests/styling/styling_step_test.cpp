#include "coif/styling/styling_step.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

project::StylingStep step(std::string tool, project::Params params = {}) {
  project::StylingStep s;
  s.tool = std::move(tool);
  s.params = std::move(params);
  return s;
}

TEST(StylingStep, ErrorsNameStepAndParam) {
  std::vector<project::StylingStep> steps = {step("cut", {{"length", 5.0}}), step("resample"),
                                             step("wisps", {{"k", 0.5}})};
  Strands s = test::hanging_strands(20, 8);
  const Strands before = s;
  auto r = apply_styling_steps(s, steps, ToolContext{});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "styling[2].params.k: expected an integer >= 1, found 0.5");
  EXPECT_TRUE(test::identical(s, before));

  auto unknown = prepare_step(step("comb"), 1, 0);
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().message.rfind("styling[1].tool: unknown styling tool \"comb\"", 0), 0u);
  auto bad_key = prepare_step(step("cut", {{"lenght", 3.0}}), 0, 0);
  ASSERT_FALSE(bad_key);
  EXPECT_EQ(bad_key.error().message.rfind("styling[0].params.lenght: unknown parameter of tool \"cut\"", 0), 0u)
      << bad_key.error().message;
  auto bad_type = prepare_step(step("curl", {{"model", std::string("spiral")}}), 3, 0);
  ASSERT_FALSE(bad_type);
  EXPECT_EQ(bad_type.error().message.rfind("styling[3].params.model: expected one of", 0), 0u);
  auto bad_vec = prepare_step(step("perturb", {{"wind", std::vector<double>{1, 2}}}), 0, 0);
  ASSERT_FALSE(bad_vec);
  EXPECT_NE(bad_vec.error().message.find("styling[0].params.wind: expected an array of 3"), std::string::npos);
}

TEST(StylingStep, FailingStepLeavesStrandsAsTheyWere) {
  Strands s = test::hanging_strands(20, 8);
  const Strands before = s;
  // Density needs the head: fails at run time, after the cut ran on the copy.
  std::vector<project::StylingStep> steps = {step("cut", {{"length", 5.0}}), step("density")};
  auto r = apply_styling_steps(s, steps, ToolContext{});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("styling[1]", 0), 0u) << r.error().message;
  EXPECT_TRUE(test::identical(s, before));
  auto one = apply_styling_step(s, steps[1], 1, ToolContext{});
  EXPECT_FALSE(one);
  EXPECT_TRUE(test::identical(s, before));
}

TEST(StylingStep, ReplayMatchesDirectCallsAndSeeds) {
  project::Document doc;
  doc.seeds.project = 42;
  doc.styling = {step("resample", {{"points", 24.0}}), step("wisps", {{"k", 5.0}, {"strength", 0.5}}),
                 step("curl", {{"model", std::string("random")}}),
                 step("perturb", {{"force", std::string("noise")}, {"amplitude", 1.0}})};
  doc.styling[2].seed = 1234;
  doc.styling[3].selection.kind = project::SelectionKind::Strands;
  doc.styling[3].selection.strands = {1, 4, 9};
  ToolContext ctx;
  ctx.project_seed = 42;
  for (std::size_t i = 0; i < doc.styling.size(); ++i)
    EXPECT_EQ(step_seed(doc.styling[i], i, ctx), project::styling_seed(doc, i));
  const Strands s = test::hanging_strands(60, 16);
  Strands replay = s;
  ASSERT_TRUE(apply_styling_steps(replay, doc.styling, ctx));
  ASSERT_TRUE(validate(replay));

  Strands direct = s;
  ASSERT_TRUE(resample(direct, select_all(direct), ResampleParams{24}));
  WispParams w;
  w.k = 5;
  w.strength = 0.5;
  w.seed = project::styling_seed(doc, 1);
  ASSERT_TRUE(make_wisps(direct, select_all(direct), w));
  CurlParams c;
  c.model = CurlModel::Random;
  c.seed = 1234;
  ASSERT_TRUE(curl(direct, select_all(direct), c));
  PerturbParams p;
  p.kind = ForceKind::Noise;
  p.amplitude = 1.0;
  p.seed = project::styling_seed(doc, 3);
  Mask m(direct.strand_count(), 0);
  m[1] = m[4] = m[9] = 1;
  ASSERT_TRUE(perturb(direct, m, p, ToolContext{}));
  EXPECT_TRUE(test::identical(replay, direct));

  Strands again = s;
  ASSERT_TRUE(apply_styling_steps(again, doc.styling, ctx));
  EXPECT_TRUE(test::identical(replay, again));
}

}  // namespace
}  // namespace coif::styling
