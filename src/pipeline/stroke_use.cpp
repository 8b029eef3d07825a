#include "coif/pipeline/stroke_use.h"

#include <fmt/format.h>

namespace coif::pipeline {

std::vector<project::Problem> unused_stroke_warnings(const project::Document& doc) {
  std::vector<std::vector<bool>> used(doc.views.size());
  for (std::size_t v = 0; v < doc.views.size(); ++v) used[v].assign(doc.views[v].strokes.size(), false);
  for (const project::Surface& s : doc.surfaces)
    for (const project::StrokeRef& r : s.strokes)
      if (r.view >= 0 && std::size_t(r.view) < used.size() && r.stroke >= 0 &&
          std::size_t(r.stroke) < used[std::size_t(r.view)].size())
        used[std::size_t(r.view)][std::size_t(r.stroke)] = true;
  std::vector<project::Problem> out;
  for (std::size_t v = 0; v < used.size(); ++v)
    for (std::size_t k = 0; k < used[v].size(); ++k)
      if (!used[v][k] && doc.views[v].strokes[k].role == project::StrokeRole::Guide)
        out.push_back({project::Severity::Warning, ErrorKind::BadInput,
                       fmt::format("views[{}].strokes[{}]", v, k),
                       "this stroke belongs to no guide surface, so it does not shape the hair "
                       "(strokes act only through surfaces): add it to a surface with a "
                       "neighbouring stroke, or remove it"});
  return out;
}

}  // namespace coif::pipeline
