#pragma once
// What the fidelity suite gives each groom's project besides its photos (issue #13 item 5):
// the artist's traced strokes (fidelity/trace.h), no strokes at all (the photos, scalp and body
// alone guide the field), or strokes suggested from the photos (sketch/suggest_view.h, k per
// view). Three rows per groom in docs/fidelity.md.
#include <string_view>
#include <vector>

#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"

namespace coif::fidelity {

enum class StrokeMode { Traced, PhotosOnly, Suggested };

/// "traced", "photos", "suggested".
std::string_view to_string(StrokeMode mode);
/// The row label: "traced strokes", "photos only", "suggested strokes".
std::string_view describe(StrokeMode mode);
/// "traced", "photos", "suggested" or "all" (every mode, in that order); BadInput naming the
/// accepted words otherwise.
Result<std::vector<StrokeMode>> parse_stroke_modes(std::string_view text);

/// Turns a traced project (views aligned, strokes and surfaces) into the mode's: PhotosOnly
/// drops every stroke and surface; Suggested drops them and adds `count` suggested strokes in
/// the whole project (shared over the views, the first views taking the remainder: 20 over
/// three views are 7, 7 and 6) with their surfaces, from the hull's masks as the pipeline computes them
/// (doc.base_dir must hold the photos). Traced leaves it as it is.
Status apply_stroke_mode(project::Document& doc, StrokeMode mode, const head::HeadModel& head,
                         int count);

/// An artist deleting a suggestion the surfaces stage refused: guide surface `surface` and its
/// strokes removed (through the project's own edits, so other references stay right).
Status remove_surface_and_strokes(project::Document& doc, int surface);

}  // namespace coif::fidelity
