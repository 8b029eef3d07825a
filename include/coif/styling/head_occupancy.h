#pragma once
// A conservative voxel classification of the head for fast inside tests (perturb builds one per
// call; a caller that runs many tools on one head may keep one).
// Cells whose closed box meets the bounding box of some triangle (grown by 1e-6 cm) are
// "surface" cells and get the exact HeadModel::inside test; every other cell lies wholly inside
// or wholly outside the closed mesh, and the whole 6-connected component of such cells shares
// one answer (any path between an inside and an outside point crosses the surface, in a
// surface cell), found with one exact test per component. Points outside the grid are outside.
// At 0.5 cm cells the canonical head builds in ~10 ms and answers ~90% of the queries near
// hair without touching the AABB tree.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/volume/grid.h"

namespace coif::head {
class HeadModel;
}

namespace coif::styling {

class HeadOccupancy {
 public:
  HeadOccupancy(const head::HeadModel& head, double cell = 0.5);
  bool inside(const glm::dvec3& p) const;

 private:
  enum : std::uint8_t { kOutside = 0, kInside = 1, kSurface = 2 };
  const head::HeadModel* head_;
  volume::Grid grid_;
  std::vector<std::uint8_t> state_;
};

}  // namespace coif::styling
