#pragma once
// The canonical head, built once per test process (it takes a few hundred milliseconds).
#include <gtest/gtest.h>

#include "coif/head/head_model.h"

namespace coif::sketch::test {

inline const head::HeadModel& canonical_head() {
  static const head::HeadModel* model = [] {
    auto h = head::HeadModel::canonical();
    if (!h) {
      ADD_FAILURE() << h.error().message;
      std::abort();
    }
    return new head::HeadModel(std::move(*h));
  }();
  return *model;
}

}  // namespace coif::sketch::test
