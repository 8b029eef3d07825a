// The styling step editor apart from the window (issue 14 item 3): every action is one undo
// step that dirties only the styling stage, undo and redo return the exact documents, and a
// disabled step is skipped without changing what the other steps do.
#include <gtest/gtest.h>

#include "coif/session/edit_session.h"
#include "coif/session/step_editor.h"
#include "coif/styling/styling_step.h"
#include "coif/styling/tool_schema.h"

namespace coif::session {
namespace {

project::Selection lasso() {
  project::Selection s;
  s.kind = project::SelectionKind::ScreenLasso;
  s.viewport = {400, 300};
  s.polygon = {{10, 10}, {200, 20}, {100, 150}};
  s.test = project::SelectionTest::Any;
  return s;
}

TEST(StepEditor, EveryActionIsOneUndoStepAndDirtiesOnlyStyling) {
  EditSession s;
  s.take_dirty();
  std::vector<project::Document> docs{s.document()};
  auto expect_one_step = [&](const Status& st, const char* what) {
    ASSERT_TRUE(st) << what << ": " << st.error().message;
    EXPECT_EQ(s.history().undo_count(), docs.size()) << what;
    // Styling and what follows it (the renderer): nothing the pipeline computes before styling.
    EXPECT_EQ(s.take_dirty(), project::from_stage(project::Stage::Styling)) << what;
    docs.push_back(s.document());
  };
  expect_one_step(add_step(s, "cut", lasso()), "add cut");
  const project::StylingStep& cut = s.document().styling[0];
  EXPECT_EQ(cut.selection, lasso());
  // Every parameter of the tool written at its default, so the panel and the file show them.
  const styling::ToolInfo* info = styling::find_tool("cut");
  ASSERT_NE(info, nullptr);
  for (const project::ParamDesc& d : info->params)
    if (styling::param_relevant(d, cut.params)) {
      ASSERT_TRUE(cut.params.count(std::string(d.name))) << d.name;
      EXPECT_EQ(cut.params.at(std::string(d.name)), d.default_value) << d.name;
    }
  project::Params p = cut.params;
  p["length"] = 12.0;
  expect_one_step(set_step_params(s, 0, p), "length 12");
  expect_one_step(add_step(s, "wisps", lasso()), "add wisps");
  expect_one_step(rename_step(s, 0, "fringe"), "rename");
  expect_one_step(set_step_enabled(s, 1, false), "disable");
  expect_one_step(duplicate_step(s, 0), "duplicate");
  EXPECT_EQ(s.document().styling[1].name, "fringe (copy)");
  EXPECT_EQ(s.document().styling[1].params, s.document().styling[0].params);
  expect_one_step(move_step(s, 2, 0), "move");
  EXPECT_EQ(s.document().styling[0].tool, "wisps");
  project::Selection all;
  expect_one_step(set_step_selection(s, 0, all), "selection");
  expect_one_step(remove_step(s, 1), "remove");
  // Two commits of the same field are two steps (never merged), and a commit of an unchanged
  // value is none.
  p = s.document().styling[0].params;
  const std::size_t before = s.history().undo_count();
  ASSERT_TRUE(set_step_params(s, 0, p));
  EXPECT_EQ(s.history().undo_count(), before);
  EXPECT_EQ(s.take_dirty(), 0u);
  // Undo walks back through every document exactly, redo forward again.
  for (std::size_t i = docs.size() - 1; i > 0; --i) {
    EXPECT_EQ(s.undo(), project::from_stage(project::Stage::Styling));
    EXPECT_EQ(s.document(), docs[i - 1]) << "after undoing to " << i - 1;
  }
  for (std::size_t i = 1; i < docs.size(); ++i) {
    s.redo();
    EXPECT_EQ(s.document(), docs[i]);
  }
}

TEST(StepEditor, BadRequestsSayWhatToDoAndChangeNothing) {
  EditSession s;
  const Status a = add_step(s, "comb", {});
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("\"comb\""), std::string::npos) << a.error().message;
  EXPECT_NE(a.error().message.find("cut"), std::string::npos) << a.error().message;
  const Status b = remove_step(s, 0);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("styling[0]"), std::string::npos) << b.error().message;
  EXPECT_FALSE(s.can_undo());
  EXPECT_TRUE(s.document().styling.empty());
}

TEST(StepEditor, TitlesUseTheNameThenTheTool) {
  project::StylingStep st = styling::new_step("curl");
  EXPECT_EQ(step_title(st, 2), "3. Curl");
  st.name = "crown";
  EXPECT_EQ(step_title(st, 0), "1. crown (Curl)");
}

Strands comb(int n) {
  Strands s;
  for (int i = 0; i < n; ++i) {
    std::vector<glm::vec3> pts;
    for (int k = 0; k < 16; ++k) pts.emplace_back(0.3f * float(i), 10.0f - float(k), 0.0f);
    const std::vector<float> r(pts.size(), 0.004f);
    s.add_strand(pts, r);
  }
  return s;
}

TEST(StepEditor, ADisabledStepIsSkippedAndTheOthersKeepTheirSeeds) {
  project::StylingStep cut = styling::new_step("cut");
  cut.params["length"] = 6.0;
  project::StylingStep wisps = styling::new_step("wisps");
  wisps.params["k"] = 5.0;
  styling::ToolContext ctx;
  ctx.project_seed = 42;
  const Strands in = comb(40);
  // Reference: the wisps step alone at index 1 (its seed derives from its index).
  project::StylingStep noop = cut;
  noop.params["length"] = 1000.0;  // cuts nothing
  Strands ref = in;
  ASSERT_TRUE(styling::apply_styling_steps(ref, std::vector{noop, wisps}, ctx));
  Strands got = in;
  cut.enabled = false;
  ASSERT_TRUE(styling::apply_styling_steps(got, std::vector{cut, wisps}, ctx));
  EXPECT_EQ(got.positions, ref.positions);
  EXPECT_EQ(got.offsets, ref.offsets);
  // Enabled again, it cuts.
  cut.enabled = true;
  Strands cutted = in;
  ASSERT_TRUE(styling::apply_styling_steps(cutted, std::vector{cut, wisps}, ctx));
  EXPECT_LT(cutted.point_count(), in.point_count());
  // A disabled step with a bad parameter does not stop the others.
  cut.enabled = false;
  cut.params["length"] = -3.0;
  Strands bad = in;
  EXPECT_TRUE(styling::apply_styling_steps(bad, std::vector{cut, wisps}, ctx));
}

}  // namespace
}  // namespace coif::session
