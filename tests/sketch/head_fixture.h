#pragma once
// The canonical head, built once per test executable (support/canonical_head_cache.h: it takes
// a few hundred milliseconds).
#include <gtest/gtest.h>

#include "coif/head/head_model.h"
#include "support/canonical_head_cache.h"

namespace coif::sketch::test {

inline const head::HeadModel& canonical_head() { return coif::test::cached_canonical_head(); }

}  // namespace coif::sketch::test
