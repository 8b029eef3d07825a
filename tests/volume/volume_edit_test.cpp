#include "coif/volume/volume_edit.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace coif::volume {
namespace {

// 10 x 10 x 10 cells of 1 cm over [0, 10]^3: cell (i, j, k) has centre (i, j, k) + 0.5.
Volume cube() {
  auto v = make_volume({{0, 0, 0}, {10, 10, 10}, 1.0}, nullptr);
  EXPECT_TRUE(v.has_value());
  return std::move(*v);
}

std::int64_t count_mark(const Volume& v, std::uint8_t bit) {
  std::int64_t n = 0;
  for (std::uint8_t m : v.marks) n += (m & bit) != 0;
  return n;
}

TEST(VolumeEdit, SelectBoxAndSphereByCellCentre) {
  Volume v = cube();
  const std::vector<VolumeEdit> edits = {SelectBox{{0, 0, 0}, {2, 2, 2}, SelectMode::Add}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_mark(v, kSelected), 8);  // centres 0.5 and 1.5 on each axis
  const glm::dvec3 c(5, 5, 5);
  const std::vector<VolumeEdit> sphere = {SelectSphere{c, 2.0, SelectMode::Add}};
  ASSERT_TRUE(apply_edits(v, sphere).has_value());  // replay starts afresh
  std::int64_t expected = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const bool in = glm::length(v.grid.center(v.grid.coords(i)) - c) <= 2.0;
    expected += in;
    EXPECT_EQ((v.marks[i] & kSelected) != 0, in);
  }
  EXPECT_EQ(count_mark(v, kSelected), expected);
  EXPECT_GT(expected, 8);
}

TEST(VolumeEdit, UnselectTakesCellsOutOfTheSelection) {
  Volume v = cube();
  const std::vector<VolumeEdit> edits = {
      SelectBox{{0, 0, 0}, {10, 10, 10}, SelectMode::Add},
      SelectBox{{0, 0, 0}, {5, 10, 10}, SelectMode::Remove},
      SelectSphere{{0.5, 0.5, 0.5}, 0.1, SelectMode::Add}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_mark(v, kSelected), 500 + 1);
  EXPECT_TRUE(v.marks[v.grid.index(0, 0, 0)] & kSelected);
  EXPECT_FALSE(v.marks[v.grid.index(1, 0, 0)] & kSelected);
  EXPECT_TRUE(v.marks[v.grid.index(7, 3, 3)] & kSelected);
}

TEST(VolumeEdit, DeleteSelectedAndUnselected) {
  Volume v = cube();
  std::vector<VolumeEdit> edits = {SelectBox{{0, 0, 0}, {3, 10, 10}, SelectMode::Add},
                                   DeleteCells{Target::Selected}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_cells(v).deleted, 300);
  EXPECT_EQ(count_mark(v, kSelected), 0);  // deleted cells leave the selection
  EXPECT_TRUE(v.removed(v.grid.index(2, 5, 5)));
  EXPECT_FALSE(v.removed(v.grid.index(3, 5, 5)));

  edits = {SelectBox{{0, 0, 0}, {3, 10, 10}, SelectMode::Add}, DeleteCells{Target::Unselected}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_cells(v).deleted, 700);
  EXPECT_EQ(count_cells(v).free, 300);
  EXPECT_FALSE(v.removed(v.grid.index(2, 5, 5)));
}

TEST(VolumeEdit, HiddenCellsAreSafeFromSelectionAndDeletion) {
  Volume v = cube();
  const std::vector<VolumeEdit> edits = {
      SelectBox{{0, 0, 0}, {5, 10, 10}, SelectMode::Add},
      Hide{Target::Selected},                                  // left half hidden
      SelectBox{{0, 0, 0}, {10, 10, 10}, SelectMode::Add},     // only the right half selects
      DeleteCells{Target::Selected},                           // right half gone
      UnhideAll{}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  const VolumeCounts c = count_cells(v);
  EXPECT_EQ(c.deleted, 500);
  EXPECT_EQ(c.free, 500);
  EXPECT_EQ(c.hidden, 0);
  EXPECT_EQ(c.selected, 0);
  EXPECT_FALSE(v.removed(v.grid.index(0, 0, 0)));
  EXPECT_TRUE(v.removed(v.grid.index(9, 0, 0)));

  // Hide unselected, then delete unselected: nothing visible is unselected, nothing goes.
  const std::vector<VolumeEdit> keep = {
      SelectSphere{{5, 5, 5}, 3.0, SelectMode::Add}, Hide{Target::Unselected},
      DeleteCells{Target::Unselected}};
  ASSERT_TRUE(apply_edits(v, keep).has_value());
  EXPECT_EQ(count_cells(v).deleted, 0);
  EXPECT_EQ(count_cells(v).hidden, 1000 - count_cells(v).selected);
}

TEST(VolumeEdit, UndoStepsBackAndResetRestoresTheOriginalVolume) {
  Volume v = cube();
  const VolumeEdit sel = SelectBox{{0, 0, 0}, {2, 10, 10}, SelectMode::Add};
  const VolumeEdit del = DeleteCells{Target::Selected};
  std::vector<VolumeEdit> edits = {sel, del, Undo{}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_cells(v).deleted, 0);
  EXPECT_EQ(count_mark(v, kSelected), 200);  // the selection is back, the delete undone

  edits = {sel, del, Undo{}, Undo{}, Undo{}};  // extra undos do nothing
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_mark(v, 0xff), 0);

  edits = {sel, del, Reset{}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_cells(v).free, 1000);
  EXPECT_EQ(count_mark(v, 0xff), 0);

  edits = {sel, del, Reset{}, Undo{}};  // undoing the reset brings the deletion back
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_EQ(count_cells(v).deleted, 200);

  const auto eff = effective_edits(std::vector<VolumeEdit>{sel, del, Reset{}, sel});
  ASSERT_EQ(eff.size(), 1u);
  EXPECT_EQ(describe(eff[0]), "select box");
}

// The photo hull's carve is not an artist's edit: replaying edits, and Reset among them,
// leave it as it was, whether the carve ran before or after them.
TEST(VolumeEdit, ReplayAndResetKeepTheHullsCarve) {
  Volume v = cube();
  for (std::int64_t i = 0; i < 100; ++i) v.marks[i] = kCarved;
  const VolumeEdit sel = SelectBox{{0, 0, 0}, {10, 10, 10}, SelectMode::Add};
  ASSERT_TRUE(apply_edits(v, std::vector<VolumeEdit>{sel, DeleteCells{Target::Selected}}).has_value());
  EXPECT_EQ(count_mark(v, kCarved), 100);
  ASSERT_TRUE(apply_edits(v, std::vector<VolumeEdit>{sel, DeleteCells{Target::Selected}, Reset{}})
                  .has_value());
  EXPECT_EQ(count_mark(v, kCarved), 100);
  EXPECT_EQ(count_mark(v, kDeleted | kSelected | kHidden), 0);
  EXPECT_TRUE(v.removed(0));
  EXPECT_TRUE(v.wall(0));
  EXPECT_FALSE(v.unknown(0));
  EXPECT_TRUE(v.unknown(100));
}

TEST(VolumeEdit, ResetKeepsBodyCellsAndBringsBackConstraints) {
  Volume v = cube();
  v.kind[0] = CellKind::Body;
  v.kind[1] = CellKind::Surface;
  v.direction[1] = {0, -1, 0};
  const std::vector<VolumeEdit> edits = {SelectBox{{0, 0, 0}, {10, 10, 10}, SelectMode::Add},
                                         DeleteCells{Target::Selected}};
  ASSERT_TRUE(apply_edits(v, edits).has_value());
  EXPECT_FALSE(v.marks[0] & kDeleted);  // body cells are never selected or deleted
  EXPECT_TRUE(v.removed(0));
  EXPECT_TRUE(v.removed(1));
  ASSERT_TRUE(apply_edits(v, std::vector<VolumeEdit>{edits[0], edits[1], Reset{}}).has_value());
  EXPECT_TRUE(v.removed(0));
  EXPECT_TRUE(v.constrained(1));
  EXPECT_EQ(v.direction[1].y, -1.0f);
}

TEST(VolumeEdit, RefusesBadEditsNamingThemBeforeChangingAnything) {
  Volume v = cube();
  ASSERT_TRUE(apply_edits(v, std::vector<VolumeEdit>{SelectBox{{0, 0, 0}, {10, 10, 10}}})
                  .has_value());
  const std::vector<VolumeEdit> bad = {ClearSelection{},
                                       SelectSphere{{0, 0, 0}, -1.0, SelectMode::Add}};
  auto r = apply_edits(v, bad);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("volume edit 1 (select sphere)"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(count_mark(v, kSelected), 1000);  // untouched
  const std::vector<VolumeEdit> inverted = {SelectBox{{5, 0, 0}, {1, 1, 1}}};
  EXPECT_FALSE(apply_edits(v, inverted).has_value());
  const std::vector<VolumeEdit> nan_box = {SelectBox{{NAN, 0, 0}, {1, 1, 1}}};
  EXPECT_FALSE(apply_edits(v, nan_box).has_value());
}

}  // namespace
}  // namespace coif::volume
