#include "hair_shaping.h"

#include <cmath>

#include <fmt/format.h>

#if COIF_PIPELINE_HAS_SURFACES
#include "coif/sketch/sketch.h"
#include "coif/surfaces/templates.h"
#endif
#if COIF_PIPELINE_HAS_STYLING
#include "coif/styling/selection.h"
#endif

namespace coif::pipeline {

std::vector<std::vector<glm::dvec3>> part_lines(const project::Document& doc, const sketch::Sketch& sketch) {
  std::vector<std::vector<glm::dvec3>> out;
#if COIF_PIPELINE_HAS_SURFACES
  for (std::size_t v = 0; v < doc.views.size() && v < sketch.views.size(); ++v)
    for (std::size_t s = 0; s < doc.views[v].strokes.size() && s < sketch.views[v].strokes.size(); ++s) {
      if (doc.views[v].strokes[s].role != project::StrokeRole::Part) continue;
      const auto& curve = sketch.views[v].strokes[s].lifted.curve;
      if (curve.points.size() < 2) continue;
      const double len = sketch::arc_length(curve);
      const auto arc = sketch::sample_by_arc_length(curve, std::max(2, int(std::ceil(len / 0.5)) + 1));
      out.push_back(arc.points);
    }
#else
  (void)doc;
  (void)sketch;
#endif
  return out;
}

Result<std::vector<PlacedTie>> placed_ties(const project::Document& doc) {
  std::vector<PlacedTie> out;
  auto add = [&](const project::Tie& t, std::string where) -> Status {
    auto ring = volume::make_tie_ring(t.center, t.normal, t.radius, where);
    if (!ring) return ring.error();
    out.push_back({*ring, t.region, std::move(where)});
    return {};
  };
  for (std::size_t i = 0; i < doc.ties.size(); ++i) COIF_TRY(add(doc.ties[i], fmt::format("ties[{}]", i)));
#if COIF_PIPELINE_HAS_SURFACES
  if (!doc.templates.empty()) {
    const surfaces::TemplateLibrary library = surfaces::default_template_library(doc.base_dir);
    for (std::size_t i = 0; i < doc.templates.size(); ++i) {
      auto def = library.find(doc.templates[i].name);
      if (!def) continue;  // the surfaces stage reports it
      if (auto tie = surfaces::placed_tie(*def, doc.templates[i]))
        COIF_TRY(add(*tie, fmt::format("templates[{}].tie", i)));
    }
  }
#endif
  return out;
}

Result<growth::TieRoutingStats> route_ties(Strands& strands, const std::vector<PlacedTie>& ties,
                                           const head::HeadModel& head, const volume::Volume& volume,
                                           const field::OrientationField& field,
                                           const growth::GrowOptions& options, std::uint64_t seed) {
  if (ties.empty()) return growth::TieRoutingStats{};
  auto grower = growth::StrandGrower::create(head, volume, field, options);
  if (!grower) return grower.error();
  std::vector<volume::TieRing> rings;
  std::vector<std::vector<std::uint8_t>> members;
  for (const PlacedTie& t : ties) {
    rings.push_back(t.ring);
#if COIF_PIPELINE_HAS_STYLING
    auto m = styling::select(strands, styling::from_project(t.region), &head, t.where + ".region");
    if (!m) return m.error();
    members.push_back(std::move(*m));
#else
    members.emplace_back(strands.strand_count(), std::uint8_t(1));
#endif
  }
  growth::TieRoutingOptions ro;
  ro.seed = seed;
  return growth::route_through_ties(strands, head, *grower, rings, members, ro);
}

}  // namespace coif::pipeline
