#include "coif/styling/head_occupancy.h"

#include <algorithm>
#include <cmath>

#include "coif/head/head_model.h"

namespace coif::styling {

HeadOccupancy::HeadOccupancy(const head::HeadModel& head, double cell) : head_(&head) {
  const glm::dvec3 lo = head.bounds_min() - cell, hi = head.bounds_max() + cell;
  grid_.origin = lo;
  grid_.cell = cell;
  grid_.dims = glm::ivec3(glm::ceil((hi - lo) / cell));
  state_.assign(std::size_t(grid_.count()), 255);
  const head::TriMesh& mesh = head.mesh();
  for (const auto f : mesh.faces()) {
    glm::dvec3 a(1e300), b(-1e300);
    for (const auto v : f.vertices()) {
      const auto& p = mesh.point(v);
      const glm::dvec3 q(p[0], p[1], p[2]);
      a = glm::min(a, q);
      b = glm::max(b, q);
    }
    const glm::ivec3 c0 = glm::max(grid_.cell_of(a - 1e-6), glm::ivec3(0));
    const glm::ivec3 c1 = glm::min(grid_.cell_of(b + 1e-6), grid_.dims - 1);
    for (int k = c0.z; k <= c1.z; ++k)
      for (int j = c0.y; j <= c1.y; ++j)
        for (int i = c0.x; i <= c1.x; ++i) state_[std::size_t(grid_.index(i, j, k))] = kSurface;
  }
  // Flood the other cells component by component.
  std::vector<std::int64_t> stack;
  for (std::int64_t s = 0; s < grid_.count(); ++s) {
    if (state_[std::size_t(s)] != 255) continue;
    const std::uint8_t v = head.inside(grid_.center(grid_.coords(s))) ? kInside : kOutside;
    state_[std::size_t(s)] = v;
    stack.push_back(s);
    while (!stack.empty()) {
      const glm::ivec3 c = grid_.coords(stack.back());
      stack.pop_back();
      const glm::ivec3 nb[6] = {c + glm::ivec3(1, 0, 0), c - glm::ivec3(1, 0, 0), c + glm::ivec3(0, 1, 0),
                                c - glm::ivec3(0, 1, 0), c + glm::ivec3(0, 0, 1), c - glm::ivec3(0, 0, 1)};
      for (const glm::ivec3& n : nb) {
        if (!grid_.contains(n)) continue;
        const std::int64_t id = grid_.index(n);
        if (state_[std::size_t(id)] != 255) continue;
        state_[std::size_t(id)] = v;
        stack.push_back(id);
      }
    }
  }
}

bool HeadOccupancy::inside(const glm::dvec3& p) const {
  const glm::ivec3 c = grid_.cell_of(p);
  if (!grid_.contains(c)) return false;
  const std::uint8_t s = state_[std::size_t(grid_.index(c))];
  if (s == kSurface) return head_->inside(p);
  return s == kInside;
}

}  // namespace coif::styling
