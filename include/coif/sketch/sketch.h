#pragma once
// The sketch stage's entry point: every stroke of a project as a 2D spline in its photo and a
// lifted 3D spline, ready for the guide surfaces (surfaces/build.h), the GUI's overlays and
// `coif splines`.
//
//   auto head = load_project_head(doc);                  // the document's head
//   auto fields = compute_view_fields(doc);              // one per view, empty where unused
//   auto sketch = build_sketch(doc, *head, *fields);     // alignment, 2D and 3D splines
#include <vector>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"
#include "coif/project/document.h"
#include "coif/sketch/alignment.h"
#include "coif/sketch/lift.h"
#include "coif/sketch/spline.h"
#include "coif/sketch/stroke_spline.h"
#include "coif/sketch/view_frame.h"

namespace coif::sketch {

struct SketchOptions {
  StrokeSplineOptions spline;
  LiftOptions lift;  ///< its `hair` and `strokes` are set per view from the two below
  /// Per view (indexed like Document::views; missing or empty = none): where the OTHER views'
  /// photos show hair (lift.h rule 3). The pipeline makes them from the photo hull's masks.
  std::vector<HairProbe> hair;
  /// Lift off-head points with no hull evidence where another view's stroke crosses their ray
  /// (lift.h rule 4): build_sketch lifts every view once, then lifts again the strokes with
  /// such points, from the other views' first lift.
  bool cross_views = true;
};

/// The options the project asks for: parameters.sketch.thickness (one thickness for build,
/// `coif splines` and `coif surfaces`).
SketchOptions sketch_options(const project::Document& doc);

struct SketchedStroke {
  StrokeSpline photo;    ///< control points and curve in photo pixels
  Spline2 head_view;     ///< photo.curve mapped to head-view cm by the view's alignment
  LiftedStroke lifted;   ///< world cm
};

struct ViewSketch {
  ViewFrame frame;
  AlignmentFit alignment;                ///< the alignment used (fitted or as given)
  std::vector<SketchedStroke> strokes;   ///< one per View::strokes, same order
};

struct Sketch {
  std::vector<ViewSketch> views;  ///< one per Document::views, same order
};

/// Where, along the ray through head-view `uv` of view `frame`, a stroke of another view of
/// `sketch` crosses it: the crossing whose lifted point lies nearest the ray (within
/// `tolerance_cm` of it across the ray), as a depth along frame.toward; views looking along
/// (or against) the ray say nothing. `skip_view` is the ray's own view.
std::optional<double> stroke_crossing_depth(const Sketch& sketch, std::size_t skip_view,
                                            const ViewFrame& frame, glm::dvec2 uv,
                                            double tolerance_cm = 3.0);

/// The head the document names: the canonical head, or the user's mesh with its scalp.
Result<head::HeadModel> load_project_head(const project::Document& doc);

/// True when some stroke of the view needs the photo's orientation field.
bool view_needs_field(const project::View& view);

/// Loads the photo of a view (resolved against doc.base_dir); errors name the view.
Result<imaging::Image> load_view_photo(const project::Document& doc, std::size_t view);

/// The orientation field of every view that needs one (view_needs_field), with the project's
/// imaging parameters (orientation_params); an empty field for the others.
Result<std::vector<imaging::OrientationField>> compute_view_fields(
    const project::Document& doc, Progress& progress = null_progress());

/// Builds every view's alignment and every stroke's splines. `fields` is indexed by view (an
/// empty field for views that need none; may be shorter than the view list when no later view
/// needs a field). Errors name the view and stroke ("views[1].strokes[0]: ...").
Result<Sketch> build_sketch(const project::Document& doc, const head::HeadModel& head,
                            std::span<const imaging::OrientationField> fields,
                            const SketchOptions& options = {});

/// One view only (the GUI rebuilds a view after a stroke edit in it).
Result<ViewSketch> build_view_sketch(const project::Document& doc, std::size_t view,
                                     const head::HeadModel& head,
                                     const imaging::OrientationField* field,
                                     const SketchOptions& options = {});

}  // namespace coif::sketch
