#pragma once
// Suggested strokes for a view of a project (sketch/suggest_strokes.h on the view's own data),
// and how they join the document: `coif suggest` and the app's Sketch panel both use it.
//
//   the field   the photo's orientation field with the project's imaging parameters (or the
//               caller's, when it already has one: the app's snapshot);
//   the mask    the hair mask the volume stage's hull uses (pipeline::PhotoMasks, after the
//               brush edits), or, where there is none (the view is not aligned, its mask is
//               unusable), the photo's texture-and-confidence region (imaging/hair_mask.h);
//   down        world -y through the view's alignment;
//   the scalp   the head's scalp centre projected through the view's frame and alignment;
//   the gap     1.5 cm between a stroke and its partner, in pixels by the alignment's scale
//               when the view is aligned (else suggest_strokes' own default);
//   the weave   with a head, the strokes are lifted as the sketch stage lifts them (without the
//               hull's hair probes) and a group whose neighbours would cross in 3D (the
//               surfaces stage's own test) is dropped; more are asked for, up to 3 times.
#include <optional>
#include <string>

#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/imaging/hair_mask.h"
#include "coif/imaging/orientation_field.h"
#include "coif/project/commands.h"
#include "coif/project/document.h"
#include "coif/sketch/suggest_strokes.h"

namespace coif::sketch {

struct ViewSuggestion {
  std::size_t view = 0;
  SuggestResult result;
  std::string mask_source;  ///< "the hull's hair mask" or "the photo's texture region"
  /// Groups dropped because their strokes would cross once lifted (with a head only).
  int dropped_groups = 0;
};

/// The suggestions for view `view`. `head` (may be null: gravity alone orients the strokes),
/// `mask` and `field` (may be null: see above) are the caller's. Errors name the view
/// ("views[1] (left.png): ...").
Result<ViewSuggestion> suggest_view_strokes(const project::Document& doc, std::size_t view,
                                            const head::HeadModel* head,
                                            const imaging::HairMask* mask,
                                            const imaging::OrientationField* field,
                                            SuggestOptions options = {});

/// The one command that adds them: the strokes appended to the view, one guide surface per
/// group of two or more strokes (24 samples, as the fidelity suite's traced surfaces).
project::AddStrokes suggestion_command(const project::Document& doc,
                                       const ViewSuggestion& suggestion);

}  // namespace coif::sketch
