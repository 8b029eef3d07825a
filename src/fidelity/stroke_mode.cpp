#include "coif/fidelity/stroke_mode.h"

#include <algorithm>

#include <fmt/format.h>

#include "coif/pipeline/photo_masks.h"
#include "coif/project/commands.h"
#include "coif/sketch/suggest_view.h"

namespace coif::fidelity {

std::string_view to_string(StrokeMode mode) {
  switch (mode) {
    case StrokeMode::Traced: return "traced";
    case StrokeMode::PhotosOnly: return "photos";
    case StrokeMode::Suggested: return "suggested";
  }
  return "?";
}

std::string_view describe(StrokeMode mode) {
  switch (mode) {
    case StrokeMode::Traced: return "traced strokes";
    case StrokeMode::PhotosOnly: return "photos only";
    case StrokeMode::Suggested: return "suggested strokes";
  }
  return "?";
}

Result<std::vector<StrokeMode>> parse_stroke_modes(std::string_view text) {
  if (text == "all") return std::vector{StrokeMode::Traced, StrokeMode::PhotosOnly, StrokeMode::Suggested};
  for (StrokeMode m : {StrokeMode::Traced, StrokeMode::PhotosOnly, StrokeMode::Suggested})
    if (text == to_string(m)) return std::vector{m};
  return bad_input(fmt::format("--mode {}: expected traced, photos, suggested or all", text));
}

Status apply_stroke_mode(project::Document& doc, StrokeMode mode, const head::HeadModel& head,
                         int count) {
  if (mode == StrokeMode::Traced) return {};
  for (project::View& v : doc.views) v.strokes.clear();
  doc.surfaces.clear();
  if (mode == StrokeMode::PhotosOnly) return {};
  // The masks the volume stage will carve with, on the stroke-free project: what an artist who
  // presses "Suggest strokes" before drawing anything gets.
  pipeline::PhotoMasks masks;
  masks.update(doc, head, 0);
  // `count` in the whole project, shared over the views as the tracer shares its 20.
  const int n = int(doc.views.size());
  for (std::size_t v = 0; v < doc.views.size(); ++v) {
    sketch::SuggestOptions o;
    o.count = count / n + (int(v) < count % n ? 1 : 0);
    if (o.count < 1) continue;
    auto s = sketch::suggest_view_strokes(doc, v, &head, masks.mask(v), nullptr, o);
    if (!s) return s.error();
    const project::AddStrokes cmd = sketch::suggestion_command(doc, *s);
    if (cmd.strokes.empty()) continue;
    COIF_TRY(project::apply_command(doc, cmd));
  }
  return {};
}

Status remove_surface_and_strokes(project::Document& doc, int surface) {
  if (surface < 0 || std::size_t(surface) >= doc.surfaces.size())
    return bad_input(fmt::format("surfaces[{}] does not exist", surface));
  std::vector<project::StrokeRef> refs = doc.surfaces[std::size_t(surface)].strokes;
  COIF_TRY(project::apply_command(doc, project::RemoveSurface{surface}));
  // Highest index first, so the earlier references stay valid.
  std::sort(refs.begin(), refs.end(), [](const auto& a, const auto& b) {
    return a.view != b.view ? a.view > b.view : a.stroke > b.stroke;
  });
  for (const project::StrokeRef& r : refs)
    COIF_TRY(project::apply_command(doc, project::RemoveStroke{r.view, r.stroke}));
  return {};
}

}  // namespace coif::fidelity
