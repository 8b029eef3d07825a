#include "coif/session/edit_session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "coif/project/project_io.h"
#include "session/session_test_util.h"

namespace coif::session {
namespace {

using project::Stage;
using test::TempDir;

project::SetStrokePoints move_point(int point, glm::dvec2 to, const project::Document& doc) {
  project::SetStrokePoints c;
  c.points = doc.views[0].strokes[0].points;
  c.points[point] = to;
  c.edit = project::PointEdit::Move;
  c.point = point;
  return c;
}

TEST(EditSession, StartsUntitledUnmodifiedWithEverythingDirty) {
  EditSession s;
  EXPECT_FALSE(s.path());
  EXPECT_FALSE(s.is_modified());
  EXPECT_EQ(s.title(), "Untitled");
  EXPECT_FALSE(s.can_undo());
  EXPECT_EQ(s.take_dirty(), project::kAllStages);
  EXPECT_EQ(s.take_dirty(), 0u);
}

TEST(EditSession, ApplyUndoRedoTrackRevisionModifiedAndDirty) {
  EditSession s(test::one_stroke_document());
  s.take_dirty();
  const auto r0 = s.revision();
  const project::Document before = s.document();

  ASSERT_TRUE(s.apply(move_point(1, {25.0, 45.0}, s.document())));
  EXPECT_GT(s.revision(), r0);
  EXPECT_TRUE(s.is_modified());
  EXPECT_EQ(s.title(), "Untitled*");
  EXPECT_EQ(s.document().views[0].strokes[0].points[1], glm::dvec2(25.0, 45.0));
  EXPECT_EQ(s.take_dirty(), project::from_stage(Stage::Sketch));
  EXPECT_TRUE(s.can_undo());
  EXPECT_FALSE(s.undo_label().empty());

  const auto r1 = s.revision();
  EXPECT_EQ(s.undo(), project::from_stage(Stage::Sketch));
  EXPECT_GT(s.revision(), r1);
  EXPECT_EQ(s.document(), before);
  EXPECT_FALSE(s.is_modified());  // back at the starting state
  EXPECT_TRUE(s.can_redo());
  EXPECT_EQ(s.pending_dirty(), project::from_stage(Stage::Sketch));

  EXPECT_EQ(s.redo(), project::from_stage(Stage::Sketch));
  EXPECT_TRUE(s.is_modified());
  EXPECT_EQ(s.document().views[0].strokes[0].points[1], glm::dvec2(25.0, 45.0));
  // Nothing more to redo: no change, no new revision.
  const auto r2 = s.revision();
  EXPECT_EQ(s.redo(), 0u);
  EXPECT_EQ(s.revision(), r2);
}

TEST(EditSession, DirtyIsTheUnionUntilTaken) {
  EditSession s(test::one_stroke_document());
  s.take_dirty();
  project::GrowthParams g;
  g.strand_count = 10;
  ASSERT_TRUE(s.apply(project::SetParameters{g}));
  EXPECT_EQ(s.pending_dirty(), project::from_stage(Stage::Growth));
  ASSERT_TRUE(s.apply(move_point(0, {11.0, 12.0}, s.document())));
  EXPECT_EQ(s.take_dirty(), project::from_stage(Stage::Sketch));  // Sketch..: includes Growth
  EXPECT_EQ(s.take_dirty(), 0u);
}

TEST(EditSession, FailedApplyChangesNothing) {
  EditSession s(test::one_stroke_document());
  s.take_dirty();
  const auto r = s.revision();
  project::RemoveStroke bad{0, 7};
  const Status st = s.apply(bad);
  ASSERT_FALSE(st);
  EXPECT_FALSE(st.error().message.empty());
  EXPECT_EQ(s.revision(), r);
  EXPECT_FALSE(s.is_modified());
  EXPECT_FALSE(s.can_undo());
  EXPECT_EQ(s.take_dirty(), 0u);
}

TEST(EditSession, DragMergesUntilSealed) {
  EditSession s(test::one_stroke_document());
  ASSERT_TRUE(s.apply(move_point(1, {21.0, 41.0}, s.document())));
  ASSERT_TRUE(s.apply(move_point(1, {22.0, 42.0}, s.document())));
  EXPECT_EQ(s.history().undo_count(), 1u);
  s.seal();
  ASSERT_TRUE(s.apply(move_point(1, {23.0, 43.0}, s.document())));
  EXPECT_EQ(s.history().undo_count(), 2u);
}

TEST(EditSession, SaveOpenRoundTripAndTitle) {
  TempDir dir("save_open");
  EditSession s(test::one_stroke_document());
  EXPECT_FALSE(s.save());  // untitled: Save As needed
  ASSERT_TRUE(s.apply(project::SetName{"renamed"}));
  const auto path = dir.path / "hair.coif";
  ASSERT_TRUE(s.save_as(path));
  EXPECT_FALSE(s.is_modified());
  EXPECT_EQ(s.title(), "hair.coif");
  ASSERT_TRUE(s.path());
  EXPECT_EQ(s.path()->filename(), "hair.coif");

  ASSERT_TRUE(s.apply(project::SetName{"again"}));
  EXPECT_EQ(s.title(), "hair.coif*");
  ASSERT_TRUE(s.save());
  EXPECT_FALSE(s.is_modified());
  EXPECT_TRUE(std::filesystem::exists(dir.path / "hair.coif.bak"));

  EditSession t;
  t.take_dirty();
  ASSERT_TRUE(t.open(path));
  EXPECT_EQ(t.document(), s.document());
  EXPECT_EQ(t.document().base_dir, dir.path);
  EXPECT_FALSE(t.can_undo());
  EXPECT_FALSE(t.is_modified());
  EXPECT_EQ(t.take_dirty(), project::kAllStages);
}

TEST(EditSession, OpenErrorNamesTheFileAndKeepsTheSession) {
  TempDir dir("open_error");
  EditSession s(test::one_stroke_document());
  ASSERT_TRUE(s.apply(project::SetName{"mine"}));
  const auto r = s.revision();
  const auto bad = dir.path / "broken.coif";
  test::write_file(bad, "{ \"format\": \"coif-project\", ");
  const Status st = s.open(bad);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("broken.coif"), std::string::npos) << st.error().message;
  const Status missing = s.open(dir.path / "nope.coif");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("nope.coif"), std::string::npos);
  EXPECT_EQ(s.revision(), r);
  EXPECT_EQ(s.document().name, "mine");
  EXPECT_TRUE(s.can_undo());
}

TEST(EditSession, OpenDoesNotRequireThePhotos) {
  TempDir dir("open_missing_photo");
  ASSERT_TRUE(project::save_project(test::one_stroke_document(), dir.path / "p.coif"));
  EditSession s;
  EXPECT_TRUE(s.open(dir.path / "p.coif"));  // front.png does not exist
}

// A save that fails must leave the document, the modified flag and the old file as they were.
// "<file>.bak" being a non-empty folder makes keeping the backup fail even for root.
TEST(EditSession, FailedSaveKeepsOldFileAndModifiedFlag) {
  TempDir dir("failed_save");
  const auto path = dir.path / "hair.coif";
  EditSession s(test::one_stroke_document());
  ASSERT_TRUE(s.save_as(path));
  const std::string old_bytes = test::read_file(path);
  ASSERT_TRUE(s.apply(project::SetName{"unsaved change"}));
  std::filesystem::create_directories(dir.path / "hair.coif.bak" / "blocker");

  const auto r = s.revision();
  const Status st = s.save();
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("hair.coif"), std::string::npos) << st.error().message;
  EXPECT_TRUE(s.is_modified());
  EXPECT_EQ(s.title(), "hair.coif*");
  EXPECT_EQ(s.document().name, "unsaved change");
  EXPECT_EQ(s.revision(), r);
  EXPECT_EQ(test::read_file(path), old_bytes);
  EXPECT_TRUE(s.can_undo());
}

TEST(EditSession, FailedSaveInReadOnlyFolder) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  TempDir dir("readonly_save");
  const auto path = dir.path / "hair.coif";
  EditSession s(test::one_stroke_document());
  ASSERT_TRUE(s.save_as(path));
  const std::string old_bytes = test::read_file(path);
  ASSERT_TRUE(s.apply(project::SetName{"unsaved change"}));
  std::filesystem::permissions(dir.path, std::filesystem::perms::owner_read |
                                             std::filesystem::perms::owner_exec);
  EXPECT_FALSE(s.save());
  std::filesystem::permissions(dir.path, std::filesystem::perms::owner_all);
  EXPECT_TRUE(s.is_modified());
  EXPECT_EQ(test::read_file(path), old_bytes);
}

TEST(EditSession, FailedSaveAsChangesNothing) {
  TempDir dir("failed_save_as");
  EditSession s(test::one_stroke_document());
  ASSERT_TRUE(s.apply(project::SetName{"x"}));
  const auto r = s.revision();
  EXPECT_FALSE(s.save_as(dir.path / "no_such_folder" / "hair.coif"));
  EXPECT_FALSE(s.path());
  EXPECT_TRUE(s.is_modified());
  EXPECT_TRUE(s.can_undo());
  EXPECT_EQ(s.revision(), r);
}

TEST(EditSession, SaveAsElsewhereRebasesRelativePaths) {
  TempDir dir("save_as_rebase");
  std::filesystem::create_directories(dir.path / "a");
  std::filesystem::create_directories(dir.path / "b" / "c");
  project::Document doc = test::one_stroke_document();
  doc.base_dir = dir.path / "a";
  EditSession s(doc, dir.path / "a" / "hair.coif");
  ASSERT_TRUE(s.apply(project::SetName{"x"}));
  const auto r = s.revision();
  ASSERT_TRUE(s.save_as(dir.path / "b" / "c" / "hair.coif"));
  // Same photo file, named from the new folder.
  EXPECT_EQ(s.document().views[0].photo, "../../a/front.png");
  EXPECT_EQ(project::resolve_path(s.document(), s.document().views[0].photo).lexically_normal(),
            (dir.path / "a" / "front.png").lexically_normal());
  EXPECT_GT(s.revision(), r);
  EXPECT_FALSE(s.can_undo());  // the history held the old relative paths
  auto reread = project::load_project(dir.path / "b" / "c" / "hair.coif", {false, nullptr});
  ASSERT_TRUE(reread);
  EXPECT_EQ(reread->views[0].photo, "../../a/front.png");
}

TEST(EditSession, SaveAsSameFolderKeepsHistory) {
  TempDir dir("save_as_same");
  project::Document doc = test::one_stroke_document();
  doc.base_dir = dir.path;
  EditSession s(doc, dir.path / "one.coif");
  ASSERT_TRUE(s.apply(project::SetName{"x"}));
  ASSERT_TRUE(s.save_as(dir.path / "two.coif"));
  EXPECT_TRUE(s.can_undo());
  EXPECT_EQ(s.document().views[0].photo, "front.png");
  EXPECT_EQ(s.title(), "two.coif");
  // Undo after a save makes the document modified again.
  s.undo();
  EXPECT_TRUE(s.is_modified());
}

TEST(EditSession, ResetForcesModifiedUntilSaved) {
  TempDir dir("reset");
  EditSession s;
  s.reset(test::one_stroke_document(), dir.path / "r.coif", true);
  EXPECT_TRUE(s.is_modified());
  EXPECT_EQ(s.title(), "r.coif*");
  EXPECT_FALSE(s.can_undo());
  ASSERT_TRUE(s.save());
  EXPECT_FALSE(s.is_modified());
}

}  // namespace
}  // namespace coif::session
