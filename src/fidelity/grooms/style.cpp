#include "style.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/growth/scalar_map.h"

namespace coif::fidelity::style {

using glm::dvec3;

Result<std::vector<Root>> sample_roots(const head::HeadModel& head, int count, std::uint64_t seed) {
  auto distribution = growth::ScalpDistribution::build(head, growth::constant_map(1.0f), 256);
  if (!distribution) return distribution.error();
  growth::FollicleOptions fo;
  fo.sampling = growth::FollicleSampling::Jittered;
  fo.count = count;
  fo.seed = seed;
  auto follicles = growth::sample_follicles(head, *distribution, fo);
  if (!follicles) return follicles.error();
  std::vector<Root> roots;
  roots.reserve(follicles->size());
  const dvec3 c = head.scalp_center();
  for (const auto& f : *follicles) {
    const dvec3 d = f.point - c;
    roots.push_back(Root{f.point, f.normal, f.uv, std::atan2(d.x, d.z)});
  }
  return roots;
}

dvec3 tangential(const dvec3& v, const dvec3& n) { return v - glm::dot(v, n) * n; }

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

dvec3 parted_comb(const dvec3& p, double part_x, double lateral, double back, double front_weight) {
  // Above the ears the comb carries strands away from the part; lower down only gravity acts.
  // The comb acts on hair lying on the head: a strand that has left it (beside the ears, where
  // the head curves away) falls under gravity instead of flying off sideways.
  const double on_head = smoothstep(3.2, 2.0, body_distance(p));
  const double high = smoothstep(-2.0, 8.0, p.y) * on_head;
  const double side = p.x >= part_x ? 1.0 : -1.0;
  const double near_part = std::exp(-std::abs(p.x - part_x) / 6.0);
  dvec3 want(0, -1, 0);
  want.x += side * lateral * high * (0.4 + 0.6 * near_part);
  // In front of the ears, toward the back: front strands sweep back and aside around the face.
  want.z -= back * front_weight * smoothstep(0.0, 8.0, p.z) * high;
  return want;
}

dvec3 any_perpendicular(const dvec3& axis) {
  const dvec3 a = glm::normalize(axis);
  const dvec3 helper = std::abs(a.y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
  return glm::normalize(glm::cross(a, helper));
}

Result<Strands> build(const head::HeadModel& head, const GroomOptions& options,
                      int points_per_strand, const PlanFn& plan, const ClumpOptions& clump_options,
                      const FinishFn& finish) {
  auto roots = sample_roots(head, options.strands, options.seed);
  if (!roots) return roots.error();
  const std::size_t n = roots->size();
  if (n == 0) return internal_error("fidelity groom: no follicle could be placed on the scalp");

  // Clump centres: every k-th root of a second, coarser jittered sampling, so clumps are spread
  // evenly by area; each root joins the nearest centre, whose own nearest root is the guide.
  const int clump_count = std::max(1, options.strands / std::max(1, clump_options.strands_per_clump));
  auto centres = sample_roots(head, clump_count, options.seed ^ 0x9e3779b97f4a7c15ull);
  if (!centres) return centres.error();
  std::vector<int> clump_of(n, 0);
  parallel_for(0, static_cast<std::int64_t>(n), [&](std::int64_t i) {
    double best = std::numeric_limits<double>::max();
    for (std::size_t c = 0; c < centres->size(); ++c) {
      const double d = glm::distance((*roots)[i].point, (*centres)[c].point);
      if (d < best) best = d, clump_of[i] = static_cast<int>(c);
    }
  });
  std::vector<int> guide_of_clump(centres->size(), -1);
  std::vector<double> guide_distance(centres->size(), std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < n; ++i) {
    const int c = clump_of[i];
    const double d = glm::distance((*roots)[i].point, (*centres)[c].point);
    if (d < guide_distance[c]) guide_distance[c] = d, guide_of_clump[c] = static_cast<int>(i);
  }

  const std::uint64_t strand_seed = options.seed * 0x2545f4914f6cdd1dull + 17;
  const std::uint64_t clump_seed = options.seed * 0x9e3779b97f4a7c15ull + 91;
  std::vector<std::vector<dvec3>> lines(n);
  std::vector<FaceShield> shields(n);
  parallel_for_dynamic(0, static_cast<std::int64_t>(n), [&](std::int64_t i) {
    Draws draws{growth::RandomStream(strand_seed, static_cast<std::uint64_t>(i)),
                growth::RandomStream(clump_seed, static_cast<std::uint64_t>(clump_of[i]))};
    const Root& root = (*roots)[i];
    const DrapePlan p = plan(root, draws);
    shields[i] = p.shield;
    lines[i] = drape(p);
    if (finish) finish(root, draws, lines[i]);
  }, 16);

  // Clumping: a member's point at arc length s moves toward its guide's point at the same arc
  // length by w(t); the guide is read from the unclumped lines, so the order does not matter.
  const std::vector<std::vector<dvec3>> guides = [&] {
    std::vector<std::vector<dvec3>> g(centres->size());
    for (std::size_t c = 0; c < g.size(); ++c)
      if (guide_of_clump[c] >= 0) g[c] = lines[guide_of_clump[c]];
    return g;
  }();
  parallel_for_dynamic(0, static_cast<std::int64_t>(n), [&](std::int64_t i) {
    const auto& guide = guides[clump_of[i]];
    auto& line = lines[i];
    if (guide.size() < 2 || line.size() < 2 || clump_options.strength <= 0) return;
    // Both polylines step the same distance per point (drape's step) up to their second phase,
    // so equal indices are equal arc lengths.
    const double last = static_cast<double>(line.size() - 1);
    for (std::size_t k = 1; k < line.size(); ++k) {
      const double t = static_cast<double>(k) / last;
      const double w = clump_options.strength * std::pow(t, clump_options.exponent);
      const dvec3 g = guide[std::min(k, guide.size() - 1)];
      // A pull that would drag the point into the body (the guide passes the shoulder on its
      // other side) is weakened until it does not: pushing it out could come out far away.
      double wk = w;
      while (wk > 1e-3 && body_distance(line[k] + wk * (g - line[k])) < 0.1) wk *= 0.5;
      if (wk > 1e-3) line[k] = line[k] + wk * (g - line[k]);
    }
  }, 16);

  // Every point but the root back out of the body and the face's shield (clumping moved them).
  parallel_for_dynamic(0, static_cast<std::int64_t>(n), [&](std::int64_t i) {
    for (std::size_t k = 1; k < lines[i].size(); ++k)
      lines[i][k] = apply_shield(shields[i], push_out(lines[i][k], 0.1), lines[i][k - 1]);
  }, 16);

  Strands strands;
  strands.positions.reserve(n * static_cast<std::size_t>(points_per_strand));
  strands.radius.reserve(n * static_cast<std::size_t>(points_per_strand));
  for (const auto& line : lines) append_strand(strands, line, points_per_strand);
  // Resampled points lie on the polylines' chords, and a chord can clip a thin part (an ear)
  // or graze the skin; checked against the head mesh itself, whose faces also cut a little
  // inside or outside the distance field it was polygonised from.
  parallel_for_dynamic(0, static_cast<std::int64_t>(strands.strand_count()), [&](std::int64_t i) {
    auto pts = strands.strand_positions(static_cast<std::size_t>(i));
    for (std::size_t k = 1; k < pts.size(); ++k) {
      dvec3 q(pts[k]);
      for (int it = 0; it < 4 && head.inside(q); ++it) {
        const head::SurfacePoint near = head.closest(q);
        q = near.point + 0.15 * near.normal;
      }
      pts[k] = glm::vec3(q);
    }
  }, 16);
  if (Status ok = validate(strands, "fidelity groom"); !ok) return ok.error();
  return strands;
}

}  // namespace coif::fidelity::style

namespace coif::fidelity::style {

DrapePlan gather_plan(const Root& root, const glm::dvec3& tie, double reach) {
  DrapePlan plan;
  plan.root = root.point;
  plan.normal = root.normal;
  plan.max_length = 45.0;
  plan.bend_length = 1.0;  // pulled taut: follows the scalp closely
  plan.clearance_root = 0.12;
  plan.clearance_gain = 0.025;
  plan.clearance_max = 0.6;
  plan.steer = [tie](const dvec3& p, double, const dvec3&) { return tie - p; };
  plan.stop = [tie, reach](const dvec3& p, double) { return glm::distance(p, tie) < reach; };
  return plan;
}

}  // namespace coif::fidelity::style
