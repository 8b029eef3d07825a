#pragma once
// What an artist adds by hand to a traced suite project where strokes alone cannot say it
// (issue #18): the ponytail's tie, placed where the photos show the hair gathered,
// and the curly groom's waves as a coherent wave step. Coif does not yet find a tie where
// strokes converge, nor a wave's period from the photos' field, so these are the artist's
// (docs/fidelity.md says which grooms carry them). Everything else in the project is traced.
#include <string_view>

#include "coif/project/document.h"

namespace coif::fidelity {

/// Adds the groom's touches (none for most grooms) to `doc`.
void add_artist_touches(project::Document& doc, std::string_view groom);

}  // namespace coif::fidelity
