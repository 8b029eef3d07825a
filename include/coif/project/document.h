#pragma once
// The project document: everything an artist authors, as plain structs that mirror the `*.coif`
// JSON file one to one (every struct below is one JSON object; the JSON key of each field is
// given in its comment). Reading, writing and checking live in project_io.h / validate.h; edits
// with undo in history.h. This header deliberately includes no JSON library: keys this build
// does not know are kept as raw JSON text in `Extras` so they survive a load/save round trip.
//
// Units: centimetres for world and head-view coordinates, pixels for photo coordinates, degrees
// for angles. World axes: +y up, +z out of the face, +x to the subject's left.
//
// Head-view coordinates (u, v), cm: the orthographic view of the head from one side.
//   v = world y for every side;
//   u = world x (front: camera at +z looking down -z), -x (back), -z (left: camera at +x, on
//   the subject's left), +z (right: camera at -x); `other`: the front view turned by `yaw`
//   degrees about +y (yaw 90 = the left view).
//   depth d = distance towards that view's camera (front: world z).
//
// File format 1.0 (the current one), with defaults; keys marked (req) are required:
//   {
//     "format": "coif-project",                       (req)
//     "version": "1.0",                               (req) "MAJOR.MINOR" string
//     "name": "",
//     "head": {"kind": "canonical"} | {"kind": "mesh", "mesh": "head.obj",
//              "scalp": {"vertices": [i, ...]} | {"uv_range": [u0, v0, u1, v1]}},
//     "views": [ {"photo": "front.png" (req), "side": "front" (req), "yaw": 0,
//                 "alignment": {"scale": 1, "rotation": 0, "translation": [0, 0],
//                               "landmarks": [{"photo": [x, y], "head": [u, v]}, ...]},
//                 "strokes": [ {"points": [[x, y], ...] (req), "kind": "hermite",
//                               "snap": true, "role": "guide" | "part",
//                               "depths": [{"point": i, "view": j, "depth": d}, ...]} ],
//                 "mask": {"source": "auto", "edits": [{"mode": "add", "radius": 10,
//                                                       "points": [[x, y], ...] (req)}]}} ],
//     "surfaces": [ {"strokes": [{"view": i, "stroke": j}, ...] (req), "samples": 16} ],
//     "templates": [ {"name": "bun" (req), "transform": {"translate": [0,0,0],
//                     "rotate": [0,0,0], "scale": [1,1,1]}, "params": {}} ],
//     "volume": {"cell_size": 1.0, "bounds": {"mode": "auto", "margin": 2.0} |
//                {"mode": "explicit", "min": [x,y,z], "max": [x,y,z]},
//                "hull": {"enabled": true, "margin": 0.7}, "edits": [...]},
//     "parameters": {"imaging": {...}, "field": {...}, "growth": {...}, "render": {...}},
//     "seeds": {"project": 1, "growth": n (optional)},
//     "styling": [ {"tool": "cut" (req), "params": {}, "seed": n (optional),
//                   "selection": {"kind": "all"}} ]  (every selection kind: see Selection),
//     "ties": [ {"center": [x, y, z] (req), "normal": [x, y, z], "radius": 1.5,
//                "region": {"kind": "all"}} ]
//   }
// Every object may carry keys this build does not know; they are kept (see Extras).
//
// Format 0.9 (read and migrated, never written) differs from 1.0 only in these names:
//   "photos" for "views"; in a photo "file" for "photo" and "align" for "alignment", with
//   "rotation" in radians instead of degrees; in a stroke "ctrl" for "points"; a top-level
//   "seed" for "seeds": {"project": ...}; a top-level "cell_size" for "volume": {"cell_size": ...}.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace coif::project {

/// The format this build writes; it reads 0.9 (migrated) and every 1.x (newer minors with a
/// warning, their unknown keys kept).
inline constexpr int kFormatMajor = 1;
inline constexpr int kFormatMinor = 0;
inline constexpr std::string_view kFormatName = "coif-project";
inline constexpr std::string_view kFileExtension = ".coif";

/// Keys of one JSON object that this build does not know: key -> the value as compact JSON
/// text. Written back after the known keys, in key order, so they survive a round trip.
using Extras = std::map<std::string, std::string>;

/// A free-form tool or template parameter: a JSON number, boolean, string or array of numbers.
using ParamValue = std::variant<bool, double, std::string, std::vector<double>>;
/// JSON object of parameters, key -> value. Nested objects are not allowed (keeps the GUI's
/// parameter editor and the tools simple).
using Params = std::map<std::string, ParamValue>;

// ---------------------------------------------------------------------------------------------
// Reference views

/// Which side of the head a photo shows ("front", "back", "left", "right", "other").
enum class ViewSide { Front, Back, Left, Right, Other };

/// One correspondence used to fit (or check) an alignment.
struct Landmark {
  glm::dvec2 photo{0.0};  ///< "photo": [x, y] pixels, origin top-left, y down
  glm::dvec2 head{0.0};   ///< "head": [u, v] head-view cm
  Extras extras;
  bool operator==(const Landmark&) const = default;
};

/// The 2D similarity that aligns a photo to the head's orthographic view of its side:
///   [u, v] = scale * R(rotation) * [x, -y] + translation
/// for a photo pixel (x, y) (origin top-left, y down: the y flip is part of the convention, so a
/// plain photo needs rotation 0) giving head-view (u, v) cm. R turns counter-clockwise.
struct Alignment {
  double scale = 1.0;                 ///< "scale": cm per photo pixel, > 0
  double rotation = 0.0;              ///< "rotation": degrees, [-360, 360]
  glm::dvec2 translation{0.0};        ///< "translation": [u, v] cm
  std::vector<Landmark> landmarks;    ///< "landmarks": none, or 2-4 pairs
  Extras extras;
  bool operator==(const Alignment&) const = default;
};

/// Photo pixel -> head-view cm by the alignment above.
glm::dvec2 photo_to_head(const Alignment& a, glm::dvec2 photo_px);
/// Head-view cm -> photo pixel (the inverse of photo_to_head).
glm::dvec2 head_to_photo(const Alignment& a, glm::dvec2 head_cm);

enum class SplineKind {
  Hermite,     ///< "hermite": tangents from the photo's orientation field (snapping strokes)
  CatmullRom,  ///< "catmull-rom": tangents from neighbouring control points
};

/// A control point's depth chosen by the user in another view (the stroke is drawn in one view,
/// which fixes (u, v); the depth along that view's axis is normally found by casting onto the
/// head, and this overrides it).
struct DepthOverride {
  int point = 0;       ///< "point": control point index in the stroke
  /// "view": index of the view it was set in (not the stroke's own view), or -1 (not said, the
  /// default). Only a record for the app (where the artist dragged it): the depth is along the
  /// stroke's own view's axis, so the lift does not depend on it and files may leave it out.
  int view = -1;
  double depth = 0.0;  ///< "depth": cm along the stroke's own view's depth axis, |d| <= 1000
  Extras extras;
  bool operator==(const DepthOverride&) const = default;
};

/// What a stroke says about the hair (issue #18). A guide stroke acts only through the guide
/// surfaces that name it; a part line is drawn on the scalp and makes the hair fall away from it
/// on either side (volume/part_line.h), and belongs to no surface.
enum class StrokeRole {
  Guide,  ///< "guide": the hair's flow, woven into guide surfaces
  Part,   ///< "part": a part line on the scalp
};

struct Stroke {
  std::vector<glm::dvec2> points;      ///< "points": #P >= 2 control points, photo pixels [x, y]
  SplineKind kind = SplineKind::Hermite;  ///< "kind"
  StrokeRole role = StrokeRole::Guide;    ///< "role": written only when not "guide"
  bool snap = true;                    ///< "snap": snap the curve to the hair flow in the photo
  std::vector<DepthOverride> depths;   ///< "depths": at most one per point, sorted by point
  Extras extras;
  bool operator==(const Stroke&) const = default;
};

/// Where a view's hair mask (the photo's hair region, which carves the volume) comes from.
enum class MaskSource {
  Auto,     ///< "auto": the photo's alpha channel when it has a non-trivial one, else "segment"
  Alpha,    ///< "alpha": the alpha channel (alpha >= 0.5 is hair); a warning if there is none
  Segment,  ///< "segment": grabCut seeded by strokes, orientation confidence and the head
  None,     ///< "none": no mask; the view carves nothing
};
enum class MaskEditMode { Add, Remove };  ///< "add" (paint hair), "remove" (erase hair)

/// One brush stroke over the computed mask: a disc of `radius` swept along the polyline.
struct MaskEdit {
  MaskEditMode mode = MaskEditMode::Add;  ///< "mode"
  double radius = 10.0;                   ///< "radius": photo pixels, (0, 2000]
  std::vector<glm::dvec2> points;         ///< "points" (req): >= 1 [x, y] photo pixels
  Extras extras;
  bool operator==(const MaskEdit&) const = default;
};

/// The view's hair mask: its source, then the artist's brush edits replayed in order.
struct HairMask {
  MaskSource source = MaskSource::Auto;  ///< "source"
  std::vector<MaskEdit> edits;           ///< "edits"
  Extras extras;
  bool operator==(const HairMask&) const = default;
};

/// The default per-view photo weight (View::photo_weight).
inline constexpr double kDefaultPhotoWeight = 1.0;

struct View {
  std::string photo;                   ///< "photo": image path, relative to the project file
  ViewSide side = ViewSide::Front;     ///< "side"
  double yaw = 0.0;                    ///< "yaw": degrees about +y, used by side `other` only
  Alignment alignment;                 ///< "alignment"
  std::vector<Stroke> strokes;         ///< "strokes"
  HairMask mask;                       ///< "mask"
  /// "photo_weight": how strongly the photo's 2D orientation pulls the visible layer of the 3D
  /// field (field/photo_constraints.h), per confident pixel, in neighbours' worth; 0 disables.
  /// Range limits::kPhotoWeight; the default was chosen on the fidelity suite.
  double photo_weight = kDefaultPhotoWeight;
  Extras extras;
  bool operator==(const View&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Guide surfaces and templates

struct StrokeRef {
  int view = 0;    ///< "view": index into Document::views
  int stroke = 0;  ///< "stroke": index into that view's strokes
  Extras extras;
  bool operator==(const StrokeRef&) const = default;
};

/// A guide surface woven through neighbouring strokes, in order (paper Sec. 4.2).
struct Surface {
  std::vector<StrokeRef> strokes;  ///< "strokes": >= 2 distinct strokes, ordered across the surface
  int samples = 16;                ///< "samples": points per spline when tessellating, 2..1000
  Extras extras;
  bool operator==(const Surface&) const = default;
};

struct TemplateTransform {
  glm::dvec3 translate{0.0};  ///< "translate": cm
  glm::dvec3 rotate{0.0};     ///< "rotate": Euler degrees, applied X then Y then Z
  glm::dvec3 scale{1.0};      ///< "scale": per axis, each > 0
  Extras extras;
  bool operator==(const TemplateTransform&) const = default;
};

/// A predefined guide-surface shape (bun, ponytail...) placed by hand; the names and their
/// params are defined by the surfaces stage, which reports an unknown name.
struct Template {
  std::string name;             ///< "name": non-empty
  TemplateTransform transform;  ///< "transform"
  Params params;                ///< "params"
  Extras extras;
  bool operator==(const Template&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Head

enum class HeadKind { Canonical, Mesh };  ///< "canonical", "mesh"

/// How a user mesh marks its scalp: exactly one of the two is given.
struct Scalp {
  std::vector<int> vertices;                ///< "vertices": >= 3 distinct vertex indices
  std::optional<glm::dvec4> uv_range;       ///< "uv_range": [u0, v0, u1, v1], 0 <= u0 < u1 <= 1
  Extras extras;
  bool operator==(const Scalp&) const = default;
};

struct Head {
  HeadKind kind = HeadKind::Canonical;  ///< "kind"
  std::string mesh;                     ///< "mesh": mesh path relative to the project (kind mesh)
  Scalp scalp;                          ///< "scalp" (kind mesh)
  Extras extras;
  bool operator==(const Head&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Volume

enum class BoundsMode { Auto, Explicit };  ///< "auto", "explicit"

struct Bounds {
  BoundsMode mode = BoundsMode::Auto;  ///< "mode"
  double margin = 2.0;                 ///< "margin": cm around head + surfaces (auto), [0, 100]
  glm::dvec3 min{-20.0};               ///< "min": cm (explicit), min < max on every axis
  glm::dvec3 max{20.0};                ///< "max": cm (explicit)
  Extras extras;
  bool operator==(const Bounds&) const = default;
};

/// One voxel-volume edit; the volume stage replays the list in order (paper Sec. 4.3).
enum class VolumeOp {
  SelectBox,         ///< "select_box": min, max, mode
  SelectSphere,      ///< "select_sphere": center, radius, mode
  Unselect,          ///< "unselect": clears the selection (no shape) or deselects a box/sphere
  Hide,              ///< "hide": hides the selected cells from display (they stay in the grid)
  UnhideAll,         ///< "unhide_all"
  DeleteSelected,    ///< "delete_selected": prunes the selected cells
  DeleteUnselected,  ///< "delete_unselected": prunes every cell not selected
  Undo,              ///< "undo": cancels the previous effective edit of the list
  Reset,             ///< "reset": back to the unedited volume
};
/// How a select op combines with the current selection.
enum class SelectMode { Add, Remove };  ///< "add" (union), "remove" (difference)
/// Region of select ops and of an optional unselect.
enum class RegionShape { None, Box, Sphere };  ///< "shape" of unselect: "box", "sphere"

struct VolumeEdit {
  VolumeOp op = VolumeOp::Reset;       ///< "op"
  SelectMode mode = SelectMode::Add;   ///< "mode": select_box / select_sphere only
  RegionShape shape = RegionShape::None;  ///< implied by select_box/sphere; "shape" of unselect
  glm::dvec3 min{0.0};                 ///< "min": cm (box)
  glm::dvec3 max{0.0};                 ///< "max": cm (box), min <= max
  glm::dvec3 center{0.0};              ///< "center": cm (sphere)
  double radius = 0.0;                 ///< "radius": cm (sphere), > 0
  Extras extras;
  bool operator==(const VolumeEdit&) const = default;
};

/// The visual hull: cells whose centre projects outside the (dilated) hair mask of any aligned
/// view with a usable mask are walls (volume::kCarved), before the pruning edits.
struct Hull {
  bool enabled = true;   ///< "enabled"
  /// "margin": cm the masks are dilated by before carving, [0, 50]. A cell is judged by its
  /// centre: 0.7 keeps a 1 cm cell whose projected square (half-diagonal 0.71) still touches
  /// the mask. 2 cm (the default until the fidelity suite's diagnosis) let the hull and the
  /// hair grown in it stand 2 cm outside the photos' outline all round (silhouette IoU
  /// 0.61-0.72 against 0.71-0.83 at 0.7).
  double margin = 0.7;
  Extras extras;
  bool operator==(const Hull&) const = default;
};

struct Volume {
  double cell_size = 1.0;          ///< "cell_size": voxel edge, cm, [0.05, 50]
  Bounds bounds;                   ///< "bounds"
  Hull hull;                       ///< "hull"
  std::vector<VolumeEdit> edits;   ///< "edits"
  Extras extras;
  bool operator==(const Volume&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Per-stage parameters (JSON "parameters": {"sketch", "imaging", "field", "growth", "render"})

/// 2D orientation field of the photos (structure tensor, paper Sec. 3).
struct ImagingParams {
  // Pixels of the photo, or of the photo reduced to imaging::kAnalysisSize (1024 px on its long
  // side) when it is larger: that is the size reference photos are analysed at.
  double window = 4.0;                     ///< "window": tensor smoothing sigma, px, (0, 100]
  std::vector<double> scales{1.0, 2.0, 4.0};  ///< "scales": gradient sigmas, px, 1-8 of (0, 64]
  Extras extras;
  bool operator==(const ImagingParams&) const = default;
};

enum class SolverKind { Multigrid, Jacobi };  ///< "multigrid", "jacobi" (preconditioner of CG)

/// 3D orientation field solve.
struct FieldParams {
  SolverKind solver = SolverKind::Multigrid;  ///< "solver"
  double tolerance = 1e-6;                    ///< "tolerance": relative residual, (0, 1)
  int max_iterations = 1000;                  ///< "max_iterations": 1..1000000
  Extras extras;
  bool operator==(const FieldParams&) const = default;
};

enum class Sampling { Uniform, Random, Jittered };  ///< "uniform", "random", "jittered"

inline constexpr int kMaxStrandCount = 2'000'000;

struct GrowthParams {
  int strand_count = 20000;             ///< "strand_count": 1..kMaxStrandCount
  Sampling sampling = Sampling::Jittered;  ///< "sampling": follicles on the scalp uv square
  double length = 25.0;                 ///< "length": strand length, cm, (0, 500]
  std::string length_map;               ///< "length_map": grey image over scalp uv scaling
                                        ///< length by 0..1; "" = none; path relative to project
  std::string density_map;              ///< "density_map": grey image over scalp uv, 0..1 keep
                                        ///< probability of a follicle; "" = none
  int points_per_strand = 32;           ///< "points_per_strand": 2..1000
  double root_radius = 0.006;           ///< "root_radius": cm, (0, 1]
  double tip_radius = 0.002;            ///< "tip_radius": cm, (0, 1]
  double length_jitter = 0.12;          ///< "length_jitter": fraction [0, 1) each strand's
                                        ///< length is shortened by at most (seeded per
                                        ///< follicle), so ends are feathered, not a plane
  Extras extras;
  bool operator==(const GrowthParams&) const = default;
};

struct Light {
  glm::dvec3 position{0.0};      ///< "position": cm, world
  glm::dvec3 color{1.0};         ///< "color": linear RGB, each in [0, 1]
  double intensity = 1.0;        ///< "intensity": [0, 1000]
  Extras extras;
  bool operator==(const Light&) const = default;
};

struct RenderParams {
  // Defaults equal the renderer's own (render::RenderSettings), so a project that says nothing
  // renders as `coif render` of a hair file does.
  Light key_light{{25.0, 45.0, 55.0}, {1.0, 0.96, 0.9}, 2.2, {}};     ///< "key_light"
  Light fill_light{{-45.0, 5.0, 30.0}, {0.55, 0.65, 1.0}, 0.35, {}};  ///< "fill_light"
  glm::dvec3 hair_color{0.11, 0.055, 0.028};  ///< "hair_color": linear RGB in [0, 1] (brown)
  Extras extras;
  bool operator==(const RenderParams&) const = default;
};

/// Lifting strokes into 3D (sketch/lift.h); `build`, `coif splines` and `coif surfaces` all
/// read it, so the previews lift like the build.
struct SketchParams {
  double thickness = 1.0;  ///< "thickness": hair layer above the skin, cm, [0, 20]
  Extras extras;
  bool operator==(const SketchParams&) const = default;
};

struct Parameters {
  SketchParams sketch;    ///< "sketch"
  ImagingParams imaging;  ///< "imaging"
  FieldParams field;      ///< "field"
  GrowthParams growth;    ///< "growth"
  RenderParams render;    ///< "render"
  Extras extras;
  bool operator==(const Parameters&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Seeds and styling

/// Every random operation takes its seed from here (ARCHITECTURE.md: same file, same hair).
struct Seeds {
  std::uint64_t project = 1;            ///< "project": any unsigned 64-bit integer
  std::optional<std::uint64_t> growth;  ///< "growth": overrides the seed derived for growth
  Extras extras;
  bool operator==(const Seeds&) const = default;
};

/// Which strands a styling step acts on. A selection is stored with the step that uses it, so
/// `coif build` replays exactly what the artist selected (issue 6). JSON keys per kind
/// (all required unless a default is given; "invert" and "test" are accepted by every kind):
///   "all"                                   every strand
///   "none"                                  no strand ("invert": true = every strand)
///   "strands":       "strands": [i, ...]    the listed strand indices, each >= 0
///   "box":           "min", "max": [x, y, z] cm, min <= max on every axis
///   "sphere":        "center": [x, y, z] cm, "radius": cm > 0 (the 3D brush)
///   "screen_rect":   "view_projection", "viewport", "rect": [x0, y0, x1, y1] px, x0 < x1, y0 < y1
///   "screen_lasso":  "view_projection", "viewport", "polygon": [[x, y], ...] px, >= 3 points
///                    (closed implicitly, even-odd rule)
///   "screen_circle": "view_projection", "viewport", "center": [x, y] px, "radius": px > 0
///                    (the 2D brush)
///   "uv_rect":       "uv_min", "uv_max": [u, v] in [0, 1], uv_min < uv_max on both axes
///   "uv_circle":     "uv_center": [u, v] in [0, 1], "uv_radius": uv units, > 0 and <= 2
/// Screen kinds: "view_projection" is the view's world -> clip matrix as 16 numbers in
/// COLUMN-MAJOR order (glm / OpenGL memory layout: element 4 * column + row, so elements 12..14
/// are the translation); "viewport": [w, h] px, both > 0. Pixels have their origin at the
/// viewport's top-left corner, y down (mouse coordinates); see styling/selection.h for the exact
/// projection. Depth is not tested: a lasso selects the strands under it, front and back.
/// "test" ("root" | "any"): which points of a strand must fall in the region. Defaults, when the
/// key is absent: box and sphere "any" (any point of the strand); screen_rect, screen_lasso and
/// screen_circle "root" (the root only, as styling::SelectionSpec does); uv kinds always test
/// the root's scalp uv ("any" is an error there); all, none and strands test no points and
/// ignore it. The writer writes "test" only when it was set, so files round-trip unchanged.
enum class SelectionKind {
  All,           ///< "all"
  Box,           ///< "box": strands with a point inside [min, max]
  Sphere,        ///< "sphere": strands with a point inside the ball
  Strands,       ///< "strands": the listed strand indices
  None,          ///< "none"
  ScreenRect,    ///< "screen_rect": pixel rectangle of a view
  ScreenLasso,   ///< "screen_lasso": pixel polygon of a view
  ScreenCircle,  ///< "screen_circle": pixel disc of a view
  UvRect,        ///< "uv_rect": scalp-uv rectangle
  UvCircle,      ///< "uv_circle": scalp-uv disc
};
inline constexpr int kSelectionKindCount = 10;

/// "test" of a selection: which points of a strand are tested against the region.
enum class SelectionTest {
  Root,  ///< "root": the root only
  Any,   ///< "any": any point of the strand
};

struct Selection {
  SelectionKind kind = SelectionKind::All;  ///< "kind"
  glm::dvec3 min{0.0};                      ///< "min": cm (box)
  glm::dvec3 max{0.0};                      ///< "max": cm (box), min <= max
  glm::dvec3 center{0.0};                   ///< "center": cm (sphere)
  double radius = 0.0;                      ///< "radius": cm (sphere) or px (screen_circle), > 0
  std::vector<int> strands;                 ///< "strands": indices >= 0 (strands)

  /// "view_projection" (screen kinds): world -> clip, column-major (element 4 * col + row).
  std::array<double, 16> view_projection{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glm::dvec2 viewport{0.0};                 ///< "viewport": [w, h] px, > 0 (screen kinds)
  glm::dvec4 rect{0.0};                     ///< "rect": [x0, y0, x1, y1] px (screen_rect)
  std::vector<glm::dvec2> polygon;          ///< "polygon": [[x, y], ...] px (screen_lasso)
  glm::dvec2 pixel_center{0.0};             ///< "center": [x, y] px (screen_circle)
  glm::dvec2 uv_min{0.0};                   ///< "uv_min": [u, v] (uv_rect)
  glm::dvec2 uv_max{0.0};                   ///< "uv_max": [u, v] (uv_rect)
  glm::dvec2 uv_center{0.0};                ///< "uv_center": [u, v] (uv_circle)
  double uv_radius = 0.0;                   ///< "uv_radius": uv units (uv_circle)

  std::optional<SelectionTest> test;        ///< "test": unset = the kind's default (above)
  bool invert = false;                      ///< "invert": act on the complement
  Extras extras;
  bool operator==(const Selection&) const = default;
};

/// The "test" a selection uses once its default is applied (SelectionTest::Root for the kinds
/// that test no points or always test the root).
SelectionTest effective_test(const Selection& sel);

struct StylingStep {
  std::string tool;                   ///< "tool": lower-case name, e.g. "cut", "wisps", "curl"
  Params params;                      ///< "params": the tool's own parameters
  std::optional<std::uint64_t> seed;  ///< "seed": overrides the seed derived for this step
  Selection selection;                ///< "selection"
  std::string name;                   ///< "name": the artist's label ("" = shown as the tool's name)
  bool enabled = true;                ///< "enabled": false keeps the step in the list but skips it
  Extras extras;
  bool operator==(const StylingStep&) const = default;
};

/// A tie (a hair band, issue #18): a ring placed in 3D through which the hair of `region`
/// passes: the field is held along `normal` inside the ring, strands of the region are drawn
/// through it and grow on along the field beyond it (growth/tie_routing.h).
struct Tie {
  glm::dvec3 center{0.0};              ///< "center" (req): cm
  glm::dvec3 normal{0.0, 0.0, -1.0};   ///< "normal": the way hair passes through, non-zero
  double radius = 1.5;                 ///< "radius": cm, (0, 20]
  Selection region;                    ///< "region": whose hair is tied (at the roots; all)
  Extras extras;
  bool operator==(const Tie&) const = default;
};

// ---------------------------------------------------------------------------------------------

struct Document {
  std::string name;                 ///< "name": free text for the title bar
  Head head;                        ///< "head"
  std::vector<View> views;          ///< "views"
  std::vector<Surface> surfaces;    ///< "surfaces"
  std::vector<Template> templates;  ///< "templates"
  Volume volume;                    ///< "volume"
  Parameters parameters;            ///< "parameters"
  Seeds seeds;                      ///< "seeds"
  std::vector<StylingStep> styling; ///< "styling": applied in order
  std::vector<Tie> ties;            ///< "ties": hair bands (written only when there are any)
  Extras extras;                    ///< unknown top-level keys

  /// Not saved: the folder relative paths are resolved against (the project file's folder when
  /// loaded; empty = the working directory).
  std::filesystem::path base_dir;

  /// Equality of the saved content (base_dir is not compared).
  bool operator==(const Document& o) const;
};

// ---------------------------------------------------------------------------------------------
// Names of enum values as written in the file, and their parsers (false for an unknown name).

std::string_view to_string(ViewSide v);
std::string_view to_string(SplineKind v);
std::string_view to_string(StrokeRole v);
std::string_view to_string(HeadKind v);
std::string_view to_string(BoundsMode v);
std::string_view to_string(VolumeOp v);
std::string_view to_string(SelectMode v);
std::string_view to_string(RegionShape v);
std::string_view to_string(SolverKind v);
std::string_view to_string(Sampling v);
std::string_view to_string(SelectionKind v);
std::string_view to_string(SelectionTest v);
std::string_view to_string(MaskSource v);
std::string_view to_string(MaskEditMode v);
bool parse_enum(std::string_view text, ViewSide& r);
bool parse_enum(std::string_view text, SplineKind& r);
bool parse_enum(std::string_view text, StrokeRole& r);
bool parse_enum(std::string_view text, HeadKind& r);
bool parse_enum(std::string_view text, BoundsMode& r);
bool parse_enum(std::string_view text, VolumeOp& r);
bool parse_enum(std::string_view text, SelectMode& r);
bool parse_enum(std::string_view text, RegionShape& r);
bool parse_enum(std::string_view text, SolverKind& r);
bool parse_enum(std::string_view text, Sampling& r);
bool parse_enum(std::string_view text, SelectionKind& r);
bool parse_enum(std::string_view text, SelectionTest& r);
bool parse_enum(std::string_view text, MaskSource& r);
bool parse_enum(std::string_view text, MaskEditMode& r);

/// A path from the document (photo, mesh, map) resolved against doc.base_dir; absolute paths
/// are returned as they are.
std::filesystem::path resolve_path(const Document& doc, std::string_view relative);

/// Rewrites every relative path in the document so it still names the same file from
/// `new_base_dir` (for "Save As" into another folder), then sets doc.base_dir.
void rebase_paths(Document& doc, const std::filesystem::path& new_base_dir);

/// Seed of the growth stage: seeds.growth if set, else derived from seeds.project.
std::uint64_t growth_seed(const Document& doc);
/// Seed of styling step `step`: its own seed if set, else derived from seeds.project and the
/// step's index. Derived seeds follow the index, so inserting or moving a step changes the noise
/// of the steps after it; steps that must keep their look carry an explicit seed.
std::uint64_t styling_seed(const Document& doc, std::size_t step);
/// Mixes a seed with a stream name (splitmix64 of an FNV-1a hash): stable across builds.
std::uint64_t derive_seed(std::uint64_t seed, std::string_view stream, std::uint64_t index = 0);

}  // namespace coif::project
