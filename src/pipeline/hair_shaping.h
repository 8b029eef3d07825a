#pragma once
// What the pipeline hands the volume and growth stages from part lines and ties (issue #18):
// the part strokes' lifted curves, the ties of the document and of its placed templates as
// world rings, and the routing of the grown strands through them. Kept out of pipeline.cpp so
// the stage functions there stay one call each.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/grow.h"
#include "coif/growth/strands.h"
#include "coif/growth/tie_routing.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/volume/tie_constraint.h"

namespace coif::sketch {
struct Sketch;
}

namespace coif::pipeline {

/// The lifted 3D curves (sampled every ~0.5 cm) of every stroke with role "part".
std::vector<std::vector<glm::dvec3>> part_lines(const project::Document& doc, const sketch::Sketch& sketch);

/// A tie to apply, with where it came from ("ties[0]", "templates[1].tie") for messages.
struct PlacedTie {
  volume::TieRing ring;
  project::Selection region;
  std::string where;
};

/// doc.ties, then the tie of every placed template that has one (region all). Errors name the
/// tie. Template ties need the surfaces library; without it only doc.ties are returned.
Result<std::vector<PlacedTie>> placed_ties(const project::Document& doc);

/// Draws the strands of every tie's region through its ring and on along the field
/// (growth/tie_routing.h), with the strands' places in the ring seeded by `seed`. Regions are
/// judged at the roots; without the styling library every region is "all".
Result<growth::TieRoutingStats> route_ties(Strands& strands, const std::vector<PlacedTie>& ties,
                                           const head::HeadModel& head, const volume::Volume& volume,
                                           const field::OrientationField& field,
                                           const growth::GrowOptions& options, std::uint64_t seed);

}  // namespace coif::pipeline
