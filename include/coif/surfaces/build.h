#pragma once
// The surfaces stage's entry point: every guide surface of a project, sketched (woven through
// its strokes' lifted splines, weave.h) then placed templates (templates.h), in that order:
//   surfaces[i] of the document first, then templates[j].
// The Pipeline calls the first overload with its cached sketch; `coif surfaces` the second.
#include <vector>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/sketch/sketch.h"
#include "coif/surfaces/guide_surface.h"
#include "coif/surfaces/templates.h"
#include "coif/surfaces/weave.h"

namespace coif::surfaces {

struct SurfaceBuildOptions {
  sketch::SketchOptions sketch;  ///< used by the overload that builds the sketch itself
  int max_cross = 32;            ///< WeaveOptions::max_cross
};

/// Sketched surfaces from an already built sketch, then the placed templates. Errors name the
/// document path ("surfaces[1]: ...", "templates[0].params.radii: ...").
Result<std::vector<GuideSurface>> build_guide_surfaces(const project::Document& doc,
                                                       const sketch::Sketch& sketch,
                                                       const TemplateLibrary& library,
                                                       const SurfaceBuildOptions& options = {});

/// Everything from the document: orientation fields of the views that need them, the sketch,
/// the surfaces and templates (library: default_template_library(doc.base_dir)).
Result<std::vector<GuideSurface>> build_guide_surfaces(const project::Document& doc,
                                                       const head::HeadModel& head,
                                                       const SurfaceBuildOptions& options = {},
                                                       Progress& progress = null_progress());

/// One sketched surface of the document (the GUI rebuilds one after an edit).
Result<GuideSurface> build_sketched_surface(const project::Document& doc,
                                            const sketch::Sketch& sketch, std::size_t surface,
                                            const SurfaceBuildOptions& options = {});

}  // namespace coif::surfaces
