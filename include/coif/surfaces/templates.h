#pragma once
// Template guide surfaces (paper Sec. 3, "Template Guide Hair Surfaces", Fig. 4-5): a library of
// parametric shapes placed by hand and combined with sketched surfaces.
//
// A template is a JSON file (assets/templates/NAME.json, or the project's own templates/ folder):
//   {"format": "coif-template", "version": "1.0", "name": "mohawk",
//    "description": "...", "generator": "plane", "params": {"center": [0, 0, 0], ...}}
// The mesh is generated in code from the generator and the params; a project's
// templates[i].params override the file's (same keys; a number stays a number and an array
// keeps its length). Every grid generator makes a rows x columns grid whose rows run along the
// flow from root to tip; the flow is the grid's direction along the rows (central differences,
// normalised). Units: cm and degrees; `center` is relative to the world origin (the canonical
// cranium centre). Azimuths are about +y, 0 = straight ahead (+z), 90 = the subject's left (+x),
// 180 = the back.
//
//   "ellipsoid"  center[3], radii[3], polar[2] (degrees from +y: the band of the ellipsoid),
//                azimuth[2], rows, columns. Flow down the meridians. (medium straight hair)
//   "plane"      center[3], radius[2] (inner, outer), angle[2] (degrees in the x = center.x
//                plane, 0 = front (+z), 90 = up, 180 = back), rows, columns. Flow radially
//                outwards from the center. (mohawk)
//   "sheet"      center[3], profile[2k] (k >= 2 points (r, y): distance from the vertical axis
//                through center and height above it, root first; a centripetal Catmull-Rom
//                through them), azimuth[2], sweep (degrees the azimuth turns from root to tip:
//                side-swept), slant (cm the tip rises from the first azimuth to the last: a
//                slanted cut), rows, columns. Flow along the profile. (bangs, long hair)
//   "tube"       root[3], path[3k] (k >= 2 points relative to root, root first: the axis, a
//                centripetal Catmull-Rom), radius[2] (at root, at tip), rows, columns.
//                Flow along the axis. (ponytail)
//   "mesh"       vertices[3V], triangles[3T], flow[3V]: a fixed mesh (a sketched surface saved
//                with save_template).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/project/document.h"
#include "coif/surfaces/guide_surface.h"

namespace coif::surfaces {

inline constexpr std::string_view kTemplateFormat = "coif-template";

struct TemplateDefinition {
  std::string name;
  std::string description;
  std::string generator;          ///< "ellipsoid", "plane", "sheet", "tube", "mesh"
  project::Params params;
  std::filesystem::path file;     ///< where it was read from (empty when parsed from text)
  /// "tie": {"center": [x, y, z], "normal": [x, y, z], "radius": r} in the template's own
  /// frame (issue #18): where a ponytail or bun is gathered. Placed with the template (its
  /// transform moves the centre, turns the normal and scales the radius by the mean scale);
  /// the pipeline ties every strand there (project::Tie with region all).
  std::optional<project::Tie> tie;
};

/// Parses a template file's JSON; `source` prefixes messages.
Result<TemplateDefinition> parse_template(std::string_view json, std::string_view source);
Result<TemplateDefinition> read_template_file(const std::filesystem::path& path);

/// The folders searched for NAME.json, in order: the project's "templates" folder (when
/// base_dir is set), every folder of $COIF_TEMPLATE_PATH (':'-separated), then the built-in
/// library (the source tree's assets/templates, fixed at build time).
struct TemplateLibrary {
  std::vector<std::filesystem::path> folders;
  /// The first NAME.json found; NotFound listing the folders and the names available.
  Result<TemplateDefinition> find(std::string_view name) const;
  /// Every template name found (sorted, without duplicates).
  std::vector<std::string> names() const;
};
TemplateLibrary default_template_library(const std::filesystem::path& project_dir = {});
std::filesystem::path builtin_template_dir();

/// The template's surface with `overrides` (a project's params) applied, before placement.
/// BadInput naming `where` (e.g. "templates[2]") and the key for an unknown key, a wrong type
/// or length, or a value out of range (rows/columns 2..512, radii > 0, ...).
Result<GuideSurface> generate_template(const TemplateDefinition& def,
                                       const project::Params& overrides = {},
                                       std::string_view where = "template");

/// generate_template, then moved by placement_matrix(t.transform).
Result<GuideSurface> place_template(const TemplateDefinition& def, const project::Template& t,
                                    std::string_view where = "template");

/// The template's tie placed by `t.transform` (nullopt when the template has none).
std::optional<project::Tie> placed_tie(const TemplateDefinition& def, const project::Template& t);

/// Writes a surface as a "mesh" template file (JSON, atomically), so a sketched surface can be
/// placed in other projects. The surface is checked first (check_surface).
Status save_template(const GuideSurface& s, std::string_view name, std::string_view description,
                     const std::filesystem::path& path);

}  // namespace coif::surfaces
