#include "coif/volume/volume.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "coif/core/log.h"
#include "coif/core/parallel.h"

namespace coif::volume {

std::string_view to_string(CellKind kind) {
  switch (kind) {
    case CellKind::Free: return "free";
    case CellKind::Surface: return "surface";
    case CellKind::Scalp: return "scalp";
    case CellKind::Skin: return "skin";
    case CellKind::Body: return "body";
  }
  return "?";
}

VolumeCounts count_cells(const Volume& v) {
  VolumeCounts c;
  const std::int64_t n = v.grid.count();
  for (std::int64_t i = 0; i < n; ++i) {
    const std::uint8_t m = v.marks[i];
    if (m & kHidden) ++c.hidden;
    if (m & kSelected) ++c.selected;
    if (v.kind[i] == CellKind::Body) { ++c.body; continue; }
    if (m & kDeleted) { ++c.deleted; continue; }
    if (m & kCarved) { ++c.carved; continue; }
    switch (v.kind[i]) {
      case CellKind::Free: ++c.free; break;
      case CellKind::Surface: ++c.surface; break;
      case CellKind::Scalp: ++c.scalp; break;
      case CellKind::Skin: ++c.skin; break;
      case CellKind::Body: break;
    }
  }
  return c;
}

static bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

Result<VolumeSpec> auto_box(std::span<const glm::dvec3> points, double margin, double cell_size) {
  if (points.empty())
    return bad_input("volume box: there is no geometry to fit the box around; give the box "
                     "corners explicitly or load a head first");
  if (!std::isfinite(margin) || margin < 0)
    return bad_input(fmt::format("volume box: margin {} cm is not a non-negative number; use a "
                                 "margin such as 2 cm", margin));
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i]))
      return bad_input(fmt::format("volume box: point {} of the geometry is not finite ({}, {}, "
                                   "{}); fix the mesh or surface it comes from",
                                   i, points[i].x, points[i].y, points[i].z));
    lo = glm::min(lo, points[i]);
    hi = glm::max(hi, points[i]);
  }
  VolumeSpec spec;
  spec.box_min = lo - margin;
  spec.box_max = hi + margin;
  spec.cell_size = cell_size;
  return spec;
}

std::uint64_t volume_memory_bytes(std::int64_t cells) {
  return std::uint64_t(std::max<std::int64_t>(cells, 0)) * 128u;
}

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  return std::uint64_t(pages) * std::uint64_t(page);
}

std::string format_bytes(double bytes) {
  static const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) { bytes /= 1000.0; ++u; }
  if (u == 0) return fmt::format("{:.0f} B", bytes);
  return fmt::format("{:.{}f} {}", bytes, bytes < 100 ? 1 : 0, units[u]);
}

Result<Grid> make_grid(const VolumeSpec& spec) {
  const double h = spec.cell_size;
  if (!std::isfinite(h) || h <= 0)
    return bad_input(fmt::format("volume: cell size {} cm is not a positive number; use a cell "
                                 "size such as 1 cm (the paper's) or 0.5 cm", h));
  if (!finite(spec.box_min) || !finite(spec.box_max))
    return bad_input("volume: the box corners are not finite numbers; give box_min and box_max "
                     "in cm");
  const glm::dvec3 size = spec.box_max - spec.box_min;
  if (!(size.x > 0 && size.y > 0 && size.z > 0))
    return bad_input(fmt::format(
        "volume: the box from ({}, {}, {}) to ({}, {}, {}) cm is empty; box_max must exceed "
        "box_min on every axis", spec.box_min.x, spec.box_min.y, spec.box_min.z, spec.box_max.x,
        spec.box_max.y, spec.box_max.z));
  // Cell counts in double first: a tiny cell over a big box overflows any integer.
  const glm::dvec3 n = glm::ceil(size / h - 1e-9);
  const double cells = n.x * n.y * n.z;
  const double need = cells * double(volume_memory_bytes(1));
  const double have = double(physical_memory_bytes());
  const double limit = std::min(have > 0 ? have : double(kVolumeMemoryCap),
                                double(kVolumeMemoryCap));
  const double max_axis = 2'000'000'000.0;  // int cell coordinates
  if (need > limit || n.x > max_axis || n.y > max_axis || n.z > max_axis) {
    // The cell size at which the grid would need half the limit (room for everything else).
    const double fit = h * std::cbrt(need / (0.5 * limit));
    return bad_input(fmt::format(
        "volume: a {:g} cm cell over {:g}x{:g}x{:g} cm needs {}; this machine has {} (and one "
        "volume may use at most {}): use a larger cell size (at least {:.2g} cm)",
        h, size.x, size.y, size.z, format_bytes(need), format_bytes(have),
        format_bytes(double(kVolumeMemoryCap)), fit));
  }
  Grid g;
  g.cell = h;
  g.dims = glm::ivec3(n);
  // Grow symmetrically to a whole number of cells so the box stays centred on what the user gave.
  const glm::dvec3 extra = glm::dvec3(g.dims) * h - size;
  g.origin = spec.box_min - 0.5 * extra;
  return g;
}

void clear_constraints(Volume& v) {
  const std::int64_t n = v.grid.count();
  for (std::int64_t i = 0; i < n; ++i) {
    if (v.kind[i] != CellKind::Body && v.kind[i] != CellKind::Free) {
      v.kind[i] = CellKind::Free;
      v.direction[i] = glm::vec3(0.0f);
    }
  }
}

Result<Volume> make_volume(const VolumeSpec& spec, const BodyQuery* body, Progress& progress) {
  auto grid = make_grid(spec);
  if (!grid) return grid.error();
  Volume v;
  v.grid = *grid;
  const std::int64_t n = v.grid.count();
  v.kind.assign(n, CellKind::Free);
  v.marks.assign(n, 0);
  v.direction.assign(n, glm::vec3(0.0f));
  if (body != nullptr) {
    ProgressStage stage(progress, "volume: removing cells inside the body");
    const Grid& g = v.grid;
    const int nz = g.dims.z;
    parallel_for_dynamic(0, nz, [&](std::int64_t k) {
      for (int j = 0; j < g.dims.y; ++j)
        for (int i = 0; i < g.dims.x; ++i)
          if (body->inside(g.center({i, j, int(k)}))) v.kind[g.index(i, j, int(k))] = CellKind::Body;
    }, 1);
  }
  log::debug("volume: {}x{}x{} cells of {} cm", v.grid.dims.x, v.grid.dims.y, v.grid.dims.z,
             v.grid.cell);
  return v;
}

}  // namespace coif::volume
