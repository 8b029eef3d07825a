// history.h, commands.h and dirty.h: undo/redo, merging, the clean marker, the size limit,
// refused commands, index fix-ups, labels and dirty stages.
#include "coif/project/history.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "coif/project/validate.h"
#include "test_util.h"

namespace coif::project {
namespace {

SetStrokePoints move_point(const Document& d, int view, int stroke, int point, glm::dvec2 to) {
  SetStrokePoints c{view, stroke, d.views[view].strokes[stroke].points, PointEdit::Move, point};
  c.points[point] = to;
  return c;
}

Stroke line_stroke(double y) {
  Stroke s;
  s.points = {{100.0, y}, {200.0, y + 50.0}, {300.0, y + 120.0}};
  return s;
}

TEST(History, UndoRedoRestoreExactly) {
  Document doc = test::sample_document();
  const Document original = doc;
  History h;
  ASSERT_TRUE(h.apply(doc, AddStroke{0, line_stroke(10)}));
  const Document after = doc;
  EXPECT_EQ(doc.views[0].strokes.size(), 3u);
  EXPECT_TRUE(h.can_undo());
  EXPECT_FALSE(h.can_redo());
  EXPECT_NE(h.undo(doc), 0u);
  EXPECT_TRUE(doc == original);
  EXPECT_TRUE(h.can_redo());
  EXPECT_NE(h.redo(doc), 0u);
  EXPECT_TRUE(doc == after);
  EXPECT_EQ(h.redo(doc), 0u);  // nothing more to redo
  EXPECT_TRUE(doc == after);
}

TEST(History, InvalidCommandsLeaveEverythingUnchanged) {
  Document doc = test::sample_document();
  const Document original = doc;
  History h;
  struct Case {
    Command command;
    std::string message;
  };
  const std::vector<Case> cases = {
      {RemoveStroke{0, 7}, "Remove stroke 8 of the front view: stroke 7 does not exist: expected 0 "
                           "to 1 (in view 0)"},
      {RemoveView{2}, "Remove view 3: view 2 does not exist: expected 0 to 1"},
      {SetStrokeKind{5, 0, SplineKind::CatmullRom}, ""},
      {SetStrokePoints{0, 1, {{1, 2}}, PointEdit::Replace, -1},
       "Redraw stroke 2 of the front view: views[0].strokes[1].points: expected 2 to 10000 "
       "control points, found 1"},
      {SetStrokePoints{0, 1, {{1, 2}, {3, 4}, {5, 6}}, PointEdit::Move, 0},
       "Move point 1 of stroke 2 of the front view: a move keeps the point count (2), found 3 "
       "points"},
      {SetAlignment{0, Alignment{-1.0, 0.0, {0, 0}, {}, {}}},
       "Align the front view: views[0].alignment.scale: expected a scale greater than 0 and at "
       "most 1000000 cm per pixel, found -1"},
      {SetAlignment{0, Alignment{std::numeric_limits<double>::quiet_NaN(), 0.0, {0, 0}, {}, {}}},
       ""},
      {SetPointDepth{0, 0, 1, 0, 3.0}, ""},  // set in its own view
      {AddStroke{1, line_stroke(0), 5}, ""},
      {RemoveTemplate{3}, ""},
      {MoveStylingStep{0, 3}, ""},
      {SetParameters{[] {
         GrowthParams g;
         g.strand_count = 0;
         return g;
       }()}, "Change the growth parameters: parameters.growth.strand_count: expected a strand "
             "count, a whole number from 1 to 2000000, found 0"},
      {AddSurface{Surface{{{0, 0, {}}}, 16, {}}}, ""},
      {SetViewMask{4, HairMask{}}, "Edit the hair mask of view 5: view 4 does not exist: "
                                   "expected 0 to 1"},
      {SetViewMask{0, HairMask{MaskSource::Auto, {{MaskEditMode::Add, -3.0, {{1, 2}}, {}}}, {}}},
       "Edit the hair mask of the front view: views[0].mask.edits[0].radius: expected a brush "
       "radius greater than 0 and at most 2000 px, found -3"},
      {SetHull{Hull{true, 80.0, {}}}, "Change the visual hull: volume.hull.margin: expected a "
                                      "hull margin from 0 to 50 cm, found 80"},
      {AddVolumeEdit{VolumeEdit{VolumeOp::SelectSphere, SelectMode::Add, RegionShape::Sphere,
                                {}, {}, {}, 0.0, {}}}, ""},
  };
  for (const Case& c : cases) {
    Status s = h.apply(doc, c.command);
    ASSERT_FALSE(s) << describe(c.command, doc);
    if (!c.message.empty()) {
      EXPECT_EQ(s.error().message, c.message);
    }
    EXPECT_TRUE(doc == original) << s.error().message;
    EXPECT_FALSE(h.can_undo());
    EXPECT_TRUE(h.is_clean());
  }
  EXPECT_TRUE(validate(doc));
}

TEST(History, NewCommandAfterUndoDropsTheRedoTail) {
  Document doc = test::sample_document();
  History h;
  ASSERT_TRUE(h.apply(doc, SetName{"one"}));
  h.seal();
  ASSERT_TRUE(h.apply(doc, AddStroke{0, line_stroke(1)}));
  ASSERT_TRUE(h.apply(doc, AddStroke{0, line_stroke(2)}));
  h.undo(doc);
  h.undo(doc);
  EXPECT_EQ(h.redo_count(), 2u);
  ASSERT_TRUE(h.apply(doc, RemoveStylingStep{0}));
  EXPECT_EQ(h.redo_count(), 0u);
  EXPECT_EQ(h.undo_count(), 2u);
  EXPECT_EQ(doc.views[0].strokes.size(), 2u);
  EXPECT_EQ(h.undo_label(), "Remove styling step 1 (cut)");
}

TEST(History, DraggingOnePointMergesIntoOneStep) {
  Document doc = test::sample_document();
  const Document original = doc;
  History h;
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(h.apply(doc, move_point(doc, 0, 1, 1, {700.0 + i, 400.0})));
  EXPECT_EQ(h.undo_count(), 1u);
  EXPECT_EQ(doc.views[0].strokes[1].points[1], glm::dvec2(719.0, 400.0));
  EXPECT_EQ(h.undo_label(), "Move point 2 of stroke 2 of the front view");
  // Another point, or the same point after a seal (mouse release), is a new step.
  ASSERT_TRUE(h.apply(doc, move_point(doc, 0, 1, 0, {1.0, 1.0})));
  EXPECT_EQ(h.undo_count(), 2u);
  h.seal();
  ASSERT_TRUE(h.apply(doc, move_point(doc, 0, 1, 0, {2.0, 2.0})));
  EXPECT_EQ(h.undo_count(), 3u);
  // A refused command does not end the drag, nor count.
  EXPECT_FALSE(h.apply(doc, move_point(doc, 0, 1, 0, {std::nan(""), 2.0})));
  ASSERT_TRUE(h.apply(doc, move_point(doc, 0, 1, 0, {3.0, 3.0})));
  EXPECT_EQ(h.undo_count(), 3u);
  while (h.can_undo()) h.undo(doc);
  EXPECT_TRUE(doc == original);
}

TEST(History, SlidersMergeButDifferentTargetsDoNot) {
  Document doc = test::sample_document();
  History h;
  GrowthParams g = doc.parameters.growth;
  for (int n : {1000, 2000, 3000}) {
    g.strand_count = n;
    ASSERT_TRUE(h.apply(doc, SetParameters{g}));
  }
  EXPECT_EQ(h.undo_count(), 1u);
  ASSERT_TRUE(h.apply(doc, SetParameters{doc.parameters.field}));
  EXPECT_EQ(h.undo_count(), 2u);
  ASSERT_TRUE(h.apply(doc, AddStylingStep{StylingStep{"resample", {}, {}, {}, {}}}));
  ASSERT_TRUE(h.apply(doc, AddStylingStep{StylingStep{"resample", {}, {}, {}, {}}}));
  EXPECT_EQ(h.undo_count(), 4u);  // adds never merge
}

TEST(History, CleanMarker) {
  Document doc = test::sample_document();
  History h;
  EXPECT_TRUE(h.is_clean());
  ASSERT_TRUE(h.apply(doc, SetName{"a"}));
  EXPECT_FALSE(h.is_clean());
  h.undo(doc);
  EXPECT_TRUE(h.is_clean());
  h.redo(doc);
  h.mark_clean();  // saved here
  EXPECT_TRUE(h.is_clean());
  // A slider drag after the save is a new step, so undo gets back to the saved state.
  ASSERT_TRUE(h.apply(doc, SetName{"b"}));
  EXPECT_FALSE(h.is_clean());
  EXPECT_EQ(h.undo_count(), 2u);
  h.undo(doc);
  EXPECT_TRUE(h.is_clean());
  EXPECT_EQ(doc.name, "a");
  h.undo(doc);
  EXPECT_FALSE(h.is_clean());
  // Branching away from the saved state makes it unreachable.
  ASSERT_TRUE(h.apply(doc, SetName{"c"}));
  EXPECT_FALSE(h.is_clean());
  h.undo(doc);
  EXPECT_FALSE(h.is_clean());
  h.clear();
  EXPECT_TRUE(h.is_clean());
  EXPECT_FALSE(h.can_undo());
}

TEST(History, SizeLimitForgetsTheOldestSteps) {
  Document doc = test::sample_document();
  History h(3);
  std::vector<Document> states{doc};
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(h.apply(doc, AddStroke{1, line_stroke(i)}));
    states.push_back(doc);
  }
  EXPECT_EQ(h.undo_count(), 3u);
  while (h.can_undo()) h.undo(doc);
  EXPECT_TRUE(doc == states[2]);
  EXPECT_FALSE(h.is_clean());  // the saved (initial) state was forgotten
}

TEST(History, RemoveViewFixesReferencesAndUndoRestoresThem) {
  Document doc = test::sample_document();
  const Document original = doc;
  History h;
  // Surface 0 uses strokes (0,0), (0,1), (1,0); view 1's stroke has a depth set in view 0;
  // view 0's stroke 0 has overrides set in view 1.
  ASSERT_TRUE(h.apply(doc, RemoveView{1}));
  ASSERT_EQ(doc.views.size(), 1u);
  EXPECT_TRUE(doc.views[0].strokes[0].depths.empty());  // set in the removed view
  ASSERT_EQ(doc.surfaces.size(), 1u);
  EXPECT_EQ(doc.surfaces[0].strokes.size(), 2u);
  EXPECT_TRUE(validate(doc));
  ASSERT_TRUE(h.apply(doc, RemoveStroke{0, 0}));
  EXPECT_TRUE(doc.surfaces.empty());  // one stroke left spans nothing
  h.undo(doc);
  h.undo(doc);
  EXPECT_TRUE(doc == original);
}

TEST(History, StrokeInsertAndRemoveRenumberSurfaces) {
  Document doc = test::sample_document();
  History h;
  ASSERT_TRUE(h.apply(doc, AddStroke{0, line_stroke(5), 0}));
  EXPECT_EQ(doc.surfaces[0].strokes[0].stroke, 1);
  EXPECT_EQ(doc.surfaces[0].strokes[1].stroke, 2);
  EXPECT_EQ(doc.surfaces[0].strokes[2].stroke, 0);  // view 1 untouched
  ASSERT_TRUE(h.apply(doc, RemoveStroke{0, 1}));
  ASSERT_EQ(doc.surfaces[0].strokes.size(), 2u);
  EXPECT_EQ(doc.surfaces[0].strokes[0].stroke, 1);
  EXPECT_EQ(doc.surfaces[0].strokes[0].view, 0);
}

TEST(History, PointEditsKeepDepthOverridesOnTheirPoints) {
  Document doc = test::sample_document();
  History h;
  // Stroke (0,0) has overrides on points 1 (2.5) and 3 (-0.1).
  auto pts = doc.views[0].strokes[0].points;
  pts.insert(pts.begin() + 1, glm::dvec2(450.0, 170.0));
  ASSERT_TRUE(h.apply(doc, SetStrokePoints{0, 0, pts, PointEdit::Insert, 1}));
  auto& depths = doc.views[0].strokes[0].depths;
  ASSERT_EQ(depths.size(), 2u);
  EXPECT_EQ(depths[0].point, 2);
  EXPECT_EQ(depths[1].point, 4);
  pts.erase(pts.begin() + 2);
  ASSERT_TRUE(h.apply(doc, SetStrokePoints{0, 0, pts, PointEdit::Delete, 2}));
  ASSERT_EQ(doc.views[0].strokes[0].depths.size(), 1u);
  EXPECT_EQ(doc.views[0].strokes[0].depths[0].point, 3);
  EXPECT_EQ(doc.views[0].strokes[0].depths[0].depth, -0.1);
  EXPECT_EQ(h.undo_label(), "Delete point 3 of stroke 1 of the front view");
}

TEST(History, SetPointDepthSetsReplacesAndClears) {
  Document doc = test::sample_document();
  History h;
  ASSERT_TRUE(h.apply(doc, SetPointDepth{0, 0, 0, 1, 4.0}));
  ASSERT_TRUE(h.apply(doc, SetPointDepth{0, 0, 2, 1, 5.0}));
  const auto& d = doc.views[0].strokes[0].depths;
  ASSERT_EQ(d.size(), 4u);
  for (std::size_t i = 0; i + 1 < d.size(); ++i) EXPECT_LT(d[i].point, d[i + 1].point);
  ASSERT_TRUE(h.apply(doc, SetPointDepth{0, 0, 2, 1, 6.0}));  // merges with the previous
  EXPECT_EQ(h.undo_count(), 2u);
  EXPECT_EQ(doc.views[0].strokes[0].depths[2].depth, 6.0);
  ASSERT_TRUE(h.apply(doc, SetPointDepth{0, 0, 1, 0, std::nullopt}));
  EXPECT_EQ(doc.views[0].strokes[0].depths.size(), 3u);
  EXPECT_EQ(h.undo_label(), "Clear the depth of point 2 of stroke 1 of the front view");
}

TEST(History, MaskBrushStrokesAreUndoneOneByOne) {
  Document doc = test::sample_document();
  const HairMask before = doc.views[1].mask;
  History h;
  HairMask m = before;
  m.edits.push_back({MaskEditMode::Remove, 8.0, {{10.0, 10.0}}, {}});
  ASSERT_TRUE(h.apply(doc, SetViewMask{1, m}));
  m.edits.back().points.push_back({20.0, 15.0});  // the same stroke, dragged on: merges
  ASSERT_TRUE(h.apply(doc, SetViewMask{1, m}));
  h.seal();  // mouse released
  m.edits.push_back({MaskEditMode::Add, 3.0, {{50.0, 50.0}}, {}});
  ASSERT_TRUE(h.apply(doc, SetViewMask{1, m}));
  EXPECT_EQ(doc.views[1].mask, m);
  EXPECT_EQ(h.undo(doc), dirty_stages(SetViewMask{}));
  ASSERT_EQ(doc.views[1].mask.edits.size(), before.edits.size() + 1);
  EXPECT_EQ(doc.views[1].mask.edits.back().points.size(), 2u);
  h.undo(doc);
  EXPECT_EQ(doc.views[1].mask, before);
  EXPECT_FALSE(h.can_undo());
}

TEST(History, StylingStepsMove) {
  Document doc = test::sample_document();
  History h;
  ASSERT_TRUE(h.apply(doc, MoveStylingStep{0, 2}));
  EXPECT_EQ(doc.styling[0].tool, "curl");
  EXPECT_EQ(doc.styling[2].tool, "cut");
  EXPECT_EQ(h.undo_label(), "Move styling step 1 (cut) to position 3");
  h.undo(doc);
  EXPECT_EQ(doc.styling[0].tool, "cut");
}

TEST(History, Labels) {
  const Document doc = test::sample_document();
  EXPECT_EQ(describe(move_point(doc, 0, 1, 2 - 1, {0, 0}), doc),
            "Move point 2 of stroke 2 of the front view");
  EXPECT_EQ(describe(SetStrokePoints{0, 1, {}, PointEdit::Move, 2}, doc),
            "Move point 3 of stroke 2 of the front view");
  EXPECT_EQ(describe(SetAlignment{1, {}}, doc), "Align view 2 (other)");
  EXPECT_EQ(describe(AddView{View{}}, doc), "Add a front view");
  EXPECT_EQ(describe(SetParameters{RenderParams{}}, doc), "Change the render parameters");
  VolumeEdit del;
  del.op = VolumeOp::DeleteSelected;
  EXPECT_EQ(describe(AddVolumeEdit{del}, doc),
            "Volume: delete selected");
  EXPECT_EQ(describe(SetTemplateTransform{0, {}}, doc), "Transform template 1 (bun)");
  EXPECT_EQ(describe(SetStrokeKind{0, 0, SplineKind::CatmullRom}, doc),
            "Make stroke 1 of the front view catmull-rom");
}

TEST(History, RandomEditsUndoAndRedoThroughEveryState) {
  // Property: after any sequence of (valid or refused) commands, undoing step by step visits
  // the recorded states in reverse, and redoing visits them forward again.
  std::mt19937 rng(1234);
  Document doc = test::sample_document();
  History h(1000);
  std::vector<Document> states{doc};
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  for (int i = 0; i < 300; ++i) {
    const int nv = static_cast<int>(doc.views.size());
    const int v = pick(nv + 1);  // sometimes one past the end: refused
    const int s = pick(4);
    Command c;
    switch (pick(9)) {
      case 0: c = AddStroke{v, line_stroke(pick(500)), pick(3) - 1}; break;
      case 1: c = RemoveStroke{v, s}; break;
      case 2:
        if (v < nv && s < static_cast<int>(doc.views[v].strokes.size()) &&
            !doc.views[v].strokes[s].points.empty()) {
          c = move_point(doc, v, s, 0, {pick(1000) * 1.0, pick(1000) * 1.0});
        } else {
          c = SetStrokeSnap{v, s, pick(2) == 0};
        }
        break;
      case 3: c = SetPointDepth{v, s, pick(3), pick(3), pick(2) ? std::optional<double>(pick(20) - 10.0) : std::nullopt}; break;
      case 4: c = AddSurface{Surface{{{0, 0, {}}, {v, s, {}}}, 8, {}}}; break;
      case 5: c = RemoveSurface{pick(3)}; break;
      case 6: {
        AddView add;
        add.view.photo = "p.png";
        add.view.side = ViewSide::Back;
        add.view.strokes.push_back(line_stroke(3));
        c = std::move(add);
        break;
      }
      case 7: c = RemoveView{pick(3)}; break;
      default: c = SetName{std::to_string(i)}; h.seal(); break;
    }
    const std::size_t steps_before = h.undo_count();
    if (h.apply(doc, c)) {
      if (h.undo_count() == steps_before) states.back() = doc;  // merged into the last step
      else states.push_back(doc);
      h.seal();
    }
    ASSERT_EQ(h.undo_count() + 1, states.size());
    ASSERT_TRUE(validate(doc)) << validate(doc).error().message;
  }
  ASSERT_GT(states.size(), 50u);
  for (std::size_t k = states.size() - 1; k > 0; --k) {
    ASSERT_TRUE(doc == states[k]);
    h.undo(doc);
  }
  ASSERT_TRUE(doc == states[0]);
  for (std::size_t k = 1; k < states.size(); ++k) {
    h.redo(doc);
    ASSERT_TRUE(doc == states[k]);
  }
}

// ---------------------------------------------------------------------------------------------

TEST(Dirty, EditsDirtyTheirStageAndEverythingBelow) {
  EXPECT_EQ(dirty_stages(AddView{}), kAllStages);
  EXPECT_EQ(dirty_stages(SetParameters{ImagingParams{}}), kAllStages);
  EXPECT_EQ(dirty_stages(SetViewPhoto{}), kAllStages);
  const StageMask sketch = dirty_stages(SetStrokePoints{});
  EXPECT_FALSE(has_stage(sketch, Stage::Imaging));
  EXPECT_TRUE(has_stage(sketch, Stage::Sketch));
  EXPECT_TRUE(has_stage(sketch, Stage::Render));
  EXPECT_EQ(dirty_stages(SetAlignment{}), sketch);
  EXPECT_EQ(dirty_stages(SetHead{}), sketch);
  EXPECT_EQ(dirty_stages(AddTemplate{}), from_stage(Stage::Surfaces));
  EXPECT_EQ(dirty_stages(AddVolumeEdit{}), from_stage(Stage::Volume));
  // The mask brush and the hull settings re-carve the volume; the photos' fields stay.
  for (const StageMask m : {dirty_stages(SetViewMask{}), dirty_stages(SetHull{})}) {
    EXPECT_FALSE(has_stage(m, Stage::Imaging));
    EXPECT_TRUE(has_stage(m, Stage::Volume));
  }
  EXPECT_EQ(dirty_stages(SetParameters{FieldParams{}}), from_stage(Stage::Field));
  EXPECT_EQ(dirty_stages(SetParameters{GrowthParams{}}), from_stage(Stage::Growth));
  EXPECT_EQ(dirty_stages(SetSeeds{}), from_stage(Stage::Growth));
  EXPECT_EQ(dirty_stages(MoveStylingStep{}), from_stage(Stage::Styling));
  EXPECT_EQ(dirty_stages(SetParameters{RenderParams{}}), stage_bit(Stage::Render));
  EXPECT_EQ(dirty_stages(SetName{}), 0u);
  EXPECT_EQ(from_stage(Stage::Imaging), kAllStages);
  EXPECT_EQ(kAllStages, 0xFFu);
}

TEST(Dirty, UndoAndRedoReportTheStagesTheyDirty) {
  Document doc = test::sample_document();
  History h;
  RenderParams r = doc.parameters.render;
  r.hair_color = {0.5, 0.4, 0.3};
  ASSERT_TRUE(h.apply(doc, SetParameters{r}));
  EXPECT_EQ(h.undo(doc), stage_bit(Stage::Render));
  EXPECT_EQ(h.redo(doc), stage_bit(Stage::Render));
  EXPECT_EQ(to_string(Stage::Surfaces), "surfaces");
}

}  // namespace
}  // namespace coif::project
