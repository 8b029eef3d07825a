#include "coif/volume/photo_hull.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"

namespace coif::volume {

namespace {

// What one view says about a world point: outside its hull (true) or no objection. Beyond the
// photo's frame the nearest border pixel speaks: hair that reaches the border may go on past
// it (long hair cut by the frame keeps its lengths), but where the border is background the
// hair ends within the margin of the frame (the volume's box reaches above a tightly framed
// photo, and uncarved cells there let strands rise to the top of the box).
bool outside(const HullView& v, const glm::dvec3& p, double margin_px, double hidden_tolerance_cm) {
  const double x = glm::dot(v.to_x, p) + v.offset.x;
  const double y = glm::dot(v.to_y, p) + v.offset.y;
  if (!(std::isfinite(x) && std::isfinite(y))) return false;
  const int xi = std::clamp(int(std::floor(x)), 0, v.width - 1);
  const int yi = std::clamp(int(std::floor(y)), 0, v.height - 1);
  const double border = v.distance_px[std::size_t(yi) * std::size_t(v.width) + std::size_t(xi)];
  // How far beyond the frame, px (0 inside it).
  const double dx = x - std::clamp(x, 0.0, double(v.width)), dy = y - std::clamp(y, 0.0, double(v.height));
  if (dx == 0.0 && dy == 0.0) {
    if (border <= margin_px) return false;
    // Not hair here: the photo shows background or skin. Skin in front of the cell hides it,
    // and a view says nothing about what it cannot see.
    if (!v.head_depth.empty()) {
      const float skin = v.head_depth[std::size_t(yi) * std::size_t(v.width) + std::size_t(xi)];
      if (std::isfinite(skin) && glm::dot(v.to_depth, p) < double(skin) - hidden_tolerance_cm)
        return false;
    }
    return true;
  }
  if (border <= 0.0) return false;   // the hair reaches the frame here: it may go on past it
  // The border pixel's distance to the hair and the way out of the frame, as the two legs of a
  // right angle: hair a little below the frame's edge still bounds the cells far above it.
  return std::sqrt(border * border + dx * dx + dy * dy) > margin_px;
}

bool usable(const HullView& v) {
  const std::size_t pixels = std::size_t(v.width) * std::size_t(v.height);
  return v.width > 0 && v.height > 0 && v.cm_per_pixel > 0 && v.distance_px.size() == pixels &&
         (v.head_depth.empty() || v.head_depth.size() == pixels);
}

}  // namespace

void clear_carve(Volume& volume) {
  for (std::uint8_t& m : volume.marks) m = std::uint8_t(m & ~kCarved);
}

HullResult carve_photo_hull(Volume& volume, std::span<const HullView> views, double margin_cm) {
  clear_carve(volume);
  HullResult r;
  r.per_view.assign(views.size(), 0);
  const Grid& g = volume.grid;
  const std::int64_t n = g.count();
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n), 0);
  std::vector<double> margin_px(views.size());
  // A cell counts as hidden behind the skin only when its centre lies more than half a cell
  // behind it: a cell the skin cuts is partly in front, where the photo would show its hair.
  const double hidden_tolerance = 0.5 * g.cell;
  for (std::size_t k = 0; k < views.size(); ++k)
    margin_px[k] = views[k].cm_per_pixel > 0 ? std::max(0.0, margin_cm) / views[k].cm_per_pixel : 0;

  std::vector<std::atomic<std::int64_t>> per_view(views.size());
  std::atomic<std::int64_t> candidates{0}, spared{0}, carved{0};
  parallel_for(0, g.dims.z, [&](std::int64_t kz) {
    std::int64_t local_candidates = 0, local_spared = 0, local_carved = 0;
    std::vector<std::int64_t> local_view(views.size(), 0);
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        const std::int64_t c = g.index(i, j, int(kz));
        if (volume.kind[c] == CellKind::Body || (volume.marks[c] & kDeleted)) continue;
        const glm::dvec3 p = g.center({i, j, int(kz)});
        bool any = false;
        for (std::size_t k = 0; k < views.size(); ++k) {
          if (!usable(views[k]) || !outside(views[k], p, margin_px[k], hidden_tolerance)) continue;
          any = true;
          ++local_view[k];
        }
        if (volume.kind[c] == CellKind::Surface) {
          local_spared += any;
          continue;
        }
        ++local_candidates;
        if (any) {
          out[std::size_t(c)] = 1;
          ++local_carved;
        }
      }
    candidates += local_candidates;
    spared += local_spared;
    carved += local_carved;
    for (std::size_t k = 0; k < views.size(); ++k) per_view[k] += local_view[k];
  });
  r.candidates = candidates.load();
  r.spared_surface = spared.load();
  for (std::size_t k = 0; k < views.size(); ++k) r.per_view[k] = per_view[k].load();
  // Surface cells stay, but hair needs room to grow between them: a carve that takes every
  // other cell is a wrong mask or alignment, not a hairstyle.
  if (r.candidates > 0 && carved.load() >= r.candidates) return r;  // not applied
  r.applied = true;
  r.carved = carved.load();
  for (std::int64_t c = 0; c < n; ++c)
    if (out[std::size_t(c)]) volume.marks[c] |= kCarved;
  return r;
}

}  // namespace coif::volume
