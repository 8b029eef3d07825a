#include "coif/field/photo_constraints.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace coif::field {
namespace {

// Sign-free sums: the photo gives lines, not vectors, so views and samples are combined as
// structure tensors sum(w t t^T) and the sign is chosen afterwards for the whole layer.
struct Accum {
  glm::dmat3 tensor{0.0};
  glm::dvec3 first{0.0};    // a sample's line: the power iteration's start
  int count = 0;
};

// The principal eigenvector of a symmetric positive semi-definite 3x3 matrix (power iteration
// from `start`, which lies near it: the matrices here are sums of nearly parallel lines) and its
// eigenvalue.
glm::dvec3 principal(const glm::dmat3& m, glm::dvec3 start, double& r_value) {
  glm::dvec3 v = start;
  for (int it = 0; it < 32; ++it) {
    const glm::dvec3 w = m * v;
    const double l = glm::length(w);
    if (!(l > 1e-300)) break;
    v = w / l;
  }
  r_value = glm::dot(v, m * v);
  return v;
}

// The entry and exit parameters of the line p0 + t dir through the box [lo, hi]; false when it
// misses.
bool clip_to_box(const glm::dvec3& p0, const glm::dvec3& dir, const glm::dvec3& lo,
                 const glm::dvec3& hi, double& t0, double& t1) {
  t0 = -1e300;
  t1 = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12) {
      if (p0[a] < lo[a] || p0[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - p0[a]) / dir[a], tb = (hi[a] - p0[a]) / dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

// Outward normal of the hair at cell c: toward the walls and the outside of the box among its
// 26 neighbours (the empty space the photo looks through). Body cells are not counted: they lie
// under the hair, not outside it. Zero when no such neighbour exists.
glm::dvec3 outward_normal(const volume::Volume& v, const glm::ivec3& c) {
  glm::dvec3 n(0.0);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const glm::ivec3 q = c + glm::ivec3(dx, dy, dz);
        const bool empty = !v.grid.contains(q) || v.wall(v.grid.index(q));
        if (!empty) continue;
        const glm::dvec3 o(dx, dy, dz);
        n += o / glm::length(o);
      }
  const double len = glm::length(n);
  return len > 1e-9 ? n / len : glm::dvec3(0.0);
}

// Signs for the layer's lines. The reference (the prior's direction, or gravity where there is
// none) decides only where it is clearly not perpendicular to the line (|cos| >= 0.5: hair on
// the sides runs down, and the strokes-and-scalp field agrees); elsewhere, on the crown where
// the lines are level and the scalp's field is radial, a sign is carried from neighbour to
// neighbour across the layer (breadth first from the confident cells, in cell order, each cell
// agreeing with the sum of its already-signed 26 neighbours), since the hair's direction turns
// smoothly over the head. Cells no confident cell reaches take the reference's sign.
void orient_lines(const volume::Grid& g, const std::vector<std::int64_t>& cells,
                  std::vector<glm::dvec3>& lines, const OrientationField* prior,
                  const glm::dvec3& gravity) {
  const size_t n = cells.size();
  std::unordered_map<std::int64_t, size_t> slot;
  slot.reserve(n);
  for (size_t q = 0; q < n; ++q) slot[cells[q]] = q;
  auto ref = [&](size_t q) {
    if (prior != nullptr) {
      const glm::dvec3 pr(prior->direction[size_t(cells[q])]);
      if (glm::length(pr) > 0.5) return pr;
    }
    return gravity;
  };
  std::vector<std::uint8_t> fixed(n, 0);
  std::vector<size_t> queue;
  queue.reserve(n);
  auto fix_by_ref = [&](size_t q) {
    if (glm::dot(lines[q], ref(q)) < 0) lines[q] = -lines[q];
    fixed[q] = 1;
    queue.push_back(q);
  };
  for (size_t q = 0; q < n; ++q)
    if (std::abs(glm::dot(lines[q], ref(q))) >= 0.5) fix_by_ref(q);
  size_t head = 0;
  auto flood = [&]() {
    for (; head < queue.size(); ++head) {
      const glm::ivec3 c = g.coords(cells[queue[head]]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const glm::ivec3 nc = c + glm::ivec3(dx, dy, dz);
            if (!g.contains(nc)) continue;
            const auto it = slot.find(g.index(nc));
            if (it == slot.end() || fixed[it->second]) continue;
            const size_t j = it->second;
            // Agree with every signed neighbour of j, not only the one that reached it.
            glm::dvec3 sum(0.0);
            for (int ez = -1; ez <= 1; ++ez)
              for (int ey = -1; ey <= 1; ++ey)
                for (int ex = -1; ex <= 1; ++ex) {
                  const glm::ivec3 mc = nc + glm::ivec3(ex, ey, ez);
                  if (!g.contains(mc)) continue;
                  const auto jt = slot.find(g.index(mc));
                  if (jt != slot.end() && fixed[jt->second]) sum += lines[jt->second];
                }
            if (glm::dot(lines[j], sum) < 0) lines[j] = -lines[j];
            fixed[j] = 1;
            queue.push_back(j);
          }
    }
  };
  flood();
  for (size_t q = 0; q < n; ++q)
    if (!fixed[q]) {
      fix_by_ref(q);
      flood();
    }
}

}  // namespace

Status validate(const PhotoView& view) {
  const std::string who = view.name.empty() ? std::string("photo view") : view.name;
  if (view.width <= 0 || view.height <= 0)
    return bad_input(fmt::format("{}: photo constraints need a photo size, found {} x {}", who,
                                 view.width, view.height));
  const size_t n = size_t(view.width) * size_t(view.height);
  if (view.angle.size() != n || view.confidence.size() != n || view.mask.size() != n)
    return bad_input(fmt::format("{}: the orientation field ({} angles, {} confidences) and the "
                                 "hair mask ({} pixels) must each have {} x {} = {} pixels",
                                 who, view.angle.size(), view.confidence.size(),
                                 view.mask.size(), view.width, view.height, n));
  if (!(view.weight >= 0) || !std::isfinite(view.weight))
    return bad_input(fmt::format("{}: photo weight {} must be a finite number >= 0", who,
                                 view.weight));
  const double tl = glm::length(view.toward);
  if (!(std::abs(tl - 1.0) < 1e-6))
    return bad_input(fmt::format("{}: the view direction must be a unit vector", who));
  const glm::dmat3 m = glm::transpose(glm::dmat3(view.to_x, view.to_y, view.toward));
  if (!(std::abs(glm::determinant(m)) > 1e-12))
    return bad_input(fmt::format("{}: the camera projection is degenerate (alignment scale 0?)",
                                 who));
  return {};
}

Result<SoftTargets> photo_constraints(const volume::Volume& v, std::span<const PhotoView> views,
                                      const OrientationField* prior,
                                      const PhotoConstraintOptions& o,
                                      PhotoConstraintStats* r_stats) {
  if (!(o.min_confidence >= 0 && o.min_confidence <= 1))
    return bad_input(fmt::format("photo constraints: min_confidence {} is outside [0, 1]",
                                 o.min_confidence));
  if (!(o.sample_step > 0 && o.sample_step <= 16))
    return bad_input(fmt::format("photo constraints: sample_step {} is outside (0, 16] cells",
                                 o.sample_step));
  if (!(o.max_depth_slope >= 0 && o.max_depth_slope <= 100))
    return bad_input(fmt::format("photo constraints: max_depth_slope {} is outside [0, 100]",
                                 o.max_depth_slope));
  const volume::Grid& g = v.grid;
  const bool use_prior = prior != nullptr && prior->grid.dims == g.dims &&
                         prior->direction.size() == size_t(g.count());
  PhotoConstraintStats st;
  std::unordered_map<std::int64_t, Accum> total;          // over the views
  const glm::dvec3 lo = g.origin, hi = g.origin + glm::dvec3(g.dims) * g.cell;
  const glm::dvec3 gravity(0.0, -1.0, 0.0);

  for (const PhotoView& view : views) {
    COIF_TRY(validate(view));
    std::int64_t view_cells = 0;
    if (view.weight <= 0) {
      st.per_view_cells.push_back(0);
      continue;
    }
    // Rows to_x, to_y, toward: photo pixel (x, y) and depth t -> world point by the inverse.
    const glm::dmat3 m = glm::transpose(glm::dmat3(view.to_x, view.to_y, view.toward));
    const glm::dmat3 inv = glm::inverse(m);
    const glm::dvec3 ray_dir = inv * glm::dvec3(0, 0, 1);   // +t moves toward the camera
    const double cm_per_px = glm::length(inv * glm::dvec3(1, 0, 0));
    const double step_px = std::max(1.0, o.sample_step * g.cell / cm_per_px);
    const double march = 0.25 * g.cell / glm::length(ray_dir);
    std::unordered_map<std::int64_t, Accum> mine;
    for (double py = 0.5 * step_px; py < view.height; py += step_px)
      for (double px = 0.5 * step_px; px < view.width; px += step_px) {
        const int ix = std::min(view.width - 1, int(px)), iy = std::min(view.height - 1, int(py));
        const size_t pi = size_t(iy) * size_t(view.width) + size_t(ix);
        if (!view.mask[pi]) continue;
        const float conf = view.confidence[pi];
        if (!(conf >= o.min_confidence)) continue;
        ++st.samples;
        const glm::dvec3 p0 =
            inv * glm::dvec3(double(ix) + 0.5 - view.offset.x, double(iy) + 0.5 - view.offset.y, 0);
        double t0, t1;
        if (!clip_to_box(p0, ray_dir, lo, hi, t0, t1)) continue;
        // From the camera side inward: the first cell that is not a wall.
        std::int64_t hit = -1;
        glm::ivec3 hit_c(0);
        std::int64_t last = -1;
        for (double t = t1 - 1e-9; t >= t0; t -= march) {
          const glm::ivec3 c = g.cell_of(p0 + t * ray_dir);
          if (!g.contains(c)) continue;
          const std::int64_t idx = g.index(c);
          if (idx == last) continue;
          last = idx;
          if (v.wall(idx)) continue;
          if (v.unknown(idx)) {
            hit = idx;
            hit_c = c;
          }
          break;   // free: the seen cell; constrained or body: hard data or skin, no target
        }
        if (hit < 0) continue;
        ++st.hits;
        // The photo's orientation as a world direction in the image plane.
        const double a = view.angle[pi];
        glm::dvec3 e = inv * glm::dvec3(std::cos(a), std::sin(a), 0.0);
        const double el = glm::length(e);
        if (!(el > 0)) continue;
        e /= el;
        const glm::dvec3 toward = ray_dir / glm::length(ray_dir);
        glm::dvec3 n = outward_normal(v, hit_c);
        if (glm::dot(n, toward) <= 0) n = toward;   // no empty neighbour facing the camera
        // t = e + b toward with t . n = 0; the slope b is capped near the silhouette.
        const double nt = std::max(glm::dot(n, toward), 1e-3);
        const double b = std::clamp(-glm::dot(e, n) / nt, -o.max_depth_slope, o.max_depth_slope);
        glm::dvec3 target = glm::normalize(e + b * toward);
        Accum& acc = mine[hit];
        const double w = double(conf) * view.weight;
        acc.tensor += w * glm::outerProduct(target, target);
        if (acc.count == 0) acc.first = target;
        acc.count += 1;
      }
    for (const auto& [cell, acc] : mine) {
      Accum& t = total[cell];
      t.tensor += acc.tensor / double(acc.count);   // the view's mean
      if (t.count == 0) t.first = acc.first;
      t.count += 1;
      ++view_cells;
    }
    st.per_view_cells.push_back(view_cells);
  }

  // Cells in index order, so the targets (and the solve) do not depend on hash order.
  std::vector<std::int64_t> cells;
  cells.reserve(total.size());
  for (const auto& [cell, acc] : total) cells.push_back(cell);
  std::sort(cells.begin(), cells.end());
  SoftTargets out;
  std::vector<glm::dvec3> lines;
  for (std::int64_t cell : cells) {
    const Accum& acc = total[cell];
    double value = 0;
    const glm::dvec3 d = principal(acc.tensor, acc.first, value);
    if (!(value > 1e-9)) continue;
    out.cells.push_back(cell);
    lines.push_back(d);
    out.weight.push_back(float(value));
    if (acc.count > 1) ++st.shared;
  }
  orient_lines(g, out.cells, lines, use_prior ? prior : nullptr, gravity);
  for (const glm::dvec3& d : lines) out.direction.push_back(glm::vec3(d));
  st.cells = std::int64_t(out.cells.size());
  if (r_stats != nullptr) *r_stats = st;
  return out;
}

}  // namespace coif::field
