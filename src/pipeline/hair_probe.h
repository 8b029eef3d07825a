#pragma once
// The photo hull as the sketch stage reads it (sketch/lift.h rule 3): per view, whether a world
// point lies where the OTHER views' hair masks show hair. The volume stage carves with the same
// masks (PhotoMasks), so strokes are lifted onto the hull the hair will grow in.
#include <cstddef>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/pipeline/photo_masks.h"
#include "coif/project/document.h"

namespace coif::pipeline {

/// One probe per document view; an empty function where no other usable view constrains
/// depth along that view's rays (views looking along or against it see the ray as one point).
/// A point is hair when at least one such view sees it inside its photo and every view that
/// does sees hair within `margin_cm` of it. The probes hold copies of the views' maps.
std::vector<std::function<bool(const glm::dvec3&)>> hair_probes(const project::Document& doc,
                                                                const PhotoMasks& masks,
                                                                double margin_cm = 0.25);

}  // namespace coif::pipeline
