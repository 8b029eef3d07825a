// Fidelity metrics against known answers.
#include "coif/fidelity/metrics.h"

#include <gtest/gtest.h>

namespace coif::fidelity {
namespace {

TEST(CompareViews, IdenticalViewsAgree) {
  std::vector<float> aov(8 * 8 * 2, 0.0f);
  for (std::size_t i = 0; i < aov.size(); i += 2) aov[i + 1] = 1.0f;
  auto m = compare_views(aov, aov, 8, 8);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->direction_error_deg, 0.0);
  EXPECT_EQ(m->iou, 1.0);
}

}  // namespace
}  // namespace coif::fidelity
