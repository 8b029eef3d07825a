#pragma once
// Shared by the head tests: one canonical head per process (it takes a few hundred ms).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "coif/head/head_model.h"

namespace coif::head::testing {

inline const HeadModel& canonical_model() {
  static const HeadModel* model = [] {
    auto m = HeadModel::canonical();
    if (!m) {
      ADD_FAILURE() << m.error().message;
      std::abort();
    }
    return new HeadModel(std::move(*m));
  }();
  return *model;
}

inline glm::dvec3 G(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

}  // namespace coif::head::testing
