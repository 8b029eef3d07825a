#include "coif/growth/growth_settings.h"

#include <chrono>

namespace coif::growth {

Result<GrowthSettings> growth_settings(const project::Document& doc,
                                       std::optional<int> strand_count) {
  const project::GrowthParams& p = doc.parameters.growth;
  GrowthSettings s;
  switch (p.sampling) {
    case project::Sampling::Uniform: s.follicles.sampling = FollicleSampling::Uniform; break;
    case project::Sampling::Random: s.follicles.sampling = FollicleSampling::Random; break;
    case project::Sampling::Jittered: s.follicles.sampling = FollicleSampling::Jittered; break;
  }
  s.follicles.count = strand_count.value_or(p.strand_count);
  s.follicles.seed = project::growth_seed(doc);
  s.grow.length = p.length;
  s.grow.points_per_strand = p.points_per_strand;
  s.grow.root_radius = p.root_radius;
  s.grow.tip_radius = p.tip_radius;
  s.grow.length_jitter = p.length_jitter;
  s.grow.seed = s.follicles.seed;
  if (!p.length_map.empty()) {
    auto m = load_scalar_map(project::resolve_path(doc, p.length_map),
                             "parameters.growth.length_map");
    if (!m) return m.error();
    s.length_map = std::move(*m);
  }
  if (!p.density_map.empty()) {
    auto m = load_scalar_map(project::resolve_path(doc, p.density_map),
                             "parameters.growth.density_map");
    if (!m) return m.error();
    s.density_map = std::move(*m);
  }
  return s;
}

Result<Strands> grow_hair(const head::HeadModel& head, const volume::Volume& volume,
                          const field::OrientationField& field, const GrowthSettings& settings,
                          GrowthStats* r_stats, Progress& progress) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto dist = ScalpDistribution::build(head, settings.density_map, settings.table_resolution);
  if (!dist) return dist.error();
  GrowthStats local;
  GrowthStats& st = r_stats ? *r_stats : local;
  auto follicles = sample_follicles(head, *dist, settings.follicles, &st.follicles, progress);
  if (!follicles) return follicles.error();
  const auto t1 = clock::now();
  auto strands = grow_strands(head, volume, field, *follicles, settings.length_map,
                              settings.grow, &st.grow, progress);
  st.follicle_seconds = std::chrono::duration<double>(t1 - t0).count();
  st.grow_seconds = std::chrono::duration<double>(clock::now() - t1).count();
  return strands;
}

}  // namespace coif::growth
