#include "coif/growth/tie_routing.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/growth/resample.h"
#include "coif/head/head_model.h"

namespace coif::growth {

namespace {

// Counter-based, so a strand's place in the ring does not depend on the thread schedule.
double uniform01(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed ^ (i * 0x9E3779B97F4A7C15ull) ^ 0x544945ull;  // "TIE"
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-53;
}

void push_out(const head::HeadModel& head, glm::dvec3& p, double offset) {
  const head::SurfacePoint s = head.closest(p);
  if (head.inside(p) || s.distance < offset) p = s.point + offset * s.normal;
}

double length_of(std::span<const glm::dvec3> pts) {
  double l = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) l += glm::length(pts[k] - pts[k - 1]);
  return l;
}

// The combed path from the root to the ring point (rule 2 of the header).
std::vector<glm::dvec3> combed_path(const head::HeadModel& head, const glm::dvec3& root, const glm::dvec3& target,
                                    const volume::TieRing& tie, const TieRoutingOptions& o) {
  const glm::dvec3 before = target - o.approach * tie.normal;
  std::vector<glm::dvec3> path{root};
  auto run_to = [&](const glm::dvec3& to) {
    const glm::dvec3 from = path.back();
    const int n = std::max(1, int(std::ceil(glm::length(to - from) / o.step)));
    for (int k = 1; k <= n; ++k) path.push_back(glm::mix(from, to, double(k) / n));
  };
  run_to(before);
  run_to(target);
  for (std::size_t k = 1; k + 1 < path.size(); ++k) push_out(head, path[k], o.offset);
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<glm::dvec3> next = path;
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      next[k] = 0.25 * path[k - 1] + 0.5 * path[k] + 0.25 * path[k + 1];
      push_out(head, next[k], o.offset);
    }
    path = std::move(next);
  }
  return path;
}

}  // namespace

Result<TieRoutingStats> route_through_ties(Strands& strands, const head::HeadModel& head,
                                           const StrandGrower& grower,
                                           std::span<const volume::TieRing> ties,
                                           std::span<const std::vector<std::uint8_t>> members,
                                           const TieRoutingOptions& o) {
  if (!(o.gather > 0.0 && o.gather <= 1.0)) return bad_input(fmt::format("ties: gather must be in (0, 1], found {}", o.gather));
  if (!(o.approach >= 0.0) || !std::isfinite(o.approach)) return bad_input("ties: approach must be a finite number >= 0 cm");
  if (!(o.offset > 0.0) || !(o.step > 0.0)) return bad_input("ties: offset and step must be > 0 cm");
  if (members.size() != ties.size()) return internal_error("route_through_ties: one member list per tie");
  const std::size_t n = strands.strand_count();
  for (const auto& m : members)
    if (m.size() != n)
      return internal_error(fmt::format("route_through_ties: {} member flags for {} strands", m.size(), n));
  TieRoutingStats stats;
  if (ties.empty() || n == 0) return stats;

  const GrowOptions& go = grower.options();
  std::vector<std::vector<glm::vec3>> new_points(n);
  std::vector<std::vector<float>> new_radius(n);
  std::atomic<std::int64_t> routed{0}, ended{0}, too_short{0};
  parallel_for_dynamic(0, std::int64_t(n), [&](std::int64_t si) {
    const std::size_t i = std::size_t(si);
    std::size_t t = 0;
    while (t < ties.size() && !members[t][i]) ++t;
    if (t == ties.size()) return;
    const volume::TieRing& tie = ties[t];
    const auto pts = strands.strand_positions(i);
    std::vector<glm::dvec3> grown(pts.begin(), pts.end());
    const double L = length_of(grown);
    const glm::dvec3 root = grown.front();
    // The ring's plane basis and the root's angle about the axis.
    const glm::dvec3 helper = std::abs(tie.normal.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(tie.normal, helper)), e2 = glm::cross(tie.normal, e1);
    const glm::dvec3 rel = root - tie.center;
    const double angle = std::atan2(glm::dot(rel, e2), glm::dot(rel, e1));
    const double rho = o.gather * tie.radius * std::sqrt(uniform01(o.seed, i));
    const glm::dvec3 target = tie.center + rho * (std::cos(angle) * e1 + std::sin(angle) * e2);
    std::vector<glm::dvec3> path = combed_path(head, root, target, tie, o);
    const double to_tie = length_of(path);
    if (to_tie >= L) {
      // Too short to reach the band: it lies combed toward the tie and ends on the way, as a
      // short layer pulled back with the rest does (left as grown it would stand off the head).
      ++too_short;
      std::vector<double> s(path.size(), 0.0);
      for (std::size_t k = 1; k < path.size(); ++k) s[k] = s[k - 1] + glm::length(path[k] - path[k - 1]);
      std::size_t end = 1;
      while (end + 1 < path.size() && s[end] < L) ++end;
      const double f = s[end] > s[end - 1] ? std::clamp((L - s[end - 1]) / (s[end] - s[end - 1]), 0.0, 1.0) : 1.0;
      path[end] = glm::mix(path[end - 1], path[end], f);
      path.resize(end + 1);
    } else {
      Follicle f;
      f.normal = tie.normal;
      f.point = target - go.root_offset * tie.normal;  // grow() starts root_offset along the normal
      const auto beyond = grower.grow(f, L - to_tie);
      if (beyond && beyond->points.size() >= 2) {
        for (std::size_t k = 1; k < beyond->points.size(); ++k) path.emplace_back(beyond->points[k]);
        ++routed;
      } else {
        ++ended;
      }
    }
    const int count = go.points_per_strand >= 2 ? go.points_per_strand : int(path.size());
    std::vector<glm::dvec3> res;
    resample_polyline(path, count, res);
    // The tapering of the strand as grown, by arc-length fraction.
    const auto rad = strands.strand_radius(i);
    const float r0 = rad.front(), r1 = rad.back();
    auto& out = new_points[i];
    auto& outr = new_radius[i];
    out.reserve(res.size());
    for (const glm::dvec3& p : res) out.emplace_back(p);
    outr.resize(res.size());
    for (std::size_t k = 0; k < res.size(); ++k)
      outr[k] = float(taper_radius(double(k) / double(res.size() - 1), r0, r1));
  });
  stats.routed = routed;
  stats.ended = ended;
  stats.too_short = too_short;
  Strands out;
  out.positions.reserve(strands.positions.size());
  const bool colour = !strands.color.empty();
  for (std::size_t i = 0; i < n; ++i) {
    if (new_points[i].empty()) {
      const auto p = strands.strand_positions(i);
      const auto r = strands.strand_radius(i);
      std::span<const glm::vec3> c;
      if (colour) c = {strands.color.data() + strands.offsets[i], p.size()};
      out.add_strand(p, r, c);
    } else {
      std::vector<glm::vec3> c;
      if (colour) c.assign(new_points[i].size(), strands.color[strands.offsets[i]]);
      out.add_strand(new_points[i], new_radius[i], c);
    }
  }
  strands = std::move(out);
  return stats;
}

}  // namespace coif::growth
