#pragma once
// Density tool (paper Sec. 5, "density adjustment ... within a specific region on the scalp"):
// adds or removes whole strands so that the region of scalp uv holds `density` strands per cm^2.
//
// The region's area is the integral of HeadModel::scalp_area_density over the uv region (a
// midpoint rule on a 128 x 128 grid over the region's bounding rectangle); the target count is
// round(density * area). A strand belongs to the region when its root's uv
// (HeadModel::scalp_to_uv) does. Strands count towards the density whether selected or not,
// but only selected strands are removed.
//   - Too many: the strands to remove are drawn without replacement (a seeded Fisher-Yates
//     shuffle of the candidates in index order), the others keep their order.
//   - Too few: new follicles are drawn uniformly by area over the region (rejection sampling of
//     uv against the area density, counter-based random numbers from the seed) and grown by the
//     growth stage's rule (growth::StrandGrower over ctx.volume and ctx.field, with ctx.growth's
//     step, sampling and root offset), exactly like the strands `coif build` grows; new strands
//     are appended after the existing ones. Their length, point count and radii default to the
//     medians of the region's existing strands (or NewStrandShape's defaults when the region is
//     empty). A follicle that cannot grow is replaced by another draw (at most 20 draws per
//     missing strand).
// uv regions do not wrap around the seam at the back of the head (u = 0 / 1).
#include <cstdint>

#include <glm/vec2.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/context.h"
#include "coif/styling/selection.h"

namespace coif::styling {

struct UvRegion {
  enum class Shape { Rect, Circle };
  Shape shape = Shape::Rect;
  glm::dvec2 min{0.0};     ///< Rect, uv
  glm::dvec2 max{1.0};     ///< Rect, uv (>= min)
  glm::dvec2 center{0.5};  ///< Circle, uv
  double radius = 0.1;     ///< Circle, uv units, > 0
  bool contains(const glm::dvec2& uv) const;
};

/// Length, point count and radii of the strands the tool adds; each <= 0 means "the median of
/// the region's strands" (or the default on the right when the region has none).
struct NewStrandShape {
  double length = 0.0;       ///< cm (default 25)
  int points = 0;            ///< (default 32)
  double root_radius = 0.0;  ///< cm (default 0.006)
  double tip_radius = 0.0;   ///< cm (default 0.002)
};

struct DensityParams {
  UvRegion region;
  double density = 100.0;  ///< target strands per cm^2 of scalp, >= 0
  NewStrandShape growth;
  std::uint64_t seed = 1;
};

struct DensityReport {
  double area_cm2 = 0.0;  ///< scalp area of the region
  int before = 0;         ///< strands rooted in the region before
  int target = 0;
  int added = 0;
  int removed = 0;
};

Status check(const DensityParams& params);

/// Needs ctx.head (uv) and, to add strands, ctx.volume and ctx.field. Unselected strands are never removed
/// nor changed; the mask selects the candidates for removal.
Result<DensityReport> adjust_density(Strands& strands, const Mask& mask,
                                     const DensityParams& params, const ToolContext& ctx);

}  // namespace coif::styling
