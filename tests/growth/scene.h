#pragma once
// The growth tests' scene: the canonical head, a coarse volume around it (2 cm cells by default)
// with scalp and skin constraints, and its solved orientation field. Built once per process and
// cell size, since the head takes a few hundred milliseconds.
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "coif/field/field_solve.h"
#include "coif/head/head_model.h"
#include "support/canonical_head_cache.h"
#include "coif/volume/constraints.h"
#include "coif/volume/head_body.h"
#include "coif/volume/volume.h"

namespace coif::test {

using volume::HeadBody;

struct GrowthScene {
  head::HeadModel head;
  volume::Volume volume;
  field::OrientationField field;
};

/// Volume around the head's scalp and upper body (`margin` cm beyond the head's bounds above
/// and around, the bounds' own bottom below) with scalp and skin constraints, and its field.
inline const GrowthScene& growth_scene(double cell = 2.0, double margin = 12.0) {
  static std::map<std::pair<double, double>, std::unique_ptr<GrowthScene>> cache;
  auto& slot = cache[{cell, margin}];
  if (slot) return *slot;
  auto head = coif::test::make_cached_canonical_head();
  EXPECT_TRUE(head) << head.error().message;
  volume::VolumeSpec spec;
  spec.box_min = head->bounds_min() - glm::dvec3(margin, 0.0, margin);
  spec.box_max = head->bounds_max() + glm::dvec3(margin);
  spec.cell_size = cell;
  HeadBody body(*head);
  auto vol = volume::make_volume(spec, &body);
  EXPECT_TRUE(vol) << vol.error().message;
  auto constraints = volume::apply_body_constraints(*vol, body);
  EXPECT_TRUE(constraints) << constraints.error().message;
  auto f = field::solve_field(*vol);
  EXPECT_TRUE(f) << f.error().message;
  slot = std::make_unique<GrowthScene>(
      GrowthScene{std::move(*head), std::move(*vol), std::move(*f)});
  return *slot;
}

}  // namespace coif::test
