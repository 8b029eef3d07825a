#include "coif/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <vector>

namespace coif {
namespace {

TEST(Parallel, EveryIndexRunsExactlyOnce) {
  std::vector<int> hits(10007, 0);
  parallel_for(0, static_cast<std::int64_t>(hits.size()), [&](std::int64_t i) { ++hits[i]; });
  for (size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i], 1) << "index " << i;
  std::vector<int> dyn(5003, 0);
  parallel_for_dynamic(0, static_cast<std::int64_t>(dyn.size()), [&](std::int64_t i) { ++dyn[i]; },
                       16);
  EXPECT_EQ(std::accumulate(dyn.begin(), dyn.end(), 0), 5003);
}

TEST(Parallel, EmptyAndReversedRangesDoNothing) {
  std::atomic<int> calls{0};
  parallel_for(5, 5, [&](std::int64_t) { ++calls; });
  parallel_for(7, 3, [&](std::int64_t) { ++calls; });
  EXPECT_EQ(calls.load(), 0);
  EXPECT_GE(thread_count(), 1);
}

}  // namespace
}  // namespace coif
