#include "coif/growth/grow.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/growth/follicles.h"
#include "coif/growth/resample.h"

namespace coif::growth {
namespace {

Status check_options(const GrowOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(o.length))
    return bad_input(fmt::format("growth length {} must be a positive number of cm", o.length));
  if (!(std::isfinite(o.step) && o.step >= 0))
    return bad_input(fmt::format("growth step {} must be >= 0 cm (0 = half a cell)", o.step));
  if (o.points_per_strand == 1 || o.points_per_strand < 0 || o.points_per_strand > 100000)
    return bad_input(fmt::format(
        "points per strand {} must be 2..100000 (or 0 to keep every growth step)",
        o.points_per_strand));
  if (!(std::isfinite(o.root_radius) && o.root_radius >= 0) ||
      !(std::isfinite(o.tip_radius) && o.tip_radius >= 0))
    return bad_input(fmt::format("strand radii (root {}, tip {}) must be >= 0 cm", o.root_radius,
                                 o.tip_radius));
  if (!positive(o.root_offset))
    return bad_input(fmt::format("root offset {} must be a positive number of cm", o.root_offset));
  if (!positive(o.slide_offset))
    return bad_input(fmt::format("slide offset {} must be a positive number of cm",
                                 o.slide_offset));
  if (!(std::isfinite(o.root_lift) && o.root_lift >= 0))
    return bad_input(fmt::format("root lift {} must be a finite number >= 0 (0.6 = the first "
                                 "step rises 31 degrees off the scalp)", o.root_lift));
  if (!(o.length_jitter >= 0 && o.length_jitter < 1))
    return bad_input(fmt::format("length jitter {} must be a fraction in [0, 1) (0.12 = strands "
                                 "up to 12% shorter)", o.length_jitter));
  return {};
}

// Cells where a step starting in them might touch the body surface: every cell within `reach`
// cells of a cell a body triangle's bounding box overlaps. Elsewhere a step cannot meet the
// surface (a segment that crosses it passes through a cell the crossing triangle's box
// overlaps, and starts within `reach` cells of that cell), so its exact test is skipped.
std::vector<std::uint8_t> near_body_cells(const head::HeadModel& head, const volume::Grid& g,
                                          int reach) {
  std::vector<std::uint8_t> near(std::size_t(g.count()), 0);
  const head::TriMesh& mesh = head.mesh();
  for (auto f : mesh.faces()) {
    glm::dvec3 lo(1e300), hi(-1e300);
    for (auto v : f.vertices()) {
      const auto& p = mesh.point(v);
      const glm::dvec3 q(p[0], p[1], p[2]);
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    const glm::ivec3 a = glm::max(g.cell_of(lo) - reach, glm::ivec3(0));
    const glm::ivec3 b = glm::min(g.cell_of(hi) + reach, g.dims - 1);
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) near[g.index(x, y, z)] = 1;
  }
  return near;
}

// Distance from each near cell's centre to the body surface (-1 elsewhere). Distance is
// 1-Lipschitz, so dist(p) >= dist(c) - |p - c| for any centre c: a step of length h from p
// cannot reach the surface when that bound exceeds h, and most steps of hair lying a little
// above the head need no ray cast.
std::vector<float> centre_distances(const head::HeadModel& head, const volume::Grid& g,
                                    const std::vector<std::uint8_t>& near) {
  std::vector<float> dist(near.size(), -1.0f);
  std::vector<std::int64_t> cells;
  for (std::int64_t i = 0; i < g.count(); ++i)
    if (near[i]) cells.push_back(i);
  parallel_for(0, std::int64_t(cells.size()), [&](std::int64_t k) {
    const std::int64_t i = cells[k];
    // Rounded down to float, so the bound stays conservative.
    dist[i] = std::nextafter(float(head.closest(g.center(g.coords(i))).distance), 0.0f);
  });
  return dist;
}

// The best lower bound on the distance from p to the surface from the 8 nearest centres.
double distance_bound(const volume::Grid& g, const std::vector<float>& dist, const glm::dvec3& p) {
  const glm::dvec3 t = (p - g.origin) / g.cell - 0.5;
  const glm::ivec3 c0(glm::floor(t));
  double best = 0.0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const glm::ivec3 c = c0 + glm::ivec3(dx, dy, dz);
        if (!g.contains(c)) continue;
        const float d = dist[g.index(c)];
        if (d < 0) continue;
        best = std::max(best, double(d) - glm::length(p - g.center(c)));
      }
  return best;
}

// Gravity, by the project's convention (+y up).
constexpr glm::dvec3 kGravity{0.0, -1.0, 0.0};

// Tries per step: the first direction and up to three deflections of it.
constexpr int kStepTries = 4;
// Stuck: after a deflection, less than kStuckFraction of the last kStuckSteps steps' path away
// from where the strand was kStuckSteps steps ago.
constexpr int kStuckSteps = 8;
constexpr double kStuckFraction = 0.25;
// A wall met within 30 degrees of head-on (the step's part along it below sin 30 degrees) is a
// face the hair ends at, not one it flows along: the strand slides at most kHeadOnCells cells
// along such walls (enough to slip past an edge it meets near it) before it ends there. Without
// the limit, hair falling onto the photo hull's bottom or a pruned floor would spread over it
// as a flat shelf.
constexpr double kGlancing = 0.5;
constexpr double kHeadOnCells = 5.0;

glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double len = glm::length(v);
  return len > 1e-12 ? v / len : fallback;
}

// The step from p along dir (length h) crosses the body: the direction of a step from p that
// slides along the surface instead, ending at least `offset` above the surface's tangent plane
// at the crossing; r_normal is the normal of that plane.
glm::dvec3 body_slide(const head::HeadModel& head, const glm::dvec3& p, const glm::dvec3& dir,
                      double h, double offset, glm::dvec3& r_normal) {
  const auto hit = head.ray_cast(p, dir, h);
  const glm::dvec3 n = hit ? hit->normal : head.closest(p).normal;
  r_normal = n;
  glm::dvec3 t = dir - glm::dot(dir, n) * n;
  if (glm::length(t) < 0.1) {
    // Nearly head-on: downhill on the skin, as hair falling onto it would go; on a level
    // patch (top of the shoulders, crown), outward from the vertical axis through the scalp.
    t = kGravity - glm::dot(kGravity, n) * n;
    if (glm::length(t) < 0.1) {
      glm::dvec3 r = p - head.scalp_center();
      r.y = 0;
      t = r - glm::dot(r, n) * n;
    }
  }
  t = unit_or(t, dir);
  // On skin other than the scalp, a slide more level than 60 degrees from gravity (a strand
  // riding along the crest of the shoulder in the direction it came in) takes the downhill
  // tangent instead where that is steeper: resting hair is pulled down the slope, and a few
  // millimetres off a rounded crest that leads off it in front or behind.
  if (hit && hit->part != head::BodyPart::Scalp && glm::dot(t, kGravity) < 0.5) {
    const glm::dvec3 s = kGravity - glm::dot(kGravity, n) * n;
    if (glm::length(s) > 1e-3 && glm::dot(glm::normalize(s), kGravity) > glm::dot(t, kGravity))
      t = glm::normalize(s);
  }
  glm::dvec3 q = p + h * t;
  // Keep the end `offset` above the tangent plane at the crossing (a nearest-point query per
  // slide would cost more than the step): on convex skin (shoulders, the head) the surface falls
  // away below that plane, so the end is at least that far off it; in a concave crease it may be
  // nearer, and the segment test of the retried step still keeps it outside.
  const glm::dvec3 x = hit ? hit->point : head.closest(p).point;
  const double above = glm::dot(q - x, n);
  if (above < offset) q += (offset - above) * n;
  return unit_or(q - p, dir);
}

// A wall cell the segment from p (cell cp) to q (cell cq, itself not a wall) passes through, if
// any. A step is at most a cell long, so only cells of the box spanned by cp and cq can be
// crossed; a diagonal step can clip the corner of one it does not end in.
std::optional<glm::ivec3> wall_crossed(const volume::Volume& v, const glm::dvec3& p,
                                       const glm::dvec3& q, const glm::ivec3& cp,
                                       const glm::ivec3& cq) {
  if (cp == cq) return std::nullopt;
  const volume::Grid& g = v.grid;
  const glm::ivec3 lo = glm::min(cp, cq), hi = glm::max(cp, cq);
  const glm::dvec3 d = q - p;
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const glm::ivec3 c(x, y, z);
        if (c == cp || c == cq || !g.contains(c) || !v.wall(g.index(c))) continue;
        // Slab test of the segment against the cell's box.
        const glm::dvec3 b0 = g.origin + glm::dvec3(c) * g.cell, b1 = b0 + g.cell;
        double t0 = 0, t1 = 1;
        for (int a = 0; a < 3 && t0 <= t1; ++a) {
          if (std::abs(d[a]) < 1e-15) {
            if (p[a] < b0[a] || p[a] >= b1[a]) t1 = -1;
            continue;
          }
          double ta = (b0[a] - p[a]) / d[a], tb = (b1[a] - p[a]) / d[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (t0 < t1) return c;
      }
  return std::nullopt;
}

// The step from p (cell cp) along dir would end in, or pass through, wall cell cq: a direction
// that runs along the wall (not normalised: its length says how glancing the step was), or
// nullopt when none is left. `attempt` 0 uses the wall's normal from the wall cells around cp;
// later attempts remove, in turn, each axis whose crossed cell face leads into a wall (corners,
// and where the neighbourhood normal cancels).
std::optional<glm::dvec3> wall_slide(const volume::Volume& v, const glm::ivec3& cp,
                                     const glm::ivec3& cq, const glm::dvec3& dir, int attempt) {
  const volume::Grid& g = v.grid;
  auto is_wall = [&](const glm::ivec3& c) { return g.contains(c) && v.wall(g.index(c)); };
  glm::dvec3 t = dir;
  if (attempt == 0) {
    glm::dvec3 n(0.0);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const glm::ivec3 o(dx, dy, dz);
          if (o != glm::ivec3(0) && is_wall(cp + o))
            n -= glm::dvec3(o) / glm::length(glm::dvec3(o));
        }
    if (glm::length(n) > 1e-9) {
      n = glm::normalize(n);
      t -= std::min(glm::dot(t, n), 0.0) * n;
    }
  }
  if (attempt > 0 || t == dir) {
    const glm::dvec3 before = t;
    int smallest = -1;
    for (int a = 0; a < 3; ++a) {
      if (cq[a] == cp[a]) continue;
      if (smallest < 0 || std::abs(t[a]) < std::abs(t[smallest])) smallest = a;
      glm::ivec3 across = cp;
      across[a] = cq[a];
      if (is_wall(across)) t[a] = 0;
    }
    // A step that clips a wall cell's corner (no face of cp's leads into it): give up the
    // smallest component that carries it there.
    if (t == before && smallest >= 0) t[smallest] = 0;
  }
  if (glm::length(t) < 0.1) return std::nullopt;
  return t;  // |t| = sin of the step's angle to the wall's normal (dir is unit)
}

}  // namespace

double length_jitter_factor(const GrowOptions& o, std::uint64_t index) {
  if (!(o.length_jitter > 0)) return 1.0;
  // A stream of its own ("length" in ASCII added to the seed): the follicle sampler draws
  // RandomStream(seed, index) for the same index, and sharing it would tie each strand's length
  // to its root's place in its stratum.
  RandomStream rng(o.seed + 0x6c656e677468ull, index);
  return 1.0 - o.length_jitter * rng.uniform();
}

double wall_trim_fraction(const GrowOptions& o, std::uint64_t index) {
  if (!(o.length_jitter > 0)) return 0.0;
  RandomStream rng(o.seed + 0x6c656e677468ull, index);
  rng.next();  // the length factor's draw
  return o.length_jitter * rng.uniform();
}

namespace {

// Cuts `trim` cm off the end of the polyline (keeping at least its first segment's start and
// `keep` cm); the new end lies on the old last kept segment, so it is as far from the body and
// walls as that segment. Returns the length removed.
double trim_end(std::vector<glm::dvec3>& poly, double trim, double keep) {
  double total = 0;
  for (std::size_t i = 1; i < poly.size(); ++i) total += glm::length(poly[i] - poly[i - 1]);
  trim = std::min(trim, total - keep);
  if (!(trim > 0)) return 0;
  double left = trim;
  while (poly.size() > 2) {
    const double seg = glm::length(poly.back() - poly[poly.size() - 2]);
    if (seg > left) break;
    left -= seg;
    poly.pop_back();
  }
  const glm::dvec3 a = poly[poly.size() - 2], b = poly.back();
  const double seg = glm::length(b - a);
  if (seg > 0 && left > 0) poly.back() = a + (b - a) * ((seg - left) / seg);
  return trim;
}

}  // namespace

// field::sample_neighbourhood's rule (Gaussian weights exp(-|p - c|^2 / h^2) over the 3x3x3
// cells around p's cell, cells with their own direction only, normalised; trilinear where the
// sum cancels), evaluated with separable weights: the Gaussian of a squared distance factors
// into one per axis, so 9 exponentials instead of 27. This is most of growth's time.
glm::dvec3 sample_direction(const field::OrientationField& f, const glm::dvec3& p,
                            FieldSampling sampling) {
  if (sampling == FieldSampling::Trilinear) return field::sample(f, p);
  const volume::Grid& g = f.grid;
  const glm::ivec3 centre = glm::clamp(g.cell_of(p), glm::ivec3(0), g.dims - 1);
  const double inv_h2 = 1.0 / (g.cell * g.cell);
  double w[3][3];
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < 3; ++k) {
      const double c = g.origin[axis] + (centre[axis] + k - 1 + 0.5) * g.cell;
      const double d = p[axis] - c;
      w[axis][k] = std::exp(-d * d * inv_h2);
    }
  glm::dvec3 sum(0.0);
  for (int dz = 0; dz < 3; ++dz) {
    const int z = centre.z + dz - 1;
    if (z < 0 || z >= g.dims.z) continue;
    for (int dy = 0; dy < 3; ++dy) {
      const int y = centre.y + dy - 1;
      if (y < 0 || y >= g.dims.y) continue;
      const double wyz = w[1][dy] * w[2][dz];
      for (int dx = 0; dx < 3; ++dx) {
        const int x = centre.x + dx - 1;
        if (x < 0 || x >= g.dims.x) continue;
        const std::int64_t i = g.index(x, y, z);
        if (!f.own[i]) continue;
        sum += (w[0][dx] * wyz) * glm::dvec3(f.direction[i]);
      }
    }
  }
  const double len = glm::length(sum);
  if (len > 1e-9) return sum / len;
  return field::sample(f, p);
}

StrandGrower::StrandGrower(const head::HeadModel& head, const volume::Volume& volume,
                           const field::OrientationField& field, const GrowOptions& options)
    : head_(&head), volume_(&volume), field_(&field), options_(options) {}

Result<StrandGrower> StrandGrower::create(const head::HeadModel& head,
                                          const volume::Volume& volume,
                                          const field::OrientationField& field,
                                          const GrowOptions& options) {
  COIF_TRY(check_options(options));
  const volume::Grid& g = volume.grid;
  if (g.dims != field.grid.dims || g.origin != field.grid.origin || g.cell != field.grid.cell ||
      std::int64_t(volume.kind.size()) != g.count() ||
      std::int64_t(field.direction.size()) != g.count())
    return internal_error("growth: the orientation field was not solved on this volume's grid");
  StrandGrower grower(head, volume, field, options);
  grower.step_ = options.step > 0 ? options.step : 0.5 * g.cell;
  grower.slide_offset_ = std::min(options.slide_offset, 0.25 * grower.step_);
  const int reach = std::max(1, int(std::ceil(grower.step_ / g.cell)));
  grower.near_ = near_body_cells(head, g, reach);
  grower.centre_dist_ = centre_distances(head, g, grower.near_);
  return grower;
}

glm::dvec3 StrandGrower::first_direction(const Follicle& f, const glm::dvec3& root) const {
  const glm::dvec3 n = unit_or(f.normal, glm::dvec3(0, 1, 0));
  if (options_.first_step_normal) return n;
  // The field's own sign: the scalp's constraints point downhill and the surfaces root to tip.
  const glm::dvec3 s = sample_direction(*field_, root, options_.sampling);
  glm::dvec3 t = s - glm::dot(s, n) * n;
  if (glm::length(t) < 0.1) t = kGravity - glm::dot(kGravity, n) * n;   // along n: downhill
  if (glm::length(t) < 0.1) return n;                                  // the very top
  return glm::normalize(glm::normalize(t) + options_.root_lift * n);
}

std::optional<GrownStrand> StrandGrower::grow(const Follicle& f, double target,
                                              double wall_trim) const {
  if (!(target > 0)) return std::nullopt;
  const volume::Grid& g = volume_->grid;
  const glm::dvec3 root = f.point + options_.root_offset * f.normal;
  const glm::ivec3 root_cell = g.cell_of(root);
  if (!g.contains(root_cell) || volume_->wall(g.index(root_cell)) || head_->inside(root))
    return std::nullopt;
  const double step = step_;
  std::vector<glm::dvec3> poly;
  poly.reserve(std::size_t(target / step) + 2);
  poly.push_back(root);
  glm::dvec3 p = root, d = first_direction(f, root);
  // The normal of the skin the last step slid along, if it did: a strand lying on skin keeps
  // to its tangent plane, so the next step starts there instead of striking the skin again
  // (half the ray casts where hair rests on the shoulders).
  std::optional<glm::dvec3> contact;
  // How far the strand has slid along walls it met head-on, since it last stepped clear of one.
  double head_on_run = 0;
  GrownStrand out;
  double travelled = 0;
  bool stopped = false;
  while (!stopped && travelled < target * (1 - 1e-12)) {
    const double h = std::min(step, target - travelled);
    const glm::ivec3 cp = g.cell_of(p);  // inside the grid: p was accepted
    glm::dvec3 dir = d, q(0.0);
    bool head_on = false, wall_hit = false;
    if (contact && glm::dot(dir, *contact) < 0) {
      const glm::dvec3 t = dir - glm::dot(dir, *contact) * *contact;
      if (glm::length(t) > 0.1) dir = glm::normalize(t);
    }
    std::optional<glm::dvec3> slid_on;
    bool free = false, deflected = false;
    GrowStop blocked = GrowStop::Body;
    for (int attempt = 0, wall_attempt = 0; attempt < kStepTries && !stopped; ++attempt) {
      q = p + h * dir;
      const glm::ivec3 cq = g.cell_of(q);
      if (!g.contains(cq)) {
        out.stop = GrowStop::Edge;
        stopped = true;
        break;
      }
      const std::int64_t iq = g.index(cq);
      std::optional<glm::ivec3> wall;
      if (volume_->wall(iq)) wall = cq;
      else wall = wall_crossed(*volume_, p, q, cp, cq);
      if (wall) {
        blocked = GrowStop::Wall;
        if (!options_.deflect) break;
        const auto t = wall_slide(*volume_, cp, *wall, dir, wall_attempt++);
        if (!t) break;
        head_on = head_on || glm::length(*t) < kGlancing;
        dir = glm::normalize(*t);
        deflected = wall_hit = out.slid_wall = true;
        continue;
      }
      if ((near_[g.index(cp)] || near_[iq]) &&
          distance_bound(g, centre_dist_, p) <= h * (1 + 1e-9)) {
        ++out.body_tests;
        if (head_->segment_hits(p, q)) {
          blocked = GrowStop::Body;
          if (!options_.deflect) break;
          glm::dvec3 n;
          dir = body_slide(*head_, p, dir, h, slide_offset_, n);
          slid_on = n;
          deflected = out.slid_body = true;
          continue;
        }
      }
      free = true;
      break;
    }
    if (stopped) break;
    head_on_run = head_on ? head_on_run + h : (wall_hit ? head_on_run : 0.0);
    if (!free || head_on_run > kHeadOnCells * g.cell ||
        (deflected && poly.size() > std::size_t(kStuckSteps) &&
         glm::length(q - poly[poly.size() - kStuckSteps]) <
             kStuckFraction * kStuckSteps * step)) {
      out.stop = blocked;
      break;
    }
    if (deflected) ++out.slide_steps;
    poly.push_back(q);
    travelled += h;
    p = q;
    d = dir;
    contact = slid_on;
    glm::dvec3 next = sample_direction(*field_, p, options_.sampling);
    if (glm::dot(next, d) < 0) next = -next;
    const double len = glm::length(next);
    if (len > 1e-9) d = next / len;
  }
  // Ends stuck at a wall would all lie on its surface (the hull's, a pruned region's): cut each
  // back by its own amount so they are feathered like ends grown to length.
  if (out.stop == GrowStop::Wall && wall_trim > 0 && poly.size() >= 2)
    travelled -= trim_end(poly, wall_trim, std::min(travelled, step));
  out.steps = std::int64_t(poly.size()) - 1;
  if (poly.size() < 2) return std::nullopt;
  out.length = travelled;
  std::vector<glm::dvec3> res;
  std::span<const glm::dvec3> final_points = poly;
  if (options_.points_per_strand >= 2) {
    res.reserve(std::size_t(options_.points_per_strand));
    resample_polyline(poly, options_.points_per_strand, res);
    final_points = res;
  }
  out.points.reserve(final_points.size());
  for (const glm::dvec3& v : final_points) out.points.emplace_back(v);
  // Radius by arc-length fraction along the output points.
  double len = 0;
  for (std::size_t i = 1; i < out.points.size(); ++i)
    len += glm::length(glm::dvec3(out.points[i] - out.points[i - 1]));
  out.radius.resize(out.points.size());
  double at = 0;
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    if (i > 0) at += glm::length(glm::dvec3(out.points[i] - out.points[i - 1]));
    const double t = len > 0 ? std::min(at / len, 1.0) : 0.0;
    out.radius[i] = float(taper_radius(t, options_.root_radius, options_.tip_radius));
  }
  return out;
}

Result<Strands> grow_strands(const head::HeadModel& head, const volume::Volume& volume,
                             const field::OrientationField& field,
                             std::span<const Follicle> follicles, const ScalarMap& length_map,
                             const GrowOptions& options, GrowStats* r_stats, Progress& progress) {
  auto made = StrandGrower::create(head, volume, field, options);
  if (!made) return made.error();
  const StrandGrower& grower = *made;
  ProgressStage stage(progress, "growth");

  const std::int64_t n = std::int64_t(follicles.size());
  std::vector<std::optional<GrownStrand>> grown(static_cast<std::size_t>(n));
  std::atomic<std::int64_t> bald{0}, done{0};

  parallel_for_dynamic(0, n, [&](std::int64_t s) {
    if (progress.cancelled()) return;
    const Follicle& f = follicles[s];
    const double full = options.length * double(length_map.sample(f.uv));
    const double target = full * length_jitter_factor(options, std::uint64_t(s));
    if (!(target > 0)) bald.fetch_add(1, std::memory_order_relaxed);
    else
      grown[std::size_t(s)] =
          grower.grow(f, target, full * wall_trim_fraction(options, std::uint64_t(s)));
    const std::int64_t k = done.fetch_add(1, std::memory_order_relaxed) + 1;
    if ((k & 1023) == 0) progress.update(double(k) / double(n));
  });
  if (progress.cancelled()) return cancelled();

  // Assemble in follicle order (deterministic whatever the schedule).
  GrowStats st;
  Strands strands;
  strands.offsets.assign(1, 0);
  std::int64_t total = 0;
  double length_sum = 0;
  std::int64_t stops[4] = {0, 0, 0, 0};
  for (const auto& g : grown) {
    if (!g) continue;
    total += std::int64_t(g->points.size());
    strands.offsets.push_back(std::uint32_t(std::min<std::int64_t>(total, UINT32_MAX)));
    length_sum += g->length;
    st.steps += g->steps;
    st.body_tests += g->body_tests;
    st.slide_steps += g->slide_steps;
    st.slid_body += g->slid_body ? 1 : 0;
    st.slid_wall += g->slid_wall ? 1 : 0;
    ++stops[int(g->stop)];
    ++st.strands;
  }
  if (total > std::int64_t(UINT32_MAX))
    return bad_input(fmt::format("{} strand points exceed the 4 billion a strand set can hold: "
                                 "lower the strand count or the points per strand", total));
  strands.positions.resize(std::size_t(total));
  strands.radius.resize(std::size_t(total));
  std::vector<std::int64_t> slot(std::size_t(n), -1);
  for (std::int64_t s = 0, k = 0; s < n; ++s)
    if (grown[std::size_t(s)]) slot[std::size_t(s)] = k++;
  parallel_for(0, n, [&](std::int64_t s) {
    if (slot[std::size_t(s)] < 0) return;
    const GrownStrand& g = *grown[std::size_t(s)];
    std::copy(g.points.begin(), g.points.end(),
              strands.positions.begin() + strands.offsets[std::size_t(slot[std::size_t(s)])]);
    std::copy(g.radius.begin(), g.radius.end(),
              strands.radius.begin() + strands.offsets[std::size_t(slot[std::size_t(s)])]);
  });

  st.points = total;
  st.stopped_length = stops[int(GrowStop::Length)];
  st.stopped_edge = stops[int(GrowStop::Edge)];
  st.stopped_wall = stops[int(GrowStop::Wall)];
  st.stopped_body = stops[int(GrowStop::Body)];
  st.bald = bald.load();
  st.dropped = n - st.bald - st.strands;
  st.mean_length = st.strands > 0 ? length_sum / double(st.strands) : 0.0;
  if (r_stats) *r_stats = st;
  if (st.strands == 0)
    return bad_input(fmt::format(
        "no strand could grow from {} follicles: every one was bald (length map 0), outside the "
        "volume, in deleted or carved cells or blocked at its first step",
        n));
  return strands;
}

}  // namespace coif::growth
