#pragma once
// Shared by the head tests: one canonical head per process, built once per test executable
// (support/canonical_head_cache.h: it takes a few hundred ms).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "coif/head/head_model.h"
#include "support/canonical_head_cache.h"

namespace coif::head::testing {

inline const HeadModel& canonical_model() { return coif::test::cached_canonical_head(); }

inline glm::dvec3 G(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

}  // namespace coif::head::testing
