#include "coif/styling/density.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace coif::styling {
namespace {

int rooted_in(const Strands& s, const UvRegion& r) {
  int n = 0;
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    const auto uv = test::canonical_head().scalp_to_uv(glm::dvec3(s.positions[s.offsets[i]]));
    n += uv && r.contains(*uv);
  }
  return n;
}

TEST(Density, RemovesToTargetDeterministically) {
  const Strands before = test::head_strands(900, 8);
  ToolContext ctx{&test::canonical_head(), nullptr};
  DensityParams p;
  p.region.min = {0.3, 0.2};
  p.region.max = {0.7, 0.8};
  p.density = 0.5;
  Strands a = before, b = before, c = before;
  auto ra = adjust_density(a, select_all(before), p, ctx);
  ASSERT_TRUE(ra) << ra.error().message;
  EXPECT_GT(ra->area_cm2, 10.0);
  ASSERT_LT(ra->target, ra->before);
  EXPECT_EQ(ra->removed, ra->before - ra->target);
  EXPECT_EQ(rooted_in(a, p.region), ra->target);
  ASSERT_TRUE(validate(a));
  ASSERT_TRUE(adjust_density(b, select_all(before), p, ctx));
  EXPECT_TRUE(test::identical(a, b));
  p.seed = 77;
  ASSERT_TRUE(adjust_density(c, select_all(before), p, ctx));
  EXPECT_FALSE(test::identical(a, c));
  EXPECT_EQ(a.strand_count(), c.strand_count());
  // Surviving strands are unchanged copies, in order.
  std::size_t j = 0;
  for (std::size_t i = 0; i < before.strand_count() && j < a.strand_count(); ++i)
    if (test::same_strand(before, i, a, j)) ++j;
  EXPECT_EQ(j, a.strand_count());
}

TEST(Density, OnlySelectedStrandsAreRemoved) {
  const Strands before = test::head_strands(400, 8);
  ToolContext ctx{&test::canonical_head(), nullptr};
  DensityParams p;
  p.density = 0.0;  // remove everything removable in the region (the whole scalp)
  Strands a = before;
  const Mask mask = test::half_mask(before);
  ASSERT_TRUE(adjust_density(a, mask, p, ctx));
  // Every unselected strand survives, in order, bit for bit.
  std::size_t j = 0;
  for (std::size_t i = 0; i < before.strand_count(); ++i) {
    if (mask[i]) continue;
    ASSERT_LT(j, a.strand_count());
    EXPECT_TRUE(test::same_strand(before, i, a, j));
    ++j;
  }
}

TEST(Density, AddsGrownStrandsInTheRegion) {
  const head::HeadModel& h = test::canonical_head();
  const Strands before = test::head_strands(200, 16);
  ToolContext ctx = test::head_context();
  DensityParams p;
  p.region.shape = UvRegion::Shape::Circle;
  p.region.center = {0.5, 0.5};
  p.region.radius = 0.2;
  p.density = 3.0;
  Strands a = before;
  auto r = adjust_density(a, select_all(before), p, ctx);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_GT(r->target, r->before);
  EXPECT_GE(r->added, (r->target - r->before) * 9 / 10);
  ASSERT_TRUE(validate(a));
  for (std::size_t i = 0; i < before.strand_count(); ++i) EXPECT_TRUE(test::same_strand(before, i, a, i));
  for (std::size_t i = before.strand_count(); i < a.strand_count(); ++i) {
    const auto uv = h.scalp_to_uv(glm::dvec3(a.positions[a.offsets[i]]));
    ASSERT_TRUE(uv);
    // Roots sit growth's root_offset (0.005 cm) above the skin, so their uv may lie a hair
    // outside the region's edge.
    UvRegion near_region = p.region;
    near_region.radius += 1e-3;
    EXPECT_TRUE(near_region.contains(*uv));
    EXPECT_EQ(a.points_in(i), 16u);  // the region's median
    for (const auto& q : a.strand_positions(i).subspan(1)) EXPECT_FALSE(h.inside(glm::dvec3(q)));
  }
  Strands b = before;
  ASSERT_TRUE(adjust_density(b, select_all(before), p, ctx));
  EXPECT_TRUE(test::identical(a, b));
  // Without the field nothing can grow: a clear error and the strands unchanged.
  Strands c = before;
  ToolContext no_field = ctx;
  no_field.field = nullptr;
  no_field.volume = nullptr;
  auto bad = adjust_density(c, select_all(before), p, no_field);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("field"), std::string::npos);
  EXPECT_TRUE(test::identical(c, before));
}

}  // namespace
}  // namespace coif::styling

namespace coif::styling {
namespace {

// New strands grow by the growth stage's rule over the volume, so they respect what the user
// pruned: no point of an added strand lies in a deleted cell (a bare field march would not know).
TEST(Density, AddedStrandsStopAtDeletedCells) {
  const head::HeadModel& h = test::canonical_head();
  volume::Volume pruned = test::head_volume();
  const volume::Grid& g = pruned.grid;
  // Delete every cell more than 8 cm below the scalp centre: the strands must end above it.
  const double floor_y = h.scalp_center().y - 8.0;
  for (std::int64_t i = 0; i < g.count(); ++i)
    if (g.center(g.coords(i)).y < floor_y) pruned.marks[std::size_t(i)] |= volume::kDeleted;
  ToolContext ctx = test::head_context();
  ctx.volume = &pruned;
  const Strands before = test::head_strands(100, 16);
  DensityParams p;
  p.region.shape = UvRegion::Shape::Circle;
  p.region.center = {0.5, 0.6};
  p.region.radius = 0.25;
  p.density = 3.0;
  p.growth.length = 30.0;
  Strands a = before;
  auto r = adjust_density(a, select_all(before), p, ctx);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_GT(r->added, 0);
  for (std::size_t i = before.strand_count(); i < a.strand_count(); ++i)
    for (const glm::vec3& q : a.strand_positions(i)) {
      const glm::ivec3 c = g.cell_of(glm::dvec3(q));
      ASSERT_TRUE(g.contains(c));
      EXPECT_FALSE(pruned.marks[std::size_t(g.index(c))] & volume::kDeleted) << "strand " << i;
    }
}

}  // namespace
}  // namespace coif::styling
