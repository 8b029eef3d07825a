#pragma once
// USD BasisCurves as .usda text, for film pipelines (Houdini, Maya, RenderMan read it):
// one prim /hair of type "linear", nonperiodic, with curveVertexCounts, points (cm: the stage
// says metersPerUnit = 0.01, upAxis = "Y"), widths (diameters, interpolation "vertex"),
// primvars:displayColor (vertex) when the strands have colour, and extent. Write only.
#include <filesystem>
#include <string>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/io/options.h"

namespace coif::io {

/// The .usda text. Floats are printed in their shortest form that reads back to the same float.
std::string encode_usda_curves(const Strands& strands);

Status write_usda_curves(const Strands& strands, const std::filesystem::path& path,
                         const ExportOptions& options = {});

}  // namespace coif::io
