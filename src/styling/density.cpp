#include "coif/styling/density.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "coif/core/parallel.h"
#include "coif/head/head_model.h"
#include "coif/styling/random.h"
#include "coif/styling/strand_ops.h"

namespace coif::styling {

bool UvRegion::contains(const glm::dvec2& uv) const {
  if (shape == Shape::Rect) return uv.x >= min.x && uv.y >= min.y && uv.x <= max.x && uv.y <= max.y;
  const glm::dvec2 d = uv - center;
  return glm::dot(d, d) <= radius * radius;
}

Status check(const DensityParams& p) {
  const UvRegion& r = p.region;
  if (r.shape == UvRegion::Shape::Rect) {
    if (!(r.min.x <= r.max.x && r.min.y <= r.max.y) || !std::isfinite(r.min.x + r.min.y + r.max.x + r.max.y))
      return bad_input("density: uv_min must be <= uv_max on both axes (finite uv numbers)");
  } else if (!(r.radius > 0.0) || !std::isfinite(r.radius + r.center.x + r.center.y)) {
    return bad_input(fmt::format("density: uv_radius must be > 0, found {}", r.radius));
  }
  if (!(p.density >= 0.0) || !std::isfinite(p.density))
    return bad_input(fmt::format("density: density must be >= 0 strands per cm^2, found {}", p.density));
  if (p.density > 1e5)
    return bad_input(fmt::format("density: density {} strands per cm^2 is beyond any scalp "
                                 "(about 100-300); use at most 100000", p.density));
  return {};
}

namespace {

glm::dvec4 region_bounds(const UvRegion& r) {
  glm::dvec4 b = r.shape == UvRegion::Shape::Rect
                     ? glm::dvec4(r.min, r.max)
                     : glm::dvec4(r.center - r.radius, r.center + r.radius);
  return glm::clamp(b, 0.0, 1.0);
}

double median(std::vector<double> v, double fallback) {
  if (v.empty()) return fallback;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

Result<DensityReport> adjust_density(Strands& strands, const Mask& mask,
                                     const DensityParams& params, const ToolContext& ctx) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "density"));
  if (!ctx.head)
    return bad_input("density: the tool needs the head model (scalp uv); none was given");
  const head::HeadModel& head = *ctx.head;
  const UvRegion& region = params.region;
  const glm::dvec4 b = region_bounds(region);

  // Area of the region by a midpoint rule over its bounding rectangle; the grid's area density
  // values double as the envelope for rejection sampling of new follicles.
  constexpr int kGrid = 128;
  std::vector<double> dens(kGrid * kGrid, 0.0);
  const glm::dvec2 cell((b.z - b.x) / kGrid, (b.w - b.y) / kGrid);
  parallel_for(0, kGrid * kGrid, [&](std::int64_t c) {
    const glm::dvec2 uv(b.x + (double(c % kGrid) + 0.5) * cell.x, b.y + (double(c / kGrid) + 0.5) * cell.y);
    if (region.contains(uv)) dens[std::size_t(c)] = head.scalp_area_density(uv);
  });
  DensityReport rep;
  double max_density = 0.0;
  for (double d : dens) {
    rep.area_cm2 += d * cell.x * cell.y;
    max_density = std::max(max_density, d);
  }
  rep.target = int(std::lround(params.density * rep.area_cm2));

  // Strands rooted in the region.
  const std::size_t n = strands.strand_count();
  std::vector<std::uint8_t> in_region(n, 0);
  parallel_for(0, std::int64_t(n), [&](std::int64_t i) {
    const auto uv = head.scalp_to_uv(glm::dvec3(strands.positions[strands.offsets[i]]));
    in_region[std::size_t(i)] = uv && region.contains(*uv) ? 1 : 0;
  });
  std::vector<std::size_t> members, candidates;
  for (std::size_t i = 0; i < n; ++i)
    if (in_region[i]) {
      members.push_back(i);
      if (mask[i]) candidates.push_back(i);
    }
  rep.before = int(members.size());

  if (rep.target < rep.before) {
    std::size_t remove = std::size_t(rep.before - rep.target);
    if (remove > candidates.size()) {
      log::warning("density: {} strands should go but only {} of the region's strands are "
                   "selected; removing those", remove, candidates.size());
      remove = candidates.size();
    }
    // Seeded partial Fisher-Yates: the first `remove` entries become the removed set.
    for (std::size_t k = 0; k < remove; ++k) {
      const std::size_t j = k + std::size_t(uniform01(params.seed, 0x5e1ec7, k) * double(candidates.size() - k));
      std::swap(candidates[k], candidates[std::min(j, candidates.size() - 1)]);
    }
    std::vector<std::uint8_t> drop(n, 0);
    for (std::size_t k = 0; k < remove; ++k) drop[candidates[k]] = 1;
    Strands out;
    out.offsets.reserve(n + 1 - remove);
    const bool has_color = !strands.color.empty();
    for (std::size_t i = 0; i < n; ++i) {
      if (drop[i]) continue;
      const std::size_t a = strands.offsets[i], e = strands.offsets[i + 1];
      out.positions.insert(out.positions.end(), strands.positions.begin() + a, strands.positions.begin() + e);
      out.radius.insert(out.radius.end(), strands.radius.begin() + a, strands.radius.begin() + e);
      if (has_color) out.color.insert(out.color.end(), strands.color.begin() + a, strands.color.begin() + e);
      out.offsets.push_back(std::uint32_t(out.positions.size()));
    }
    strands = std::move(out);
    rep.removed = int(remove);
    return rep;
  }
  if (rep.target == rep.before) return rep;

  if (!ctx.field || !ctx.volume)
    return bad_input("density: adding strands needs the volume and its 3D orientation field to "
                     "grow them; none was given (solve the field first)");
  if (!(max_density > 0.0))
    return bad_input("density: the uv region does not cover any scalp; move it inside [0,1]^2");

  // New strands look like the region's own (medians), else the growth defaults.
  NewStrandShape g = params.growth;
  {
    std::vector<double> len, pts, r0, r1;
    for (std::size_t i : members) {
      len.push_back(polyline_length(strands.strand_positions(i)));
      pts.push_back(double(strands.points_in(i)));
      r0.push_back(strands.radius[strands.offsets[i]]);
      r1.push_back(strands.radius[strands.offsets[i + 1] - 1]);
    }
    if (g.length <= 0.0) g.length = median(len, 25.0);
    if (g.points <= 0) g.points = int(median(pts, 32.0));
    if (g.root_radius <= 0.0) g.root_radius = median(r0, 0.006);
    if (g.tip_radius <= 0.0) g.tip_radius = median(r1, 0.002);
    g.length = std::max(g.length, 1e-3);
    g.points = std::max(g.points, 2);
  }

  growth::GrowOptions options = ctx.growth;
  options.length = g.length;
  options.points_per_strand = g.points;
  options.root_radius = g.root_radius;
  options.tip_radius = g.tip_radius;
  auto made = growth::StrandGrower::create(head, *ctx.volume, *ctx.field, options);
  if (!made) return made.error();
  const growth::StrandGrower& grower = *made;

  // Follicle k tries draws (k, 0), (k, 1), ...: independent of the thread schedule.
  const int missing = rep.target - rep.before;
  std::vector<std::optional<growth::GrownStrand>> grown(static_cast<std::size_t>(missing));
  const double envelope = max_density * 1.05;  // midpoint maxima underestimate slightly
  parallel_for_dynamic(0, missing, [&](std::int64_t k) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      // Rejection sampling by area; bounded so a pathological region cannot loop forever.
      for (int tries = 0; tries < 1000; ++tries) {
        const std::uint64_t stream = std::uint64_t(attempt) * 1000 + std::uint64_t(tries);
        const glm::dvec2 uv(b.x + (b.z - b.x) * uniform01(params.seed, 3 * std::uint64_t(k), stream),
                            b.y + (b.w - b.y) * uniform01(params.seed, 3 * std::uint64_t(k) + 1, stream));
        if (!region.contains(uv)) continue;
        const double a = head.scalp_area_density(uv);
        if (uniform01(params.seed, 3 * std::uint64_t(k) + 2, stream) * envelope > a) continue;
        const auto sp = head.uv_to_scalp(uv);
        if (!sp) continue;
        grown[std::size_t(k)] = grower.grow(growth::Follicle{uv, sp->point, sp->normal}, g.length);
        break;
      }
      if (grown[std::size_t(k)]) return;
    }
  });
  const bool has_color = !strands.color.empty();
  for (std::size_t k = 0; k < grown.size(); ++k) {
    auto& s = grown[k];
    if (!s) continue;
    std::vector<glm::vec3> color;
    if (has_color) {
      // Colour profile (by normalised arc length) of a strand of the region, else of strand 0.
      const std::size_t donor = members.empty() ? 0 : members[k % members.size()];
      std::vector<double> t(s->points.size());
      for (std::size_t j = 0; j < t.size(); ++j) t[j] = double(j) / double(t.size() - 1);
      StrandPatch tmp;
      retaper(strands, donor, t, tmp);
      color = std::move(tmp.color);
    }
    strands.add_strand(s->points, s->radius, color);
    ++rep.added;
  }
  if (rep.added < missing)
    log::warning("density: grew {} of {} new strands; the other follicles could not grow a "
                 "strand (the field leaves the volume or enters the head right at the scalp)",
                 rep.added, missing);
  return rep;
}

}  // namespace coif::styling
