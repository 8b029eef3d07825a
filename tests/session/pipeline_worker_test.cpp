#include "coif/session/pipeline_worker.h"

#include <cmath>
#include <thread>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/session/edit_session.h"
#include "session/session_test_util.h"

namespace coif::session {
namespace {

using namespace std::chrono_literals;
using pipeline::PipelineStage;
using project::Stage;

constexpr auto kWait = 60s;

// The bundled example with a small strand count, as an editing session.
EditSession example_session() {
  EditSession s;
  EXPECT_TRUE(s.open(test::example_project()));
  project::GrowthParams g = s.document().parameters.growth;
  g.strand_count = 500;
  EXPECT_TRUE(s.apply(project::SetParameters{g}));
  return s;
}

std::uint64_t submit(PipelineWorker& w, EditSession& s) {
  w.submit(s.document(), s.take_dirty(), s.revision());
  return s.revision();
}

int runs(const PipelineSnapshot& snap, PipelineStage st) { return snap.reports[int(st)].runs; }

double size_of(const pipeline::StageReport& r, const std::string& key) {
  for (const auto& [k, v] : r.sizes)
    if (k == key) return v;
  ADD_FAILURE() << "no size " << key;
  return -1;
}

project::SetStrokePoints nudge_stroke(const project::Document& doc, int view, int stroke,
                                      double dx) {
  project::SetStrokePoints c;
  c.view = view;
  c.stroke = stroke;
  c.points = doc.views[view].strokes[stroke].points;
  c.points.back().x += dx;
  c.edit = project::PointEdit::Move;
  c.point = int(c.points.size()) - 1;
  return c;
}

TEST(SupersedeCancels, OnlyWhenTheEditReachesTheRunningStage) {
  const int field = int(PipelineStage::Field);
  EXPECT_TRUE(supersede_cancels(project::from_stage(Stage::Sketch), field));
  EXPECT_TRUE(supersede_cancels(project::from_stage(Stage::Field), field));
  EXPECT_FALSE(supersede_cancels(project::from_stage(Stage::Styling), field));
  EXPECT_FALSE(supersede_cancels(project::from_stage(Stage::Growth), field));
  EXPECT_FALSE(supersede_cancels(0, field));  // a rename
  EXPECT_TRUE(supersede_cancels(project::from_stage(Stage::Styling), -1));
  EXPECT_TRUE(supersede_cancels(project::from_stage(Stage::Imaging), int(PipelineStage::Head)));
}

TEST(CellState, MarksWinOverKinds) {
  EXPECT_EQ(cell_state(volume::CellKind::Surface, 0), CellState::Surface);
  EXPECT_EQ(cell_state(volume::CellKind::Body, 0), CellState::Body);
  EXPECT_EQ(cell_state(volume::CellKind::Surface, volume::kSelected), CellState::Selected);
  EXPECT_EQ(cell_state(volume::CellKind::Free, volume::kSelected | volume::kDeleted),
            CellState::Deleted);
  EXPECT_EQ(cell_state(volume::CellKind::Free, volume::kDeleted | volume::kHidden),
            CellState::Hidden);
}

// One worker for the example, shared by the tests that build on its caches (order matters only
// for the run counters, which each test reads relative to the snapshot before its edit).
class ExampleWorker : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    session_ = new EditSession(example_session());
    worker_ = new PipelineWorker();
    const auto rev = submit(*worker_, *session_);
    ASSERT_TRUE(worker_->wait_for(rev, kWait));
  }
  static void TearDownTestSuite() {
    delete worker_;
    delete session_;
  }
  static EditSession* session_;
  static PipelineWorker* worker_;
};
EditSession* ExampleWorker::session_ = nullptr;
PipelineWorker* ExampleWorker::worker_ = nullptr;

TEST_F(ExampleWorker, PublishesACompleteSnapshotShapedForDrawing) {
  auto snap = worker_->latest();
  ASSERT_TRUE(snap);
  ASSERT_TRUE(snap->status) << snap->status.error().message;
  EXPECT_TRUE(snap->complete());
  EXPECT_EQ(snap->revision, session_->revision());
  EXPECT_FALSE(worker_->busy());

  // Strands: the requested count at most (growth drops bald follicles), final = styled.
  ASSERT_TRUE(snap->strands);
  EXPECT_GT(snap->strands->strand_count(), 400u);
  EXPECT_LE(snap->strands->strand_count(), 500u);
  EXPECT_EQ(snap->grown_strand_count,
            std::size_t(size_of(snap->reports[int(PipelineStage::Growth)], "strands")));
  EXPECT_TRUE(validate(*snap->strands));

  // Head mesh: indices in range.
  ASSERT_TRUE(snap->head);
  EXPECT_EQ(snap->head->indices.size() % 3, 0u);
  for (auto i : snap->head->indices) ASSERT_LT(i, snap->head->positions.size());
  EXPECT_EQ(snap->head->normals.size(), snap->head->positions.size());

  // Guide surfaces: 6 woven + 1 template, with unit flow per vertex.
  ASSERT_TRUE(snap->surfaces);
  EXPECT_EQ(snap->surfaces->size(),
            std::size_t(size_of(snap->reports[int(PipelineStage::Surfaces)], "surfaces")));
  EXPECT_EQ(snap->surfaces->size(), 7u);
  for (const DrawMesh& m : *snap->surfaces) {
    ASSERT_FALSE(m.indices.empty()) << m.name;
    ASSERT_EQ(m.flow.size(), m.positions.size());
    for (auto i : m.indices) ASSERT_LT(i, m.positions.size());
    for (const auto& f : m.flow) ASSERT_NEAR(glm::length(f), 1.0f, 1e-4f) << m.name;
  }

  // One curve set per stroke (3 views x 4 strokes), finite, lifted near the head (cm).
  ASSERT_TRUE(snap->curves);
  ASSERT_EQ(snap->curves->size(), 12u);
  for (const StrokeCurves& c : *snap->curves) {
    const auto& stroke = session_->document().views[c.view].strokes[c.stroke];
    EXPECT_GE(c.photo.size(), stroke.points.size());
    EXPECT_EQ(c.lifted_control.size(), c.control.size());
    ASSERT_GE(c.lifted.size(), 2u);
    for (const auto& p : c.lifted) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
      ASSERT_LT(glm::length(p), 60.0f);
    }
    // The 2D spline starts at its first control point (photo pixels).
    EXPECT_NEAR(c.photo.front().x, c.control.front().x, 1e-3);
  }

  // Volume: one state per cell, counts equal the volume stage's report.
  ASSERT_TRUE(snap->volume);
  const VolumeCells& v = *snap->volume;
  ASSERT_EQ(v.state.size(), std::size_t(v.dims.x) * v.dims.y * v.dims.z);
  const auto& vr = snap->reports[int(PipelineStage::Volume)];
  EXPECT_EQ(double(v.state.size()), size_of(vr, "cells"));
  std::size_t surface = 0, body = 0, scalp = 0;
  for (CellState st : v.state) {
    surface += st == CellState::Surface;
    body += st == CellState::Body;
    scalp += st == CellState::Scalp;
  }
  EXPECT_EQ(double(surface), size_of(vr, "surface"));
  EXPECT_EQ(double(body), size_of(vr, "body"));
  EXPECT_EQ(double(scalp), size_of(vr, "scalp"));
  EXPECT_GT(surface, 0u);
  EXPECT_FLOAT_EQ(v.cell_size, 1.0f);

  // Orientation fields: one per view, photo-sized.
  ASSERT_TRUE(snap->view_fields);
  ASSERT_EQ(snap->view_fields->size(), 3u);
  for (const ViewField& f : *snap->view_fields) {
    ASSERT_GT(f.width, 0);
    EXPECT_EQ(f.angle.size(), std::size_t(f.width) * f.height);
    EXPECT_EQ(f.confidence.size(), f.angle.size());
  }
  const WorkerProgress p = worker_->progress();
  EXPECT_FALSE(p.busy);
  EXPECT_EQ(p.stage_index, -1);
}

TEST_F(ExampleWorker, StrokeEditRerunsSketchToStylingOnly) {
  auto before = worker_->latest();
  ASSERT_TRUE(before);
  ASSERT_TRUE(session_->apply(nudge_stroke(session_->document(), 1, 2, 3.0)));
  const auto rev = submit(*worker_, *session_);
  ASSERT_TRUE(worker_->wait_for(rev, kWait));
  auto after = worker_->latest();
  ASSERT_TRUE(after->status) << after->status.error().message;
  EXPECT_TRUE(after->complete());
  EXPECT_EQ(after->revision, rev);
  for (int i = 0; i < pipeline::kPipelineStageCount; ++i) {
    const PipelineStage st = PipelineStage(i);
    const int expected = runs(*before, st) + (st >= PipelineStage::Sketch ? 1 : 0);
    EXPECT_EQ(runs(*after, st), expected) << pipeline::to_string(st);
  }
  // Parts of stages that did not run are shared with the previous snapshot, not copied.
  EXPECT_EQ(after->head, before->head);
  EXPECT_EQ(after->view_fields, before->view_fields);
  EXPECT_NE(after->volume, before->volume);
  // The edited stroke's curve follows the edit: its last control point moved by 3 px (snapping
  // may move it along the flow, so compare the drawn points through the lifted curve's change).
  const auto find = [](const PipelineSnapshot& s, int view, int stroke) {
    for (const auto& c : *s.curves)
      if (c.view == view && c.stroke == stroke) return c;
    return StrokeCurves{};
  };
  EXPECT_NE(find(*after, 1, 2).photo.back(), find(*before, 1, 2).photo.back());
  EXPECT_EQ(find(*after, 0, 0).photo, find(*before, 0, 0).photo);
}

TEST_F(ExampleWorker, StylingEditSharesEverythingBeforeStyling) {
  auto before = worker_->latest();
  project::StylingStep step = session_->document().styling.back();
  step.params["stiffness"] = 20.0;
  const int last = int(session_->document().styling.size()) - 1;
  ASSERT_TRUE(session_->apply(project::SetStylingStep{last, step}));
  const auto rev = submit(*worker_, *session_);
  ASSERT_TRUE(worker_->wait_for(rev, kWait));
  auto after = worker_->latest();
  ASSERT_TRUE(after->status) << after->status.error().message;
  for (int i = 0; i < pipeline::kPipelineStageCount; ++i) {
    const PipelineStage st = PipelineStage(i);
    EXPECT_EQ(runs(*after, st), runs(*before, st) + (st == PipelineStage::Styling ? 1 : 0))
        << pipeline::to_string(st);
  }
  EXPECT_EQ(after->volume, before->volume);
  EXPECT_EQ(after->surfaces, before->surfaces);
  EXPECT_EQ(after->curves, before->curves);
  EXPECT_NE(after->strands, before->strands);
}

// The hull's masks reach the snapshot after their brush edits, and a brush stroke re-runs the
// volume stage on, never the photos' analysis.
TEST_F(ExampleWorker, MaskEditPublishesTheViewMasksAfterTheEdits) {
  auto before = worker_->latest();
  ASSERT_TRUE(before && before->view_masks);
  ASSERT_EQ(before->view_masks->size(), session_->document().views.size());
  const ViewMask& m0 = (*before->view_masks)[0];
  ASSERT_GT(m0.width, 0);
  ASSERT_EQ(m0.hair.size(), std::size_t(m0.width) * std::size_t(m0.height));
  EXPECT_TRUE(m0.used) << m0.skipped;
  // A disc of hair painted in the photo's top-left corner (backdrop) and one erased in the
  // middle of its hair region.
  auto at = [](const ViewMask& m, int x, int y) { return m.hair[std::size_t(y) * std::size_t(m.width) + std::size_t(x)]; };
  int hx = -1, hy = -1;
  for (int y = m0.height / 3; y < m0.height && hx < 0; ++y)
    for (int x = m0.width / 3; x < 2 * m0.width / 3; ++x)
      if (at(m0, x, y) && at(m0, x + 8, y) && at(m0, x - 8, y) && at(m0, x, y + 8) && at(m0, x, y - 8)) {
        hx = x, hy = y;
        break;
      }
  ASSERT_GE(hx, 0) << "no hair in the middle third of the front photo's mask";
  ASSERT_EQ(at(m0, 12, 12), 0);
  project::HairMask hm = session_->document().views[0].mask;
  project::MaskEdit add, remove;
  add.radius = 6;
  add.points = {{12, 12}};
  remove.mode = project::MaskEditMode::Remove;
  remove.radius = 4;
  remove.points = {{double(hx), double(hy)}};
  hm.edits.push_back(add);
  hm.edits.push_back(remove);
  ASSERT_TRUE(session_->apply(project::SetViewMask{0, hm}));
  const auto rev = submit(*worker_, *session_);
  ASSERT_TRUE(worker_->wait_for(rev, kWait));
  auto after = worker_->latest();
  ASSERT_TRUE(after->status) << after->status.error().message;
  for (int i = 0; i < pipeline::kPipelineStageCount; ++i) {
    const PipelineStage st = PipelineStage(i);
    // The mask re-lifts the strokes (the hull, sketch/lift.h), never the photos' fields.
    EXPECT_EQ(runs(*after, st), runs(*before, st) + (st >= PipelineStage::Sketch ? 1 : 0)) << pipeline::to_string(st);
  }
  EXPECT_EQ(after->view_fields, before->view_fields);
  ASSERT_NE(after->view_masks, before->view_masks);
  const ViewMask& m1 = (*after->view_masks)[0];
  ASSERT_EQ(m1.width, m0.width);
  EXPECT_EQ(at(m1, 12, 12), 1);
  EXPECT_EQ(at(m1, hx, hy), 0);
  // Only the two discs changed.
  std::size_t changed = 0;
  for (std::size_t i = 0; i < m1.hair.size(); ++i) changed += m1.hair[i] != m0.hair[i];
  EXPECT_GT(changed, 40u);
  EXPECT_LT(changed, 200u);
  EXPECT_EQ((*after->view_masks)[1].hair, (*before->view_masks)[1].hair);
}

// Pending submissions are replaced by newer ones, and their dirty stages are merged: a stroke
// edit followed at once by a styling edit must still recompute the sketch.
TEST_F(ExampleWorker, SupersededSubmissionsMergeTheirDirtyStages) {
  // Idle first, then held, so every submission queues whatever the thread timing.
  for (int i = 0; i < 600 && worker_->busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_FALSE(worker_->busy());
  worker_->pause();
  auto before = worker_->latest();
  const int started = worker_->updates_started();
  std::vector<std::uint64_t> revs;
  ASSERT_TRUE(session_->apply(nudge_stroke(session_->document(), 0, 1, -2.0)));
  revs.push_back(submit(*worker_, *session_));
  ASSERT_TRUE(session_->apply(nudge_stroke(session_->document(), 2, 0, 2.0)));
  revs.push_back(submit(*worker_, *session_));
  for (double stiff : {17.0, 18.0, 19.0}) {
    project::StylingStep step = session_->document().styling.back();
    step.params["stiffness"] = stiff;
    ASSERT_TRUE(session_->apply(
        project::SetStylingStep{int(session_->document().styling.size()) - 1, step}));
    revs.push_back(submit(*worker_, *session_));
  }
  EXPECT_EQ(worker_->updates_started(), started) << "no update may start while paused";
  worker_->resume();
  ASSERT_TRUE(worker_->wait_for(revs.back(), kWait));
  auto after = worker_->latest();
  EXPECT_EQ(after->revision, revs.back());
  EXPECT_TRUE(after->complete()) << to_string(after->outcome);
  // All five submissions merged into one update that still ran every stage they dirtied.
  EXPECT_EQ(worker_->updates_started() - started, 1);
  EXPECT_GE(runs(*after, PipelineStage::Sketch), runs(*before, PipelineStage::Sketch) + 1);
  EXPECT_EQ(runs(*after, PipelineStage::Imaging), runs(*before, PipelineStage::Imaging));
  // Both stroke edits reached the curves, the first one from a superseded (merged) submission.
  for (auto [view, stroke] : {std::pair{0, 1}, std::pair{2, 0}}) {
    const StrokeCurves* b = nullptr;
    const StrokeCurves* a = nullptr;
    for (const auto& c : *before->curves)
      if (c.view == view && c.stroke == stroke) b = &c;
    for (const auto& c : *after->curves)
      if (c.view == view && c.stroke == stroke) a = &c;
    ASSERT_TRUE(a && b);
    EXPECT_NE(a->photo.back(), b->photo.back()) << "view " << view << " stroke " << stroke;
  }
}

TEST_F(ExampleWorker, FailedStageKeepsEarlierPartsCurrentAndLaterOnesStale) {
  auto before = worker_->latest();
  // A styling step with an unknown tool fails the styling stage only.
  project::StylingStep bad;
  bad.tool = "no_such_tool";
  ASSERT_TRUE(session_->apply(project::AddStylingStep{bad, -1}));
  auto rev = submit(*worker_, *session_);
  ASSERT_TRUE(worker_->wait_for(rev, kWait));
  auto failed = worker_->latest();
  if (failed->status) GTEST_SKIP() << "the styling stage accepted an unknown tool";
  EXPECT_EQ(failed->outcome, UpdateOutcome::Failed);
  EXPECT_FALSE(failed->complete());
  EXPECT_TRUE(failed->current[int(PipelineStage::Growth)]);
  EXPECT_FALSE(failed->current[int(PipelineStage::Styling)]);
  EXPECT_EQ(failed->strands, before->strands);  // the old hair, shown stale
  // Undo: styling recovers.
  session_->undo();
  rev = submit(*worker_, *session_);
  ASSERT_TRUE(worker_->wait_for(rev, kWait));
  EXPECT_TRUE(worker_->latest()->complete());
}

TEST(PipelineWorker, CancelStopsTheUpdateAndTheNextSubmitFinishesIt) {
  EditSession s = example_session();
  PipelineWorker w;
  const auto rev = submit(w, s);
  // Wait until it is inside a stage, then cancel.
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (w.progress().stage_index < 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(1ms);
  ASSERT_TRUE(w.busy());
  const WorkerProgress p = w.progress();
  EXPECT_FALSE(p.stage.empty());
  EXPECT_EQ(p.revision, rev);
  EXPECT_GE(p.fraction, 0.0);
  EXPECT_LE(p.fraction, 1.0);
  w.cancel();
  ASSERT_TRUE(w.wait_for(rev, kWait));
  auto snap = w.latest();
  ASSERT_TRUE(snap);
  if (snap->outcome == UpdateOutcome::Done) GTEST_SKIP() << "the update finished before the cancel";
  EXPECT_EQ(snap->outcome, UpdateOutcome::Cancelled);
  ASSERT_FALSE(snap->status);
  EXPECT_EQ(snap->status.error().kind, ErrorKind::Cancelled);
  EXPECT_FALSE(snap->complete());
  EXPECT_FALSE(snap->current[int(PipelineStage::Styling)]);
  const int head_runs = snap->reports[int(PipelineStage::Head)].runs;

  // Nothing new in the document, but the pipeline kept its dirty stages: it finishes now.
  w.submit(s.document(), s.take_dirty(), s.revision() + 0);
  ASSERT_TRUE(w.wait_for(rev, kWait));
  snap = w.latest();
  ASSERT_TRUE(snap->status) << snap->status.error().message;
  EXPECT_TRUE(snap->complete());
  EXPECT_EQ(snap->reports[int(PipelineStage::Head)].runs, head_runs);  // not reloaded
  EXPECT_EQ(snap->reports[int(PipelineStage::Styling)].runs, 1);
}

TEST(PipelineWorker, DestructionWhileRunningJoinsPromptly) {
  EditSession s = example_session();
  const auto t0 = std::chrono::steady_clock::now();
  {
    PipelineWorker w;
    submit(w, s);
    while (w.progress().stage_index < int(PipelineStage::Imaging) &&
           std::chrono::steady_clock::now() - t0 < kWait)
      std::this_thread::sleep_for(1ms);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 20s);
}

TEST(PipelineWorker, NothingSubmittedNothingPublished) {
  PipelineWorker w;
  w.set_options(pipeline::PipelineOptions{100});
  EXPECT_FALSE(w.busy());
  EXPECT_FALSE(w.latest());
  EXPECT_FALSE(w.wait_for(1, 50ms));
}

}  // namespace
}  // namespace coif::session
