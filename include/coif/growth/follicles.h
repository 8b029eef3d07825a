#pragma once
// Follicles: where strands are rooted on the scalp (paper Sec. 5, "uniform, random, jittered").
//
// Sampling is by AREA, not by uv: the scalp's spherical uv parameterisation (head/scalp_uv.h)
// squeezes the crown into the v = 0 row, so equal uv cells hold very different areas of skin.
// ScalpDistribution tabulates the target density over uv,
//   g(u, v) = dA/(du dv)(u, v) * density_map(u, v)      (cm^2 per unit uv, times 0..1),
// on a table of cells, and warps the unit square onto uv so that equal areas of the unit
// square ("primary samples") land on equal masses of g (marginal CDF over v rows, conditional
// CDF over u within a row, piecewise constant per cell, as pbrt's PiecewiseConstant2D). The
// three sampling modes only choose the primary samples:
//   Uniform   N equal-area strata of the unit square, one sample at each stratum's centre
//   Jittered  the same strata, one uniformly random sample in each (stratified: no clumps,
//             no visible grid)
//   Random    N independent uniform samples (clumps and gaps, the paper's baseline)
// The strata are rows of cells in the primary square; row j holds c_j cells and is c_j / N
// high, so every stratum has area exactly 1/N whatever N is. The number of rows follows the
// scalp's shape (meridian length against circumference) so strata are roughly square on the
// skin.
//
// A density map value is the local fraction of the full density: with a density (strands per
// cm^2) the count is round(density * integral of map dA); with a strand count, exactly that
// many follicles are spread in proportion to the map.
//
// Deterministic: follicle i draws from its own random stream derive(seed, i), so the result is
// bit-identical for one seed whatever the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/growth/scalar_map.h"
#include "coif/head/head_model.h"

namespace coif::growth {

enum class FollicleSampling : std::uint8_t { Uniform, Random, Jittered };

struct Follicle {
  glm::dvec2 uv{0.0};       ///< scalp uv in [0,1]^2
  glm::dvec3 point{0.0};    ///< on the scalp surface, cm
  glm::dvec3 normal{0.0};   ///< unit outward scalp normal there
};

/// The target density over scalp uv and its sampling warp.
class ScalpDistribution {
 public:
  /// Tabulates g on `resolution` x `resolution` uv cells: the area element is evaluated (one
  /// ray cast each) on a coarser grid of at most 96 x 96 cell centres and interpolated, since it
  /// is smooth; the map is sampled at every table cell. Resolution 16..4096.
  static Result<ScalpDistribution> build(const head::HeadModel& head, const ScalarMap& density,
                                         int resolution = 256);

  int resolution() const { return n_; }
  /// Integral of dA over uv (cm^2): the scalp's area as the table sees it.
  double area() const { return area_; }
  /// Integral of density_map dA (cm^2): the area at full density.
  double weighted_area() const { return weighted_; }
  /// Mean meridian length, crown to hairline (cm), from which strata shapes are chosen.
  double meridian_length() const { return meridian_; }
  /// Maps a primary sample s in [0,1)^2 to uv; s.y picks the v row, s.x the u position.
  /// Measure preserving: uniform s gives uv distributed with density g.
  glm::dvec2 warp(glm::dvec2 s) const;

 private:
  int n_ = 0;
  double area_ = 0, weighted_ = 0, meridian_ = 0;
  std::vector<double> row_cdf_;    ///< n_ + 1 entries, 0 .. 1, over v rows
  std::vector<double> cell_cdf_;   ///< n_ rows of n_ + 1 entries, 0 .. 1, over u within a row
};

struct FollicleOptions {
  FollicleSampling sampling = FollicleSampling::Jittered;
  int count = 20000;        ///< number of follicles when density <= 0; 1..2'000'000
  double density = 0.0;     ///< strands per cm^2 where the density map is 1; > 0 overrides count
  std::uint64_t seed = 1;
};

struct FollicleStats {
  std::int64_t requested = 0;  ///< count, or the count the density asked for
  std::int64_t placed = 0;
  std::int64_t missed = 0;     ///< samples whose ray from the centre missed the scalp (retried
                               ///< up to 8 times in their stratum, then dropped)
  double area = 0;             ///< the distribution's area(), cm^2
};

/// Samples follicles on the scalp with density proportional to g (see above). BadInput for a
/// count outside 1..2'000'000 (or a density giving one), a negative density, and a map that is
/// zero everywhere.
Result<std::vector<Follicle>> sample_follicles(const head::HeadModel& head,
                                               const ScalpDistribution& distribution,
                                               const FollicleOptions& options,
                                               FollicleStats* r_stats = nullptr,
                                               Progress& progress = null_progress());

/// Splitmix64-based random stream for follicle and strand i (stable across builds, so seeds in
/// project files keep their meaning).
struct RandomStream {
  std::uint64_t state;
  RandomStream(std::uint64_t seed, std::uint64_t index);
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
};

}  // namespace coif::growth
