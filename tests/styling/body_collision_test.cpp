#include "coif/styling/body_collision.h"
#include "support/canonical_head_cache.h"

#include "coif/styling/context.h"

#include <gtest/gtest.h>

#include <vector>

#include "coif/head/head_model.h"

namespace coif::styling {
namespace {

const head::HeadModel& canonical() {
  static const head::HeadModel head = std::move(coif::test::make_cached_canonical_head().value());
  return head;
}

TEST(BodyCollision, PointsInsideMoveOutAndTheRestStay) {
  const head::HeadModel& head = canonical();
  Strands s;
  // One strand dives straight through the cranium; another hangs in the air beside the head.
  std::vector<glm::vec3> through, beside;
  for (int i = 0; i <= 20; ++i) through.emplace_back(0.0f, 14.0f - 1.4f * i, 0.0f);
  for (int i = 0; i <= 20; ++i) beside.emplace_back(25.0f, 10.0f - i, 0.0f);
  const std::vector<float> r(21, 0.005f);
  s.add_strand(through, r);
  s.add_strand(beside, r);
  int inside_before = 0;
  for (const auto& p : s.positions) inside_before += head.inside(glm::dvec3(p));
  ASSERT_GT(inside_before, 5);

  const Strands before = s;
  const std::size_t moved = push_out_of_body(s, head);
  EXPECT_EQ(moved, static_cast<std::size_t>(inside_before));
  for (const auto& p : s.positions) EXPECT_FALSE(head.inside(glm::dvec3(p))) << p.x << " " << p.y;
  EXPECT_EQ(s.positions[0], before.positions[0]) << "roots stay";
  for (std::size_t i = s.offsets[1]; i < s.offsets[2]; ++i)
    EXPECT_EQ(s.positions[i], before.positions[i]) << "points outside are untouched";
  // Moved points sit just above the skin.
  for (std::size_t i = 1; i < s.offsets[1]; ++i)
    if (s.positions[i] != before.positions[i])
      EXPECT_NEAR(head.closest(glm::dvec3(s.positions[i])).distance, kSurfaceOffset, 1e-3);
  EXPECT_EQ(push_out_of_body(s, head), 0u) << "a second pass finds nothing";
}

}  // namespace
}  // namespace coif::styling
