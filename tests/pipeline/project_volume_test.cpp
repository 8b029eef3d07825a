// project_volume.h: the automatic box encloses the head, the scalp with room above, beside and
// behind it, the lengths' fall, the surfaces and the photos' hair (within limits).
#include "coif/pipeline/project_volume.h"
#include "support/canonical_head_cache.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coif/head/mesh_arrays.h"

namespace coif::pipeline {
namespace {

struct Box {
  glm::dvec3 lo{INFINITY}, hi{-INFINITY};
};

Box scalp_box(const head::HeadModel& h) {
  const head::MeshArrays m = head::mesh_arrays(h.mesh());
  Box b;
  for (std::size_t t = 0; 3 * t + 2 < m.indices.size(); ++t)
    if (h.is_scalp_face(int(t)))
      for (int k = 0; k < 3; ++k) {
        b.lo = glm::min(b.lo, glm::dvec3(m.positions[m.indices[3 * t + k]]));
        b.hi = glm::max(b.hi, glm::dvec3(m.positions[m.indices[3 * t + k]]));
      }
  return b;
}

const head::HeadModel& canonical() {
  static const auto h = coif::test::make_cached_canonical_head();
  EXPECT_TRUE(h) << h.error().message;
  return *h;
}

TEST(ProjectVolume, AutoBoxLeavesRoomAroundTheScalpAndForTheLengths) {
  const head::HeadModel& h = canonical();
  const Box scalp = scalp_box(h);
  ASSERT_LT(scalp.lo.x, scalp.hi.x);
  project::Volume v;
  v.bounds.margin = 2.0;
  AutoBoxHints hints;
  hints.hair_length = 30.0;
  auto spec = volume_spec(v, h, {}, hints);
  ASSERT_TRUE(spec) << spec.error().message;
  const double m = v.bounds.margin;
  // The head (shoulders included) with the margin.
  for (int a = 0; a < 3; ++a) {
    EXPECT_LE(spec->box_min[a], h.bounds_min()[a] - m + 1e-9) << a;
    EXPECT_GE(spec->box_max[a], h.bounds_max()[a] + m - 1e-9) << a;
  }
  // Room above the crown and behind the head: a bob's crown is not cut flat by the box.
  EXPECT_GE(spec->box_max.y, scalp.hi.y + kAutoBoxAbove + m - 1e-9);
  EXPECT_LE(spec->box_min.z, scalp.lo.z - kAutoBoxBehind - m + 1e-9);
  EXPECT_LE(spec->box_min.x, scalp.lo.x - kAutoBoxSides - m + 1e-9);
  EXPECT_GE(spec->box_max.x, scalp.hi.x + kAutoBoxSides + m - 1e-9);
  // The lengths fall to the scalp's bottom minus their length, or to the head's bottom.
  EXPECT_LE(spec->box_min.y, std::max(h.bounds_min().y, scalp.lo.y - 30.0) - m + 1e-9);
  // And the grid stays small enough for a quick solve at 1 cm (the field takes ~0.3 s at 100^3).
  const glm::dvec3 e = (spec->box_max - spec->box_min) / v.cell_size;
  EXPECT_LT(e.x * e.y * e.z, 400000.0);
}

TEST(ProjectVolume, PhotosHairWidensTheBoxWithinLimits) {
  const head::HeadModel& h = canonical();
  project::Volume v;
  v.bounds.margin = 0.0;
  auto plain = volume_spec(v, h, {});
  ASSERT_TRUE(plain);
  AutoBoxHints hints;
  hints.hair_min = {-35.0, NAN, NAN};      // the front photo sees hair out to x = -35
  hints.hair_max = {NAN, NAN, 1e6};        // a wild mask: clamped to 30 cm past the head
  hints.hair_min.y = h.bounds_min().y + 5;  // hair inside the box changes nothing
  auto wide = volume_spec(v, h, {}, hints);
  ASSERT_TRUE(wide);
  EXPECT_DOUBLE_EQ(wide->box_min.x, std::min(plain->box_min.x, -35.0));
  EXPECT_DOUBLE_EQ(wide->box_max.z, h.bounds_max().z + 30.0);
  EXPECT_DOUBLE_EQ(wide->box_min.y, plain->box_min.y);
  EXPECT_DOUBLE_EQ(wide->box_max.y, plain->box_max.y);

  project::Volume ex;
  ex.bounds.mode = project::BoundsMode::Explicit;
  ex.bounds.min = {-1, -2, -3};
  ex.bounds.max = {1, 2, 3};
  auto e = volume_spec(ex, h, {}, hints);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->box_min, ex.bounds.min);
  EXPECT_EQ(e->box_max, ex.bounds.max);
}

}  // namespace
}  // namespace coif::pipeline
