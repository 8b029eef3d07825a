#include <algorithm>
// photo_hull.h: the carve removes exactly the cells whose centres project outside a known
// silhouette (discs seen from the front and the side), never surface cells, nothing outside the
// photo, and refuses a carve that would leave no hair.
#include "coif/volume/photo_hull.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace coif::volume {
namespace {

Volume empty_volume(glm::ivec3 dims, double cell, glm::dvec3 origin) {
  Volume v;
  v.grid.origin = origin;
  v.grid.cell = cell;
  v.grid.dims = dims;
  const auto n = std::size_t(v.grid.count());
  v.kind.assign(n, CellKind::Free);
  v.marks.assign(n, 0);
  v.direction.assign(n, glm::vec3(0.0f));
  return v;
}

// A view looking along -axis_toward with a disc of `radius_cm` (centre `center_uv`, head-view
// cm) as its hair: map pixels of `cm_per_px` over a `size` px square centred on the origin.
// distance_px is the exact distance from each pixel centre to the disc (0 inside).
HullView disc_view(glm::dvec3 right, glm::dvec2 center_uv, double radius_cm, double cm_per_px,
                   int size) {
  HullView v;
  v.width = v.height = size;
  v.cm_per_pixel = cm_per_px;
  // x = u / s + size/2, y = -v / s + size/2 (rows go down).
  v.to_x = right / cm_per_px;
  v.to_y = glm::dvec3(0, -1, 0) / cm_per_px;
  v.offset = {size / 2.0, size / 2.0};
  v.distance_px.resize(std::size_t(size) * size);
  const glm::dvec2 c(center_uv.x / cm_per_px + size / 2.0, -center_uv.y / cm_per_px + size / 2.0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double d = glm::length(glm::dvec2(x + 0.5, y + 0.5) - c) - radius_cm / cm_per_px;
      v.distance_px[std::size_t(y) * size + x] = float(std::max(0.0, d));
    }
  v.name = "test view";
  return v;
}

// What the rule says for one cell and one view, evaluated independently of the carve's code:
// the pixel under the projected centre, its distance against the margin.
bool view_rejects(const HullView& v, glm::dvec3 p, double margin_cm) {
  const double x = glm::dot(v.to_x, p) + v.offset.x, y = glm::dot(v.to_y, p) + v.offset.y;
  const int xi = std::clamp(int(std::floor(x)), 0, v.width - 1);   // beyond the frame: its border
  const int yi = std::clamp(int(std::floor(y)), 0, v.height - 1);
  const double border = v.distance_px[std::size_t(yi) * v.width + std::size_t(xi)];
  const double out = glm::length(glm::dvec2(x, y) - glm::clamp(glm::dvec2(x, y), glm::dvec2(0.0),
                                                               glm::dvec2(v.width, v.height)));
  if (out > 0 && border <= 0) return false;   // hair reaching the frame goes on past it
  return std::sqrt(border * border + out * out) > margin_cm / v.cm_per_pixel;
}

TEST(PhotoHull, CarvesExactlyTheCellsOutsideTwoDiscs) {
  Volume v = empty_volume({40, 40, 40}, 1.0, glm::dvec3(-20.0));
  // Front view (right = +x) sees a disc of 8 cm at (2, 1); the left view (right = -z) one of
  // 10 cm at (0, 0). The hull is the intersection of the two cylinders.
  const std::vector<HullView> views = {disc_view({1, 0, 0}, {2.0, 1.0}, 8.0, 0.25, 200),
                                       disc_view({0, 0, -1}, {0.0, 0.0}, 10.0, 0.2, 260)};
  // Some cells are already body or surface.
  for (int i = 0; i < 5; ++i) v.kind[std::size_t(v.grid.index(i, 0, 0))] = CellKind::Body;
  const std::int64_t surface_cell = v.grid.index(0, 39, 39);  // far outside both discs
  v.kind[std::size_t(surface_cell)] = CellKind::Surface;
  const double margin = 1.0;
  const HullResult r = carve_photo_hull(v, views, margin);
  ASSERT_TRUE(r.applied);

  std::int64_t expected = 0, inside_both = 0;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const std::int64_t c = v.grid.index(i, j, k);
        const glm::dvec3 p = v.grid.center({i, j, k});
        const bool out = view_rejects(views[0], p, margin) || view_rejects(views[1], p, margin);
        const bool should = out && v.kind[c] == CellKind::Free;
        expected += should;
        ASSERT_EQ((v.marks[c] & kCarved) != 0, should) << "cell " << i << "," << j << "," << k;
        // Geometry, without pixels: well inside both dilated discs stays, well outside goes.
        const double d0 = glm::length(glm::dvec2(p.x, p.y) - glm::dvec2(2.0, 1.0)) - 8.0;
        const double d1 = glm::length(glm::dvec2(-p.z, p.y)) - 10.0;
        if (std::max(d0, d1) < margin - 0.3) {
          EXPECT_FALSE(v.marks[c] & kCarved);
        }
        if (std::max(d0, d1) > margin + 0.3 && v.kind[c] == CellKind::Free) {
          EXPECT_TRUE(v.marks[c] & kCarved);
        }
        inside_both += std::max(d0, d1) <= margin && v.kind[c] == CellKind::Free;
      }
  EXPECT_EQ(r.carved, expected);
  EXPECT_GT(inside_both, 1000);  // the test is not vacuous
  EXPECT_EQ(r.candidates, 40 * 40 * 40 - 5 - 1);
  EXPECT_EQ(r.spared_surface, 1);
  EXPECT_FALSE(v.marks[std::size_t(surface_cell)] & kCarved);
  // Carved cells are walls: removed, not unknowns.
  for (std::int64_t c = 0; c < v.grid.count(); ++c)
    if (v.marks[c] & kCarved) {
      ASSERT_TRUE(v.wall(c));
      ASSERT_TRUE(v.removed(c));
      ASSERT_FALSE(v.unknown(c));
    }
}

TEST(PhotoHull, BeyondThePhotoItsBorderDecides) {
  // A 10 x 10 px map at 1 cm per px covers u, v in [-5, 5). Its hair is a central square and a
  // band that runs down to the bottom edge (long hair cut by the frame). Beyond the frame the
  // nearest border pixel decides: below the band hair goes on; elsewhere the border is
  // background, so nothing crosses it (hair cannot rise above a tightly framed photo).
  Volume v = empty_volume({30, 30, 1}, 1.0, {-15.0, -15.0, -0.5});
  HullView view = disc_view({1, 0, 0}, {0.0, 0.0}, 1.0, 1.0, 10);
  for (int y = 5; y < 10; ++y)
    for (int x = 4; x < 6; ++x) view.distance_px[std::size_t(y) * 10 + x] = 0.0f;
  const HullResult r = carve_photo_hull(v, std::span(&view, 1), 0.0);
  ASSERT_TRUE(r.applied);
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) {
      const glm::dvec3 p = v.grid.center({i, j, 0});
      const bool square = std::abs(p.x) < 1.0 && std::abs(p.y) < 1.0;
      const bool band = std::abs(p.x) < 1.0 && p.y < 0.0;   // rows 5..9 and everything below
      EXPECT_EQ((v.marks[v.grid.index(i, j, 0)] & kCarved) != 0, !(square || band))
          << i << "," << j;
      EXPECT_EQ((v.marks[v.grid.index(i, j, 0)] & kCarved) != 0, view_rejects(view, p, 0.0));
    }
  // With a margin wider than the gap between the hair and the top edge (the square's top is 4 px
  // below it, the margin 6 px), the cells just above the frame stay and those far above go.
  Volume w = empty_volume({30, 30, 1}, 1.0, {-15.0, -15.0, -0.5});
  ASSERT_TRUE(carve_photo_hull(w, std::span(&view, 1), 6.0).applied);
  EXPECT_EQ(w.marks[w.grid.index(15, 20, 0)] & kCarved, 0);   // (0.5, 5.5): 0.5 cm above the edge
  EXPECT_NE(w.marks[w.grid.index(15, 29, 0)] & kCarved, 0);   // (0.5, 14.5): far above it
  for (std::int64_t c = 0; c < w.grid.count(); ++c)
    EXPECT_EQ((w.marks[c] & kCarved) != 0, view_rejects(view, w.grid.center(w.grid.coords(c)), 6.0))
        << c;
}

TEST(PhotoHull, AViewDoesNotCarveWhatTheBodyHidesFromIt) {
  // The front view (looking down -z) shows a small disc of hair; the rest of its photo is skin
  // of a body whose visible surface lies at depth z = 2 over the left half of the photo (x < 0)
  // and background elsewhere. Cells behind that skin (z < 2 - half a cell) are hidden from the
  // camera: the view must leave them (hair behind the head is on no front photo); cells in
  // front of the skin, and cells where the photo shows background, are carved as before.
  Volume v = empty_volume({20, 20, 20}, 1.0, glm::dvec3(-10.0));
  HullView view = disc_view({1, 0, 0}, {5.0, 5.0}, 2.0, 0.5, 40);
  view.to_depth = {0, 0, 1};
  view.head_depth.assign(view.distance_px.size(), -INFINITY);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 20; ++x) view.head_depth[std::size_t(y) * 40 + x] = 2.0f;
  ASSERT_TRUE(carve_photo_hull(v, std::span(&view, 1), 0.0).applied);
  std::int64_t hidden_kept = 0;
  for (std::int64_t c = 0; c < v.grid.count(); ++c) {
    const glm::dvec3 p = v.grid.center(v.grid.coords(c));
    const bool hair = view_rejects(view, p, 0.0) == false;
    const bool hidden = p.x < 0.0 && p.z < 2.0 - 0.5;
    EXPECT_EQ((v.marks[c] & kCarved) != 0, !hair && !hidden) << p.x << "," << p.y << "," << p.z;
    hidden_kept += hidden && !hair;
  }
  EXPECT_GT(hidden_kept, 1000);  // not vacuous
  // Without the depth map the same view carves every cell off its hair.
  HullView flat = view;
  flat.head_depth.clear();
  Volume w = empty_volume({20, 20, 20}, 1.0, glm::dvec3(-10.0));
  ASSERT_TRUE(carve_photo_hull(w, std::span(&flat, 1), 0.0).applied);
  for (std::int64_t c = 0; c < w.grid.count(); ++c)
    EXPECT_EQ((w.marks[c] & kCarved) != 0, view_rejects(flat, w.grid.center(w.grid.coords(c)), 0.0));
}

TEST(PhotoHull, ACarveThatLeavesNoHairIsRefusedAndRerunsClearTheOldOne) {
  Volume v = empty_volume({10, 10, 10}, 1.0, glm::dvec3(-5.0));
  HullView far = disc_view({1, 0, 0}, {40.0, 40.0}, 1.0, 1.0, 200);  // hair off the grid
  HullResult r = carve_photo_hull(v, std::span(&far, 1), 1.0);
  EXPECT_FALSE(r.applied);
  EXPECT_EQ(r.carved, 0);
  EXPECT_EQ(r.candidates, 1000);
  for (std::uint8_t m : v.marks) ASSERT_EQ(m & kCarved, 0);

  HullView half = disc_view({1, 0, 0}, {0.0, 0.0}, 3.0, 0.5, 100);
  r = carve_photo_hull(v, std::span(&half, 1), 0.0);
  ASSERT_TRUE(r.applied);
  const std::int64_t first = r.carved;
  EXPECT_GT(first, 0);
  // A wider disc carves less, and no mark of the first run survives outside it.
  HullView wide = disc_view({1, 0, 0}, {0.0, 0.0}, 4.5, 0.5, 100);
  r = carve_photo_hull(v, std::span(&wide, 1), 0.0);
  ASSERT_TRUE(r.applied);
  EXPECT_LT(r.carved, first);
  std::int64_t marked = 0;
  for (std::uint8_t m : v.marks) marked += (m & kCarved) != 0;
  EXPECT_EQ(marked, r.carved);
  // Deleted cells are neither candidates nor re-marked.
  v.marks[0] |= kDeleted;
  r = carve_photo_hull(v, std::span(&wide, 1), 0.0);
  EXPECT_EQ(r.candidates, 999);
  EXPECT_EQ(v.marks[0] & kCarved, 0);
  clear_carve(v);
  for (std::uint8_t m : v.marks) ASSERT_EQ(m & kCarved, 0);
  EXPECT_EQ(v.marks[0], kDeleted);
}

}  // namespace
}  // namespace coif::volume
