#include "coif/growth/follicles.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/project/document.h"

namespace coif::growth {

RandomStream::RandomStream(std::uint64_t seed, std::uint64_t index)
    : state(project::derive_seed(seed, "follicle", index)) {}

std::uint64_t RandomStream::next() {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

namespace {

// Index j with cdf[j] <= t < cdf[j + 1] (the bin that owns t; empty bins are never chosen),
// and t's fraction within it.
std::pair<int, double> invert_cdf(const double* cdf, int n, double t) {
  const double* it = std::upper_bound(cdf, cdf + n + 1, t);
  int j = int(it - cdf) - 1;
  j = std::clamp(j, 0, n - 1);
  // t at or past the last non-empty bin's end (t rounds to 1): take the last non-empty bin.
  while (j > 0 && cdf[j + 1] <= cdf[j]) --j;
  const double width = cdf[j + 1] - cdf[j];
  const double frac = width > 0 ? std::clamp((t - cdf[j]) / width, 0.0, 1.0) : 0.5;
  return {j, frac};
}

}  // namespace

Result<ScalpDistribution> ScalpDistribution::build(const head::HeadModel& head,
                                                   const ScalarMap& density, int resolution) {
  if (resolution < 16 || resolution > 4096)
    return bad_input(fmt::format("follicle table resolution {} is outside 16..4096", resolution));
  if (density.max_value() <= 0.0f)
    return bad_input(
        "the density map is zero everywhere, so no follicle can be placed: paint some of the "
        "scalp white, or clear parameters.growth.density_map");
  ScalpDistribution d;
  const int n = resolution;
  d.n_ = n;

  // The area element is smooth: evaluate it (a ray cast each) on a coarse grid of cell centres.
  const int c = std::min(n, 96);
  std::vector<double> coarse(std::size_t(c) * c);
  parallel_for(0, std::int64_t(c) * c, [&](std::int64_t k) {
    const int i = int(k % c), j = int(k / c);
    coarse[k] = head.scalp_area_density({(i + 0.5) / c, (j + 0.5) / c});
  });
  auto area_at = [&](double u, double v) {
    const double x = u * c - 0.5, y = std::clamp(v * c - 0.5, 0.0, double(c - 1));
    const double fx = std::floor(x), fy = std::floor(y);
    const double ax = x - fx, ay = y - fy;
    const int x0 = int(((long(fx) % c) + c) % c), x1 = (x0 + 1) % c;
    const int y0 = int(fy), y1 = std::min(y0 + 1, c - 1);
    auto at = [&](int xx, int yy) { return coarse[std::size_t(yy) * c + xx]; };
    return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x1, y0)) +
           ay * ((1 - ax) * at(x0, y1) + ax * at(x1, y1));
  };

  std::vector<double> mass(std::size_t(n) * n);
  std::vector<double> area_row(n, 0.0);
  parallel_for(0, n, [&](std::int64_t j) {
    double row_area = 0;
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 uv((i + 0.5) / n, (j + 0.5) / n);
      const double a = area_at(uv.x, uv.y) / (double(n) * n);
      row_area += a;
      mass[std::size_t(j) * n + i] = a * double(density.sample(uv));
    }
    area_row[j] = row_area;
  });
  d.row_cdf_.assign(n + 1, 0.0);
  d.cell_cdf_.assign(std::size_t(n) * (n + 1), 0.0);
  for (int j = 0; j < n; ++j) {
    double* cdf = &d.cell_cdf_[std::size_t(j) * (n + 1)];
    for (int i = 0; i < n; ++i) cdf[i + 1] = cdf[i] + mass[std::size_t(j) * n + i];
    const double row = cdf[n];
    for (int i = 0; i <= n; ++i) cdf[i] = row > 0 ? cdf[i] / row : double(i) / n;
    d.row_cdf_[j + 1] = d.row_cdf_[j] + row;
    d.area_ += area_row[j];
  }
  d.weighted_ = d.row_cdf_[n];
  if (!(d.weighted_ > 0))
    return bad_input(
        "no scalp area carries density: the density map is black wherever the scalp is; paint "
        "the scalp area white, or clear parameters.growth.density_map");
  for (double& v : d.row_cdf_) v /= d.weighted_;
  d.row_cdf_[n] = 1.0;

  // Mean meridian length (crown to hairline) over 16 azimuths, for the strata's aspect.
  double sum = 0;
  int lines = 0;
  for (int k = 0; k < 16; ++k) {
    const double u = (k + 0.5) / 16;
    double len = 0;
    std::optional<glm::dvec3> prev;
    bool ok = true;
    for (int s = 0; s <= 32; ++s) {
      auto p = head.uv_to_scalp({u, std::min(s / 32.0, 1.0 - 1e-6)});
      if (!p) { ok = false; break; }
      if (prev) len += glm::length(p->point - *prev);
      prev = p->point;
    }
    if (ok) { sum += len; ++lines; }
  }
  d.meridian_ = lines > 0 ? sum / lines : std::sqrt(d.area_);
  return d;
}

glm::dvec2 ScalpDistribution::warp(glm::dvec2 s) const {
  const auto [j, fv] = invert_cdf(row_cdf_.data(), n_, s.y);
  const auto [i, fu] = invert_cdf(&cell_cdf_[std::size_t(j) * (n_ + 1)], n_, s.x);
  return {(i + fu) / n_, (j + fv) / n_};
}

Result<std::vector<Follicle>> sample_follicles(const head::HeadModel& head,
                                               const ScalpDistribution& dist,
                                               const FollicleOptions& options,
                                               FollicleStats* r_stats, Progress& progress) {
  if (!(options.density >= 0) || !std::isfinite(options.density))
    return bad_input(fmt::format("strand density {} must be a number >= 0 (strands per cm^2)",
                                 options.density));
  std::int64_t n = options.count;
  if (options.density > 0) {
    n = std::llround(options.density * dist.weighted_area());
    if (n < 1 || n > project::kMaxStrandCount)
      return bad_input(fmt::format(
          "a density of {} strands per cm^2 over {:.1f} cm^2 of scalp gives {} strands; it must "
          "give 1..{}: change the density",
          options.density, dist.weighted_area(), n, project::kMaxStrandCount));
  } else if (n < 1 || n > project::kMaxStrandCount) {
    return bad_input(fmt::format("strand count {} is outside 1..{}", n, project::kMaxStrandCount));
  }
  ProgressStage stage(progress, "follicles");

  // Equal-area strata: R rows, row j holds cells [start_j, start_j + c_j) and is c_j / N high.
  const double circumference = dist.area() / std::max(dist.meridian_length(), 1e-9);
  const double aspect = dist.meridian_length() / std::max(circumference, 1e-9);
  const std::int64_t rows =
      std::clamp<std::int64_t>(std::llround(std::sqrt(double(n) * aspect)), 1, n);
  auto row_start = [&](std::int64_t j) { return (n * j) / rows; };

  std::vector<std::optional<Follicle>> slots(n);
  std::atomic<std::int64_t> missed{0}, done{0};
  parallel_for_dynamic(0, n, [&](std::int64_t i) {
    if (progress.cancelled()) return;
    // Row of stratum i: the largest j with row_start(j) <= i.
    std::int64_t j = std::min(rows - 1, (i * rows) / n + 1);
    while (row_start(j) > i) --j;
    const std::int64_t start = row_start(j), cells = row_start(j + 1) - start, k = i - start;
    RandomStream rng(options.seed, std::uint64_t(i));
    for (int attempt = 0; attempt < 8; ++attempt) {
      glm::dvec2 s;
      if (options.sampling == FollicleSampling::Random) {
        s.x = rng.uniform();
        s.y = rng.uniform();
      } else {
        const bool jitter = options.sampling == FollicleSampling::Jittered || attempt > 0;
        const double a = jitter ? rng.uniform() : 0.5, b = jitter ? rng.uniform() : 0.5;
        s.x = (double(k) + a) / double(cells);
        s.y = (double(start) + b * double(cells)) / double(n);
      }
      const glm::dvec2 uv = dist.warp(s);
      if (auto hit = head.uv_to_scalp(uv)) {
        slots[i] = Follicle{uv, hit->point, hit->normal};
        break;
      }
      missed.fetch_add(1, std::memory_order_relaxed);
    }
    const std::int64_t d = done.fetch_add(1, std::memory_order_relaxed) + 1;
    if ((d & 4095) == 0) progress.update(double(d) / double(n));
  });
  if (progress.cancelled()) return cancelled();

  std::vector<Follicle> out;
  out.reserve(n);
  for (auto& f : slots)
    if (f) out.push_back(*f);
  if (r_stats) {
    r_stats->requested = n;
    r_stats->placed = std::int64_t(out.size());
    r_stats->missed = missed.load();
    r_stats->area = dist.area();
  }
  if (out.empty())
    return internal_error("no follicle could be placed on the scalp: every ray from the scalp "
                          "centre missed the scalp faces");
  return out;
}

}  // namespace coif::growth
