#pragma once
// The growth stage's settings from a project document (parameters.growth, seeds), with the
// length and density maps loaded, and the one call that grows a head of hair from them.
#include <optional>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/field/orientation_field.h"
#include "coif/growth/follicles.h"
#include "coif/growth/grow.h"
#include "coif/growth/scalar_map.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/volume/volume.h"

namespace coif::growth {

struct GrowthSettings {
  FollicleOptions follicles;
  GrowOptions grow;
  ScalarMap length_map = constant_map(1.0f);
  ScalarMap density_map = constant_map(1.0f);
  int table_resolution = 256;   ///< ScalpDistribution resolution
};

/// parameters.growth and the growth seed of `doc`, maps loaded relative to doc.base_dir.
/// `strand_count` overrides parameters.growth.strand_count (the CLI's --strands).
Result<GrowthSettings> growth_settings(const project::Document& doc,
                                       std::optional<int> strand_count = std::nullopt);

struct GrowthStats {
  FollicleStats follicles;
  GrowStats grow;
  double follicle_seconds = 0, grow_seconds = 0;
};

/// Samples follicles (building the distribution from the density map) and grows them.
Result<Strands> grow_hair(const head::HeadModel& head, const volume::Volume& volume,
                          const field::OrientationField& field, const GrowthSettings& settings,
                          GrowthStats* r_stats = nullptr, Progress& progress = null_progress());

}  // namespace coif::growth
