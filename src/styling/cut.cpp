#include "coif/styling/cut.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/styling/random.h"
#include "coif/styling/strand_ops.h"

namespace coif::styling {

namespace {
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

Status check(const CutParams& p) {
  if (!(p.feather >= 0.0) || !std::isfinite(p.feather))
    return bad_input(fmt::format("cut: feather must be a finite number >= 0 cm (0 cuts exactly), found {}", p.feather));
  switch (p.mode) {
    case CutMode::Length:
      if (!(p.length > 0.0) || !std::isfinite(p.length))
        return bad_input(fmt::format("cut: length must be a finite number > 0 cm, found {}", p.length));
      break;
    case CutMode::Plane:
      if (!finite(p.plane_point) || !finite(p.plane_normal) || !(glm::length(p.plane_normal) > 0.0))
        return bad_input("cut: plane_normal must be a finite non-zero vector and plane_point finite");
      break;
    case CutMode::Sphere:
      if (!finite(p.center) || !(p.radius > 0.0) || !std::isfinite(p.radius))
        return bad_input(fmt::format("cut: radius must be a finite number > 0 cm, found {}", p.radius));
      break;
  }
  return {};
}

double feather_offset(double feather, std::uint64_t seed, std::size_t index) {
  if (!(feather > 0.0)) return 0.0;
  // The median of three independent uniforms is Beta(2, 2): smooth, zero density at 0 and 1.
  const double a = uniform01(seed, index, 0), b = uniform01(seed, index, 1), c = uniform01(seed, index, 2);
  const double median = std::max(std::min(a, b), std::min(std::max(a, b), c));
  return feather * median;
}

namespace {

// Arc length (cm from the root) at which the strand is cut, or nullopt where the cut does not
// reach it.
std::optional<double> cut_at(std::span<const glm::vec3> pts, std::span<const double> s,
                             const CutParams& p) {
  const std::size_t n = pts.size();
  switch (p.mode) {
    case CutMode::Length:
      if (p.length >= s[n - 1]) return std::nullopt;
      return p.length;
    case CutMode::Plane: {
      const glm::dvec3 nrm = glm::normalize(p.plane_normal);
      auto side = [&](std::size_t k) { return glm::dot(glm::dvec3(pts[k]) - p.plane_point, nrm); };
      double d0 = side(0);
      std::size_t k0 = 0;
      // A root lying on the plane: the side is the one of the first point off it.
      while (d0 == 0.0 && k0 + 1 < n) d0 = side(++k0);
      if (d0 == 0.0) return std::nullopt;
      double prev = d0;
      for (std::size_t k = k0 + 1; k < n; ++k) {
        const double d = side(k);
        if ((d0 > 0.0) ? d <= 0.0 : d >= 0.0) {
          const double f = prev / (prev - d);
          return s[k - 1] + f * (s[k] - s[k - 1]);
        }
        prev = d;
      }
      return std::nullopt;
    }
    case CutMode::Sphere: {
      const double r2 = p.radius * p.radius;
      const glm::dvec3 a0 = glm::dvec3(pts[0]) - p.center;
      if (glm::dot(a0, a0) <= r2) return std::nullopt;  // root inside: left alone (header)
      for (std::size_t k = 0; k + 1 < n; ++k) {
        // First t in [0, 1] with |a + t d| = r on the segment, a outside the ball.
        const glm::dvec3 a = glm::dvec3(pts[k]) - p.center;
        const glm::dvec3 d = glm::dvec3(pts[k + 1]) - glm::dvec3(pts[k]);
        const double A = glm::dot(d, d);
        if (A == 0.0) continue;
        const double B = glm::dot(a, d);
        const double C = glm::dot(a, a) - r2;
        const double disc = B * B - A * C;
        if (disc < 0.0) continue;
        const double t = (-B - std::sqrt(disc)) / A;
        if (t >= 0.0 && t <= 1.0) return s[k] + t * (s[k + 1] - s[k]);
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

Status cut(Strands& strands, const Mask& mask, const CutParams& params) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "cut"));
  const std::size_t n = strands.strand_count();
  std::vector<StrandPatch> patches(n);
  parallel_for_dynamic(0, std::int64_t(n), [&](std::int64_t i) {
    if (!mask[std::size_t(i)]) return;
    const auto pts = strands.strand_positions(std::size_t(i));
    std::vector<double> s;
    arc_lengths(pts, s);
    std::optional<double> at;
    if (params.feather > 0.0 && params.mode == CutMode::Length) {
      // Each strand has its own length (header): the unfeathered length need not be reached.
      const double mine = params.length - std::min(feather_offset(params.feather, params.seed, std::size_t(i)),
                                                   0.5 * params.length);
      if (mine < s.back()) at = mine;
    } else {
      at = cut_at(pts, s, params);
      if (at && params.feather > 0.0)
        *at -= std::min(feather_offset(params.feather, params.seed, std::size_t(i)), 0.5 * *at);
    }
    if (!at) return;
    // Keep points strictly before the cut (the root always), then the cut point as the tip.
    // A cut at the root itself (a plane through it) keeps a tiny first segment: the strand
    // must keep two points and its root.
    const double c = std::max(*at, std::min(1e-4, 0.5 * s.back()));
    StrandPatch& patch = patches[std::size_t(i)];
    std::vector<double> t;
    patch.positions.push_back(pts[0]);
    t.push_back(0.0);
    for (std::size_t k = 1; k < pts.size() && s[k] < c; ++k) {
      patch.positions.push_back(pts[k]);
      t.push_back(s[k] / c);
    }
    patch.positions.push_back(glm::vec3(value_at(pts, s, c)));
    t.push_back(1.0);
    // Radius profile over the new length: t is normalised by the new length, so retaper maps the
    // old profile onto the shorter strand (root radius at the root, old tip radius at the cut).
    retaper(strands, std::size_t(i), t, patch);
  });
  strands = assemble(strands, patches);
  return {};
}

}  // namespace coif::styling
