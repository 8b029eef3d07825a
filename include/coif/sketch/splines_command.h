#pragma once
// `coif splines PROJECT --view front --out FILE.png`: draws one view's photo, its orientation
// field and its strokes' splines (overlay.h) so the snapping can be checked by eye. The CLI file
// only maps options onto this.
#include <filesystem>
#include <string>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/project/document.h"
#include "coif/sketch/overlay.h"
#include "coif/sketch/sketch.h"

namespace coif::sketch {

struct SplinesCommandArgs {
  std::filesystem::path project;
  std::string view = "front";   ///< a side name (the first view of that side) or a view index
  std::filesystem::path out;    ///< PNG (or any format imaging::write_image takes)
  SketchOptions sketch;
  OverlayOptions overlay;
};

struct SplinesSummary {
  std::size_t view = 0;
  std::size_t strokes = 0;
  double max_snap_px = 0;       ///< largest distance a control point moved by snapping
};

/// The index of the view named by `name`: a decimal index, or a side ("front", "back", "left",
/// "right", "other") naming the first view of that side. BadInput listing the views otherwise.
Result<std::size_t> find_view(const project::Document& doc, std::string_view name);

Result<SplinesSummary> run_splines_command(const SplinesCommandArgs& args,
                                           Progress& progress = null_progress());

}  // namespace coif::sketch
