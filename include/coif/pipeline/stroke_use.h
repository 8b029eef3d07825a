#pragma once
// Strokes act on the hair only through guide surfaces (a surface is woven through two or more
// strokes, and the volume stage voxelizes the surfaces): a stroke that belongs to no surface
// changes nothing, not even through the photo mask seeds' side. `coif check` and the app warn
// about each such stroke (issue #18 item 5: nothing is ignored without a word).
#include <vector>

#include "coif/project/document.h"
#include "coif/project/validate.h"

namespace coif::pipeline {

/// One warning per stroke of `doc` that no surface references, at its JSON path
/// ("views[1].strokes[3]"), saying so and how to use it.
std::vector<project::Problem> unused_stroke_warnings(const project::Document& doc);

}  // namespace coif::pipeline
