#include "coif/styling/wave.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/styling/random.h"
#include "coif/styling/strand_ops.h"

namespace coif::styling {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
bool finite_ge(double v, double lo) { return std::isfinite(v) && v >= lo; }
}  // namespace

Status check(const WaveParams& p) {
  auto need = [](bool ok, std::string_view name, std::string_view what, double v) -> Status {
    if (ok) return {};
    return bad_input(fmt::format("wave: {} must be {}, found {}", name, what, v));
  };
  COIF_TRY(need(std::isfinite(p.period) && p.period > 0.0, "period", "a finite number > 0 cm", p.period));
  COIF_TRY(need(finite_ge(p.amplitude, 0.0) && p.amplitude <= p.period, "amplitude",
                fmt::format("a number in [0, period = {}] cm", p.period), p.amplitude));
  COIF_TRY(need(finite_ge(p.spread, 0.0) && p.spread <= 1.0, "spread", "in [0, 1] waves", p.spread));
  for (int k = 0; k < 3; ++k)
    COIF_TRY(need(std::isfinite(p.band_axis[k]), "band_axis", "three finite numbers", p.band_axis[k]));
  COIF_TRY(need(finite_ge(p.root_blend, 0.0), "root_blend", "a finite number >= 0 cm", p.root_blend));
  COIF_TRY(need(p.samples_per_period >= 4 && p.samples_per_period <= 1000, "samples_per_period",
                "an integer in [4, 1000]", p.samples_per_period));
  COIF_TRY(need(p.max_points >= 2 && p.max_points <= 100000, "max_points", "an integer in [2, 100000]", p.max_points));
  return {};
}

double wave_phase(const WaveParams& p, const glm::dvec3& root, std::size_t strand) {
  const double len = glm::length(p.band_axis);
  const double along = len > 0.0 ? glm::dot(root, p.band_axis / len) : 0.0;
  // Stream 0x57415645 ("WAVE") so the draw differs from other tools with the same step seed.
  const double u = uniform01(p.seed, 0x57415645ull, strand);
  return -kTwoPi * along / p.period + kTwoPi * p.spread * (u - 0.5);
}

Status wave(Strands& strands, const Mask& mask, const WaveParams& params) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "wave"));
  const std::size_t n = strands.strand_count();
  glm::dvec3 centre(0.0);
  std::size_t selected = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (mask[i]) {
      centre += glm::dvec3(strands.strand_positions(i)[0]);
      ++selected;
    }
  if (selected == 0 || params.amplitude == 0.0) return {};
  centre /= double(selected);

  std::vector<StrandPatch> patches(n);
  parallel_for_dynamic(0, std::int64_t(n), [&](std::int64_t si) {
    const std::size_t i = std::size_t(si);
    if (!mask[i]) return;
    const auto pts = strands.strand_positions(i);
    std::vector<double> s;
    arc_lengths(pts, s);
    const double L = s.back();
    if (!(L > 0.0)) return;
    const double wanted = std::ceil(L / params.period * params.samples_per_period) + 1.0;
    const std::size_t N = std::max<std::size_t>(pts.size(), std::size_t(std::min<double>(params.max_points, wanted)));
    // A denser curve than the result, so cutting it at length L and resampling loses little
    // to chords.
    const std::size_t M = 4 * N;
    std::vector<glm::dvec3> C(M);
    for (std::size_t k = 0; k < M; ++k) C[k] = value_at(pts, s, L * double(k) / double(M - 1));
    const double theta = wave_phase(params, glm::dvec3(pts[0]), i);
    std::vector<glm::vec3> wavy(M);
    glm::dvec3 side_prev(0.0);
    for (std::size_t k = 0; k < M; ++k) {
      const glm::dvec3 d = C[std::min(k + 1, M - 1)] - C[k > 0 ? k - 1 : 0];
      const double dl = glm::length(d);
      const glm::dvec3 T = dl > 1e-12 ? d / dl : glm::dvec3(0.0, -1.0, 0.0);
      glm::dvec3 out = C[k] - centre;
      const double ol = glm::length(out);
      out = ol > 1e-9 ? out / ol : glm::dvec3(0.0, 0.0, 1.0);
      glm::dvec3 side = glm::cross(T, out);
      const double sl = glm::length(side);
      // Near-parallel T and out give an unstable side: keep the last one (made normal to T).
      if (sl > 0.2) side /= sl;
      else if (glm::length(side_prev) > 0.0) side = glm::normalize(side_prev - glm::dot(side_prev, T) * T);
      else side = glm::normalize(glm::cross(T, std::abs(T.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
      side_prev = side;
      const double x = L * double(k) / double(M - 1);
      double ramp = 1.0;
      if (params.root_blend > 0.0 && x < params.root_blend) {
        const double u = x / params.root_blend;
        ramp = u * u * (3.0 - 2.0 * u);
      }
      const double phi = kTwoPi * x / params.period + theta;
      wavy[k] = glm::vec3(C[k] + ramp * params.amplitude * std::sin(phi) * side);
    }
    wavy[0] = pts[0];
    if (params.preserve_length) {
      std::vector<double> ws;
      arc_lengths(wavy, ws);
      if (ws.back() > L) {
        const SegmentPos at = locate(ws, L);
        const glm::vec3 end(value_at(std::span<const glm::vec3>(wavy), ws, L));
        wavy.resize(at.k + 2);
        wavy[at.k + 1] = end;
      }
    }
    StrandPatch& patch = patches[i];
    resample_polyline(wavy, int(N), patch.positions);
    patch.positions[0] = pts[0];
    std::vector<double> t(N);
    for (std::size_t k = 0; k < N; ++k) t[k] = double(k) / double(N - 1);
    retaper(strands, i, t, patch);
  });
  strands = assemble(strands, patches);
  return {};
}

}  // namespace coif::styling
