#pragma once
// Edits of a project document as plain values: the GUI builds one, History::apply validates and
// applies it (history.h), dirty_stages tells the Pipeline what it invalidates (dirty.h).
// Indices are 0-based like the file's JSON paths; labels for people count from 1.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "coif/core/result.h"
#include "coif/project/document.h"

namespace coif::project {

/// Appends a view (photo, side, alignment, strokes).
struct AddView { View view; };
/// Removes a view; surfaces that use one of its strokes lose that reference (a surface left with
/// fewer than two strokes is removed), depth overrides set in it are dropped, and later view
/// indices shift down.
struct RemoveView { int view = 0; };
struct SetViewPhoto { int view = 0; std::string photo; };
struct SetViewSide { int view = 0; ViewSide side = ViewSide::Front; double yaw = 0.0; };
struct SetAlignment { int view = 0; Alignment alignment; };
/// Sets a view's hair mask (its source and the brush edits replayed over it). The mask only
/// carves the volume, so it dirties the volume stage, not imaging: the app's add/remove brush
/// sends the whole edit list after each stroke.
struct SetViewMask { int view = 0; HairMask mask; };
/// Sets a view's photo weight (View::photo_weight, limits::kPhotoWeight): it only weights the
/// photo's targets in the field solve, so it dirties the field stage. A slider's drag merges
/// into one step (the app seals on release).
struct SetViewPhotoWeight { int view = 0; double weight = kDefaultPhotoWeight; };

/// Inserts a stroke at `index` (-1 = append); surface references to later strokes shift up.
struct AddStroke { int view = 0; Stroke stroke; int index = -1; };
/// Removes a stroke; surfaces referring to it lose the reference (and are removed when fewer
/// than two strokes remain), later stroke indices shift down.
struct RemoveStroke { int view = 0; int stroke = 0; };
/// Appends strokes to a view and guide surfaces through them, as one step (suggested strokes,
/// sketch/suggest_view.h): the surfaces' references are to the document after the append.
struct AddStrokes { int view = 0; std::vector<Stroke> strokes; std::vector<Surface> surfaces; };

/// What a SetStrokePoints did, for the label, for merging and to keep depth overrides attached
/// to the right control points.
enum class PointEdit {
  Replace,  ///< new polyline; overrides of points past the new end are dropped
  Move,     ///< point `point` moved (same count); consecutive moves of one point merge
  Insert,   ///< a point inserted at `point` (count + 1); later overrides shift up
  Delete,   ///< point `point` deleted (count - 1); its override dropped, later ones shift down
};
/// Sets all control points of a stroke (photo pixels).
struct SetStrokePoints {
  int view = 0;
  int stroke = 0;
  std::vector<glm::dvec2> points;
  PointEdit edit = PointEdit::Replace;
  int point = -1;  ///< the point moved / inserted / deleted (ignored for Replace)
};
struct SetStrokeKind { int view = 0; int stroke = 0; SplineKind kind = SplineKind::Hermite; };
struct SetStrokeSnap { int view = 0; int stroke = 0; bool snap = true; };
/// Sets (depth given) or clears (no depth) the depth override of one control point, as dragged
/// in view `set_in_view`.
struct SetPointDepth {
  int view = 0;
  int stroke = 0;
  int point = 0;
  int set_in_view = 0;
  std::optional<double> depth;  ///< cm along the stroke's view depth axis; nullopt clears
};

struct AddSurface { Surface surface; };
struct RemoveSurface { int surface = 0; };
struct SetSurface { int surface = 0; Surface value; };

struct AddTemplate { Template value; };
struct SetTemplateTransform { int template_index = 0; TemplateTransform transform; };
struct SetTemplateParams { int template_index = 0; Params params; };
struct RemoveTemplate { int template_index = 0; };

struct SetHead { Head head; };
struct SetVolumeSettings { double cell_size = 1.0; Bounds bounds; };
struct AddVolumeEdit { VolumeEdit edit; };
/// Turns the visual hull on or off and sets its margin.
struct SetHull { Hull hull; };

/// Inserts a styling step at `index` (-1 = append).
struct AddStylingStep { StylingStep step; int index = -1; };
struct RemoveStylingStep { int step = 0; };
struct SetStylingStep { int step = 0; StylingStep value; };
/// Moves step `from` so that it ends up at index `to`.
struct MoveStylingStep { int from = 0; int to = 0; };

/// The parameters of one stage.
using StageParams = std::variant<ImagingParams, FieldParams, GrowthParams, RenderParams>;
struct SetParameters { StageParams params; };
/// Sets one described parameter (param_schema.h) by its JSON path, e.g.
/// {"parameters.growth.length", 30.0} or {"volume.hull.margin", 1.5}: the panel's generic field
/// widgets send it; it dirties the stage its group names.
struct SetParameter { std::string path; ParamValue value; };
struct SetSeeds { Seeds seeds; };
struct SetName { std::string name; };
/// Replaces the hair ties (Document::ties): the tie tool's move and scale drags merge into one
/// step (the app seals on release); adding and removing one is the list with or without it.
struct SetTies { std::vector<Tie> ties; };

using Command = std::variant<AddView, RemoveView, SetViewPhoto, SetViewSide, SetAlignment,
                             SetViewMask, AddStroke, RemoveStroke, SetStrokePoints, SetStrokeKind,
                             SetStrokeSnap, SetPointDepth, AddSurface, RemoveSurface, SetSurface,
                             AddTemplate, SetTemplateTransform, SetTemplateParams, RemoveTemplate,
                             SetHead, SetVolumeSettings, AddVolumeEdit, SetHull, AddStylingStep,
                             RemoveStylingStep, SetStylingStep, MoveStylingStep, SetParameters,
                             SetSeeds, SetName, SetViewPhotoWeight, AddStrokes, SetTies,
                             SetParameter>;

/// Label for the Edit menu, e.g. "Move point 3 of stroke 2 (front view)"; `doc` is the document
/// the command applies to (for view names), indices out of range are shown as given.
std::string describe(const Command& command, const Document& doc);

/// Commands with the same non-empty key, applied one after another, coalesce into one undo step
/// (dragging a control point, an alignment handle, a parameter slider). Only commands that set
/// an absolute value have a key.
std::string merge_key(const Command& command);

/// Applies a command to the document without history: validates indices and the resulting
/// document (validate.h); on error the document is unchanged.
Status apply_command(Document& doc, const Command& command);

}  // namespace coif::project
