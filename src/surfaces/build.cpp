#include "coif/surfaces/build.h"

#include <fmt/format.h>

namespace coif::surfaces {

Result<GuideSurface> build_sketched_surface(const project::Document& doc,
                                            const sketch::Sketch& sk, std::size_t si,
                                            const SurfaceBuildOptions& options) {
  if (si >= doc.surfaces.size())
    return bad_input(fmt::format("surface {} does not exist; the project has {}", si,
                                 doc.surfaces.size()));
  const project::Surface& surf = doc.surfaces[si];
  const std::string where = fmt::format("surfaces[{}]", si);
  std::vector<sketch::Spline3> splines;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < surf.strokes.size(); ++k) {
    const auto& r = surf.strokes[k];
    if (r.view < 0 || static_cast<std::size_t>(r.view) >= sk.views.size() || r.stroke < 0 ||
        static_cast<std::size_t>(r.stroke) >= sk.views[r.view].strokes.size())
      return bad_input(fmt::format("{}.strokes[{}]: view {} stroke {} does not exist", where, k,
                                   r.view, r.stroke));
    splines.push_back(sk.views[r.view].strokes[r.stroke].lifted.curve);
    names.push_back(fmt::format("views[{}].strokes[{}]", r.view, r.stroke));
  }
  WeaveOptions wo;
  wo.samples = surf.samples;
  wo.max_cross = options.max_cross;
  return weave_surface(splines, wo, where, names);
}

Result<std::vector<GuideSurface>> build_guide_surfaces(const project::Document& doc,
                                                       const sketch::Sketch& sk,
                                                       const TemplateLibrary& library,
                                                       const SurfaceBuildOptions& options) {
  std::vector<GuideSurface> out;
  for (std::size_t i = 0; i < doc.surfaces.size(); ++i) {
    auto s = build_sketched_surface(doc, sk, i, options);
    if (!s) return s.error();
    out.push_back(std::move(*s));
  }
  for (std::size_t i = 0; i < doc.templates.size(); ++i) {
    const std::string where = fmt::format("templates[{}]", i);
    auto def = library.find(doc.templates[i].name);
    if (!def) {
      def.error().prepend(where + ".name");
      return def.error();
    }
    auto s = place_template(*def, doc.templates[i], where);
    if (!s) return s.error();
    out.push_back(std::move(*s));
  }
  return out;
}

Result<std::vector<GuideSurface>> build_guide_surfaces(const project::Document& doc,
                                                       const head::HeadModel& head,
                                                       const SurfaceBuildOptions& options,
                                                       Progress& progress) {
  // Only the views whose strokes feed a surface need their photo and field.
  project::Document used = doc;
  std::vector<bool> needed(doc.views.size(), false);
  for (const auto& s : doc.surfaces)
    for (const auto& r : s.strokes)
      if (r.view >= 0 && static_cast<std::size_t>(r.view) < needed.size()) needed[r.view] = true;
  for (std::size_t v = 0; v < used.views.size(); ++v)
    if (!needed[v]) used.views[v].strokes.clear();
  auto fields = sketch::compute_view_fields(used, progress);
  if (!fields) return fields.error();
  // Strokes of views that feed no surface were dropped above: sketch only the needed views, but
  // keep the document's indices (the dropped views have no strokes left to reference).
  auto sk = sketch::build_sketch(used, head, *fields, options.sketch);
  if (!sk) return sk.error();
  return build_guide_surfaces(doc, *sk, default_template_library(doc.base_dir), options);
}

}  // namespace coif::surfaces
