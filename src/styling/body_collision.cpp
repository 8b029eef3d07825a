#include "coif/styling/body_collision.h"

#include <atomic>

#include "coif/core/parallel.h"
#include "coif/head/head_model.h"
#include "coif/styling/context.h"
#include "coif/styling/head_occupancy.h"

namespace coif::styling {

std::size_t push_out_of_body(Strands& strands, const head::HeadModel& head) {
  const HeadOccupancy occupancy(head);
  std::atomic<std::size_t> moved{0};
  parallel_for_dynamic(0, static_cast<std::int64_t>(strands.strand_count()), [&](std::int64_t s) {
    std::size_t local = 0;
    auto pts = strands.strand_positions(static_cast<std::size_t>(s));
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const glm::dvec3 p(pts[i]);
      if (!occupancy.inside(p)) continue;
      const head::SurfacePoint c = head.closest(p);
      pts[i] = glm::vec3(c.point + c.normal * kSurfaceOffset);
      ++local;
    }
    if (local) moved.fetch_add(local, std::memory_order_relaxed);
  });
  return moved.load();
}

}  // namespace coif::styling
