// Commands: index checks, the edit itself, labels and merge keys; History: undo steps made of
// before/after snapshots of the touched document parts.
#include "coif/project/history.h"

#include <algorithm>
#include <type_traits>

#include <fmt/format.h>

#include "coif/project/param_schema.h"
#include "coif/project/validate.h"

namespace coif::project {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// ---------------------------------------------------------------------------------------------
// Which parts a command touches.

enum Section : unsigned {
  kViews = 1u << 0,
  kSurfaces = 1u << 1,
  kTemplates = 1u << 2,
  kHead = 1u << 3,
  kVolume = 1u << 4,
  kParameters = 1u << 5,
  kSeeds = 1u << 6,
  kStyling = 1u << 7,
  kName = 1u << 8,
  kTies = 1u << 9,
};

struct Touch {
  unsigned sections = 0;
  int view = -1, stroke = -1;  ///< set (with sections 0) for edits of one stroke
};

Touch touched(const Command& command) {
  return std::visit(Overloaded{
      [](const SetStrokePoints& c) { return Touch{0, c.view, c.stroke}; },
      [](const SetStrokeKind& c) { return Touch{0, c.view, c.stroke}; },
      [](const SetStrokeSnap& c) { return Touch{0, c.view, c.stroke}; },
      [](const SetPointDepth& c) { return Touch{0, c.view, c.stroke}; },
      // Removing or inserting shifts the stroke (and view) indices surfaces refer to.
      [](const RemoveView&) { return Touch{kViews | kSurfaces}; },
      [](const AddStroke&) { return Touch{kViews | kSurfaces}; },
      [](const RemoveStroke&) { return Touch{kViews | kSurfaces}; },
      [](const AddView&) { return Touch{kViews}; },
      [](const SetViewPhoto&) { return Touch{kViews}; },
      [](const SetViewSide&) { return Touch{kViews}; },
      [](const SetAlignment&) { return Touch{kViews}; },
      [](const SetViewMask&) { return Touch{kViews}; },
      [](const SetViewPhotoWeight&) { return Touch{kViews}; },
      [](const AddStrokes&) { return Touch{kViews | kSurfaces}; },
      [](const AddSurface&) { return Touch{kSurfaces}; },
      [](const RemoveSurface&) { return Touch{kSurfaces}; },
      [](const SetSurface&) { return Touch{kSurfaces}; },
      [](const AddTemplate&) { return Touch{kTemplates}; },
      [](const SetTemplateTransform&) { return Touch{kTemplates}; },
      [](const SetTemplateParams&) { return Touch{kTemplates}; },
      [](const RemoveTemplate&) { return Touch{kTemplates}; },
      [](const SetHead&) { return Touch{kHead}; },
      [](const SetVolumeSettings&) { return Touch{kVolume}; },
      [](const AddVolumeEdit&) { return Touch{kVolume}; },
      [](const SetHull&) { return Touch{kVolume}; },
      [](const AddStylingStep&) { return Touch{kStyling}; },
      [](const RemoveStylingStep&) { return Touch{kStyling}; },
      [](const SetStylingStep&) { return Touch{kStyling}; },
      [](const MoveStylingStep&) { return Touch{kStyling}; },
      [](const SetParameters&) { return Touch{kParameters}; },
      [](const SetParameter& c) {
        return Touch{c.path.rfind("volume", 0) == 0 ? kVolume : kParameters};
      },
      [](const SetSeeds&) { return Touch{kSeeds}; },
      [](const SetName&) { return Touch{kName}; },
      [](const SetTies&) { return Touch{kTies}; },
  }, command);
}

detail::Snapshot capture(const Document& d, const Touch& t) {
  detail::Snapshot s;
  if (t.sections == 0 && t.stroke >= 0) {
    s.view = t.view;
    s.stroke = t.stroke;
    s.one_stroke = d.views[t.view].strokes[t.stroke];
  }
  if (t.sections & kViews) s.views = d.views;
  if (t.sections & kSurfaces) s.surfaces = d.surfaces;
  if (t.sections & kTemplates) s.templates = d.templates;
  if (t.sections & kHead) s.head = d.head;
  if (t.sections & kVolume) s.volume = d.volume;
  if (t.sections & kParameters) s.parameters = d.parameters;
  if (t.sections & kSeeds) s.seeds = d.seeds;
  if (t.sections & kStyling) s.styling = d.styling;
  if (t.sections & kName) s.name = d.name;
  if (t.sections & kTies) s.ties = d.ties;
  return s;
}

void restore(Document& d, const detail::Snapshot& s) {
  if (s.one_stroke) d.views[s.view].strokes[s.stroke] = *s.one_stroke;
  if (s.views) d.views = *s.views;
  if (s.surfaces) d.surfaces = *s.surfaces;
  if (s.templates) d.templates = *s.templates;
  if (s.head) d.head = *s.head;
  if (s.volume) d.volume = *s.volume;
  if (s.parameters) d.parameters = *s.parameters;
  if (s.seeds) d.seeds = *s.seeds;
  if (s.styling) d.styling = *s.styling;
  if (s.name) d.name = *s.name;
  if (s.ties) d.ties = *s.ties;
}

// ---------------------------------------------------------------------------------------------
// Index checks, before anything changes.

Status check_index(int i, std::size_t n, std::string_view what, std::string_view where = {}) {
  if (i >= 0 && static_cast<std::size_t>(i) < n) return {};
  std::string msg = n == 0 ? fmt::format("{} {} does not exist: there are none", what, i)
                           : fmt::format("{} {} does not exist: expected 0 to {}", what, i, n - 1);
  if (!where.empty()) msg += fmt::format(" ({})", where);
  return bad_input(msg);
}
Status check_insert(int i, std::size_t n, std::string_view what) {
  if (i == -1 || (i >= 0 && static_cast<std::size_t>(i) <= n)) return {};
  return bad_input(fmt::format("cannot insert {} at {}: expected -1 (append) or 0 to {}", what, i, n));
}
Status check_view(const Document& d, int v) { return check_index(v, d.views.size(), "view"); }
Status check_stroke(const Document& d, int v, int s) {
  COIF_TRY(check_view(d, v));
  return check_index(s, d.views[v].strokes.size(), "stroke", fmt::format("in view {}", v));
}

Status check(const Document& d, const Command& command) {
  return std::visit(Overloaded{
      [&](const AddView&) -> Status { return {}; },
      [&](const RemoveView& c) { return check_view(d, c.view); },
      [&](const SetViewPhoto& c) { return check_view(d, c.view); },
      [&](const SetViewSide& c) { return check_view(d, c.view); },
      [&](const SetAlignment& c) { return check_view(d, c.view); },
      [&](const SetViewMask& c) { return check_view(d, c.view); },
      [&](const SetViewPhotoWeight& c) { return check_view(d, c.view); },
      [&](const AddStrokes& c) { return check_view(d, c.view); },
      [&](const AddStroke& c) -> Status {
        COIF_TRY(check_view(d, c.view));
        return check_insert(c.index, d.views[c.view].strokes.size(), "a stroke");
      },
      [&](const RemoveStroke& c) { return check_stroke(d, c.view, c.stroke); },
      [&](const SetStrokePoints& c) -> Status {
        COIF_TRY(check_stroke(d, c.view, c.stroke));
        const std::size_t old_n = d.views[c.view].strokes[c.stroke].points.size();
        const std::size_t new_n = c.points.size();
        switch (c.edit) {
          case PointEdit::Replace: return {};
          case PointEdit::Move:
            if (new_n != old_n)
              return bad_input(fmt::format("a move keeps the point count ({}), found {} points",
                                           old_n, new_n));
            return check_index(c.point, old_n, "point");
          case PointEdit::Insert:
            if (new_n != old_n + 1)
              return bad_input(fmt::format("an insertion adds one point to the {}, found {} "
                                           "points", old_n, new_n));
            return check_index(c.point, new_n, "point");
          case PointEdit::Delete:
            if (new_n + 1 != old_n)
              return bad_input(fmt::format("a deletion removes one point of the {}, found {} "
                                           "points", old_n, new_n));
            return check_index(c.point, old_n, "point");
        }
        return {};
      },
      [&](const SetStrokeKind& c) { return check_stroke(d, c.view, c.stroke); },
      [&](const SetStrokeSnap& c) { return check_stroke(d, c.view, c.stroke); },
      [&](const SetPointDepth& c) -> Status {
        COIF_TRY(check_stroke(d, c.view, c.stroke));
        COIF_TRY(check_index(c.point, d.views[c.view].strokes[c.stroke].points.size(), "point"));
        if (c.depth) COIF_TRY(check_index(c.set_in_view, d.views.size(), "view"));
        return {};
      },
      [&](const AddSurface&) -> Status { return {}; },
      [&](const RemoveSurface& c) { return check_index(c.surface, d.surfaces.size(), "surface"); },
      [&](const SetSurface& c) { return check_index(c.surface, d.surfaces.size(), "surface"); },
      [&](const AddTemplate&) -> Status { return {}; },
      [&](const SetTemplateTransform& c) {
        return check_index(c.template_index, d.templates.size(), "template");
      },
      [&](const SetTemplateParams& c) {
        return check_index(c.template_index, d.templates.size(), "template");
      },
      [&](const RemoveTemplate& c) {
        return check_index(c.template_index, d.templates.size(), "template");
      },
      [&](const SetHead&) -> Status { return {}; },
      [&](const SetVolumeSettings&) -> Status { return {}; },
      [&](const AddVolumeEdit&) -> Status { return {}; },
      [&](const SetHull&) -> Status { return {}; },
      [&](const AddStylingStep& c) { return check_insert(c.index, d.styling.size(), "a styling step"); },
      [&](const RemoveStylingStep& c) { return check_index(c.step, d.styling.size(), "styling step"); },
      [&](const SetStylingStep& c) { return check_index(c.step, d.styling.size(), "styling step"); },
      [&](const MoveStylingStep& c) -> Status {
        COIF_TRY(check_index(c.from, d.styling.size(), "styling step"));
        return check_index(c.to, d.styling.size(), "styling step");
      },
      [&](const SetParameters&) -> Status { return {}; },
      [&](const SetParameter& c) -> Status {
        const ParamRef r = find_document_param(c.path);
        if (!r.desc)
          return bad_input(fmt::format("{}: no such parameter (see `coif params`)", c.path));
        const std::string problem = check_value(*r.desc, c.value, MessageStyle::Document);
        if (!problem.empty()) return bad_input(fmt::format("{}: {}", c.path, problem));
        return {};
      },
      [&](const SetSeeds&) -> Status { return {}; },
      [&](const SetName&) -> Status { return {}; },
      [&](const SetTies&) -> Status { return {}; },
  }, command);
}

// ---------------------------------------------------------------------------------------------
// The edits (indices already checked; value checks come after, on the whole document).

/// Drops surface references for which `drop` holds, renumbers the rest with `remap`, and removes
/// surfaces left with fewer than two strokes (they no longer span anything).
template <class Drop, class Remap>
void fix_surfaces(Document& d, Drop drop, Remap remap) {
  for (Surface& s : d.surfaces) {
    std::erase_if(s.strokes, drop);
    for (StrokeRef& r : s.strokes) remap(r);
  }
  std::erase_if(d.surfaces, [](const Surface& s) { return s.strokes.size() < 2; });
}

void mutate(Document& d, const Command& command) {
  std::visit(Overloaded{
      [&](const AddView& c) { d.views.push_back(c.view); },
      [&](const RemoveView& c) {
        d.views.erase(d.views.begin() + c.view);
        for (View& v : d.views)
          for (Stroke& s : v.strokes) {
            std::erase_if(s.depths, [&](const DepthOverride& o) { return o.view == c.view; });
            for (DepthOverride& o : s.depths)
              if (o.view > c.view) --o.view;
          }
        fix_surfaces(d, [&](const StrokeRef& r) { return r.view == c.view; },
                     [&](StrokeRef& r) { if (r.view > c.view) --r.view; });
      },
      [&](const SetViewPhoto& c) { d.views[c.view].photo = c.photo; },
      [&](const SetViewSide& c) {
        d.views[c.view].side = c.side;
        d.views[c.view].yaw = c.yaw;
      },
      [&](const SetAlignment& c) { d.views[c.view].alignment = c.alignment; },
      [&](const SetViewMask& c) { d.views[c.view].mask = c.mask; },
      [&](const SetViewPhotoWeight& c) { d.views[c.view].photo_weight = c.weight; },
      [&](const AddStrokes& c) {
        auto& strokes = d.views[c.view].strokes;
        strokes.insert(strokes.end(), c.strokes.begin(), c.strokes.end());
        d.surfaces.insert(d.surfaces.end(), c.surfaces.begin(), c.surfaces.end());
      },
      [&](const AddStroke& c) {
        auto& strokes = d.views[c.view].strokes;
        const int at = c.index < 0 ? static_cast<int>(strokes.size()) : c.index;
        strokes.insert(strokes.begin() + at, c.stroke);
        fix_surfaces(d, [](const StrokeRef&) { return false; },
                     [&](StrokeRef& r) { if (r.view == c.view && r.stroke >= at) ++r.stroke; });
      },
      [&](const RemoveStroke& c) {
        auto& strokes = d.views[c.view].strokes;
        strokes.erase(strokes.begin() + c.stroke);
        fix_surfaces(d,
                     [&](const StrokeRef& r) { return r.view == c.view && r.stroke == c.stroke; },
                     [&](StrokeRef& r) { if (r.view == c.view && r.stroke > c.stroke) --r.stroke; });
      },
      [&](const SetStrokePoints& c) {
        Stroke& s = d.views[c.view].strokes[c.stroke];
        s.points = c.points;
        auto& depths = s.depths;
        const int n = static_cast<int>(c.points.size());
        switch (c.edit) {
          case PointEdit::Move: break;
          case PointEdit::Replace:
            std::erase_if(depths, [&](const DepthOverride& o) { return o.point >= n; });
            break;
          case PointEdit::Insert:
            for (DepthOverride& o : depths)
              if (o.point >= c.point) ++o.point;
            break;
          case PointEdit::Delete:
            std::erase_if(depths, [&](const DepthOverride& o) { return o.point == c.point; });
            for (DepthOverride& o : depths)
              if (o.point > c.point) --o.point;
            break;
        }
      },
      [&](const SetStrokeKind& c) { d.views[c.view].strokes[c.stroke].kind = c.kind; },
      [&](const SetStrokeSnap& c) { d.views[c.view].strokes[c.stroke].snap = c.snap; },
      [&](const SetPointDepth& c) {
        auto& depths = d.views[c.view].strokes[c.stroke].depths;
        auto it = std::find_if(depths.begin(), depths.end(),
                               [&](const DepthOverride& o) { return o.point >= c.point; });
        const bool exists = it != depths.end() && it->point == c.point;
        if (!c.depth) {
          if (exists) depths.erase(it);
        } else if (exists) {
          it->view = c.set_in_view;
          it->depth = *c.depth;
        } else {
          depths.insert(it, DepthOverride{c.point, c.set_in_view, *c.depth, {}});
        }
      },
      [&](const AddSurface& c) { d.surfaces.push_back(c.surface); },
      [&](const RemoveSurface& c) { d.surfaces.erase(d.surfaces.begin() + c.surface); },
      [&](const SetSurface& c) { d.surfaces[c.surface] = c.value; },
      [&](const AddTemplate& c) { d.templates.push_back(c.value); },
      [&](const SetTemplateTransform& c) { d.templates[c.template_index].transform = c.transform; },
      [&](const SetTemplateParams& c) { d.templates[c.template_index].params = c.params; },
      [&](const RemoveTemplate& c) { d.templates.erase(d.templates.begin() + c.template_index); },
      [&](const SetHead& c) { d.head = c.head; },
      [&](const SetVolumeSettings& c) {
        d.volume.cell_size = c.cell_size;
        d.volume.bounds = c.bounds;
      },
      [&](const AddVolumeEdit& c) { d.volume.edits.push_back(c.edit); },
      [&](const SetHull& c) { d.volume.hull = c.hull; },
      [&](const AddStylingStep& c) {
        const int at = c.index < 0 ? static_cast<int>(d.styling.size()) : c.index;
        d.styling.insert(d.styling.begin() + at, c.step);
      },
      [&](const RemoveStylingStep& c) { d.styling.erase(d.styling.begin() + c.step); },
      [&](const SetStylingStep& c) { d.styling[c.step] = c.value; },
      [&](const MoveStylingStep& c) {
        StylingStep s = std::move(d.styling[c.from]);
        d.styling.erase(d.styling.begin() + c.from);
        d.styling.insert(d.styling.begin() + c.to, std::move(s));
      },
      [&](const SetParameters& c) {
        std::visit(Overloaded{
            [&](const ImagingParams& p) { d.parameters.imaging = p; },
            [&](const FieldParams& p) { d.parameters.field = p; },
            [&](const GrowthParams& p) { d.parameters.growth = p; },
            [&](const RenderParams& p) { d.parameters.render = p; },
        }, c.params);
      },
      [&](const SetParameter& c) { (void)set_param(d, c.path, c.value); },
      [&](const SetSeeds& c) { d.seeds = c.seeds; },
      [&](const SetName& c) { d.name = c.name; },
      [&](const SetTies& c) { d.ties = c.ties; },
  }, command);
}

/// Applies with full checks; on success fills the before/after snapshots.
Status apply_impl(Document& doc, const Command& command, detail::Snapshot* r_before,
                  detail::Snapshot* r_after) {
  COIF_TRY(check(doc, command));
  const Touch t = touched(command);
  detail::Snapshot before = capture(doc, t);
  mutate(doc, command);
  // One rule set for files and edits: the edited document must be one the loader accepts.
  if (Status s = validate(doc); !s) {
    restore(doc, before);
    return s;
  }
  if (r_after) *r_after = capture(doc, t);
  if (r_before) *r_before = std::move(before);
  return {};
}

// ---------------------------------------------------------------------------------------------
// Labels.

std::string view_name(const Document& d, int v) {
  if (v < 0 || static_cast<std::size_t>(v) >= d.views.size()) return fmt::format("view {}", v + 1);
  const ViewSide side = d.views[v].side;
  const auto same = std::count_if(d.views.begin(), d.views.end(),
                                  [&](const View& x) { return x.side == side; });
  if (same == 1 && side != ViewSide::Other) return fmt::format("the {} view", to_string(side));
  return fmt::format("view {} ({})", v + 1, to_string(side));
}

std::string stroke_name(const Document& d, int v, int s) {
  return fmt::format("stroke {} of {}", s + 1, view_name(d, v));
}

std::string template_name(const Document& d, int i) {
  if (i >= 0 && static_cast<std::size_t>(i) < d.templates.size())
    return fmt::format("template {} ({})", i + 1, d.templates[i].name);
  return fmt::format("template {}", i + 1);
}

std::string step_name(const Document& d, int i) {
  if (i >= 0 && static_cast<std::size_t>(i) < d.styling.size())
    return fmt::format("styling step {} ({})", i + 1, d.styling[i].tool);
  return fmt::format("styling step {}", i + 1);
}

std::string stage_params_name(const StageParams& p) {
  static constexpr const char* kNames[] = {"imaging", "field", "growth", "render"};
  return kNames[p.index()];
}

std::string words(std::string_view op) {
  std::string s(op);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

}  // namespace

std::string describe(const Command& command, const Document& d) {
  return std::visit(Overloaded{
      [&](const AddView& c) { return fmt::format("Add a {} view", to_string(c.view.side)); },
      [&](const RemoveView& c) { return "Remove " + view_name(d, c.view); },
      [&](const SetViewPhoto& c) { return "Change the photo of " + view_name(d, c.view); },
      [&](const SetViewSide& c) {
        return fmt::format("Make {} a {} view", view_name(d, c.view), to_string(c.side));
      },
      [&](const SetAlignment& c) { return "Align " + view_name(d, c.view); },
      [&](const SetViewMask& c) { return "Edit the hair mask of " + view_name(d, c.view); },
      [&](const SetViewPhotoWeight& c) { return "Set the photo weight of " + view_name(d, c.view); },
      [&](const AddStrokes& c) {
        return fmt::format("Add {} suggested stroke{} to {}", c.strokes.size(),
                           c.strokes.size() == 1 ? "" : "s", view_name(d, c.view));
      },
      [&](const AddStroke& c) { return "Add a stroke to " + view_name(d, c.view); },
      [&](const RemoveStroke& c) { return "Remove " + stroke_name(d, c.view, c.stroke); },
      [&](const SetStrokePoints& c) {
        const std::string s = stroke_name(d, c.view, c.stroke);
        switch (c.edit) {
          case PointEdit::Move: return fmt::format("Move point {} of {}", c.point + 1, s);
          case PointEdit::Insert: return fmt::format("Insert point {} in {}", c.point + 1, s);
          case PointEdit::Delete: return fmt::format("Delete point {} of {}", c.point + 1, s);
          case PointEdit::Replace: break;
        }
        return "Redraw " + s;
      },
      [&](const SetStrokeKind& c) {
        return fmt::format("Make {} {}", stroke_name(d, c.view, c.stroke), to_string(c.kind));
      },
      [&](const SetStrokeSnap& c) {
        return fmt::format("Turn snapping {} for {}", c.snap ? "on" : "off",
                           stroke_name(d, c.view, c.stroke));
      },
      [&](const SetPointDepth& c) {
        return fmt::format("{} the depth of point {} of {}", c.depth ? "Set" : "Clear",
                           c.point + 1, stroke_name(d, c.view, c.stroke));
      },
      [&](const AddSurface&) { return std::string("Add a guide surface"); },
      [&](const RemoveSurface& c) { return fmt::format("Remove guide surface {}", c.surface + 1); },
      [&](const SetSurface& c) { return fmt::format("Edit guide surface {}", c.surface + 1); },
      [&](const AddTemplate& c) { return fmt::format("Add a {} template", c.value.name); },
      [&](const SetTemplateTransform& c) { return "Transform " + template_name(d, c.template_index); },
      [&](const SetTemplateParams& c) { return "Edit " + template_name(d, c.template_index); },
      [&](const RemoveTemplate& c) { return "Remove " + template_name(d, c.template_index); },
      [&](const SetHead&) { return std::string("Change the head"); },
      [&](const SetVolumeSettings&) { return std::string("Change the volume settings"); },
      [&](const AddVolumeEdit& c) { return "Volume: " + words(to_string(c.edit.op)); },
      [&](const SetHull& c) {
        return std::string(c.hull.enabled ? "Change the visual hull" : "Turn the visual hull off");
      },
      [&](const AddStylingStep& c) { return fmt::format("Add a {} step", c.step.tool); },
      [&](const RemoveStylingStep& c) { return "Remove " + step_name(d, c.step); },
      [&](const SetStylingStep& c) { return "Edit " + step_name(d, c.step); },
      [&](const MoveStylingStep& c) {
        return fmt::format("Move {} to position {}", step_name(d, c.from), c.to + 1);
      },
      [&](const SetParameters& c) {
        return fmt::format("Change the {} parameters", stage_params_name(c.params));
      },
      [&](const SetParameter& c) {
        return fmt::format("Set {} to {}", c.path, format_value(c.value));
      },
      [&](const SetSeeds&) { return std::string("Change the seeds"); },
      [&](const SetName&) { return std::string("Rename the project"); },
      [&](const SetTies&) { return std::string("Edit the ties"); },
  }, command);
}

std::string merge_key(const Command& command) {
  return std::visit(Overloaded{
      [](const SetStrokePoints& c) {
        return c.edit == PointEdit::Move
                   ? fmt::format("move-point/{}/{}/{}", c.view, c.stroke, c.point)
                   : std::string();
      },
      [](const SetAlignment& c) { return fmt::format("alignment/{}", c.view); },
      // A brush stroke grows while dragged; the app seals on release, so one stroke = one step.
      [](const SetViewMask& c) { return fmt::format("mask/{}", c.view); },
      [](const SetViewPhotoWeight& c) { return fmt::format("photo-weight/{}", c.view); },
      [](const SetPointDepth& c) {
        return c.depth ? fmt::format("depth/{}/{}/{}", c.view, c.stroke, c.point) : std::string();
      },
      [](const SetTemplateTransform& c) { return fmt::format("template-transform/{}", c.template_index); },
      [](const SetTemplateParams& c) { return fmt::format("template-params/{}", c.template_index); },
      [](const SetSurface& c) { return fmt::format("surface/{}", c.surface); },
      [](const SetStylingStep& c) { return fmt::format("styling-step/{}", c.step); },
      [](const SetVolumeSettings&) { return std::string("volume-settings"); },
      [](const SetHull&) { return std::string("hull"); },
      [](const SetParameters& c) { return "parameters/" + stage_params_name(c.params); },
      [](const SetName&) { return std::string("name"); },
      [](const SetTies&) { return std::string("ties"); },
      [](const SetParameter& c) { return "parameter/" + c.path; },
      [](const auto&) { return std::string(); },
  }, command);
}

Status apply_command(Document& doc, const Command& command) {
  Status s = apply_impl(doc, command, nullptr, nullptr);
  if (!s) s.error().prepend(describe(command, doc));
  return s;
}

// ---------------------------------------------------------------------------------------------

History::History(std::size_t max_steps) : max_steps_(std::max<std::size_t>(1, max_steps)) {}

Status History::apply(Document& doc, Command command) {
  std::string label = describe(command, doc);
  detail::Snapshot before, after;
  if (Status s = apply_impl(doc, command, &before, &after); !s) {
    s.error().prepend(label);
    return s;
  }
  if (cursor_ < steps_.size()) {  // a new edit after undo: the redo steps are gone
    if (clean_ && *clean_ > cursor_) clean_.reset();
    steps_.resize(cursor_);
  }
  std::string key = merge_key(command);
  const StageMask dirty = dirty_stages(command);
  // Never merge into the saved step: the saved state must stay reachable by undo.
  const bool merge = !sealed_ && !key.empty() && cursor_ > 0 &&
                     steps_[cursor_ - 1].merge_key == key && !(clean_ && *clean_ == cursor_);
  if (merge) {
    Step& top = steps_[cursor_ - 1];
    top.command = std::move(command);
    top.label = std::move(label);
    top.dirty |= dirty;
    top.after = std::move(after);
  } else {
    steps_.push_back(Step{std::move(command), std::move(label), std::move(key), dirty,
                          std::move(before), std::move(after)});
    ++cursor_;
    if (steps_.size() > max_steps_) {
      steps_.erase(steps_.begin());
      --cursor_;
      if (clean_) {
        if (*clean_ == 0) clean_.reset();
        else --*clean_;
      }
    }
  }
  sealed_ = false;
  return {};
}

StageMask History::undo(Document& doc) {
  if (!can_undo()) return 0;
  --cursor_;
  restore(doc, steps_[cursor_].before);
  sealed_ = true;
  return steps_[cursor_].dirty;
}

StageMask History::redo(Document& doc) {
  if (!can_redo()) return 0;
  restore(doc, steps_[cursor_].after);
  ++cursor_;
  sealed_ = true;
  return steps_[cursor_ - 1].dirty;
}

std::string History::undo_label() const { return can_undo() ? steps_[cursor_ - 1].label : ""; }
std::string History::redo_label() const { return can_redo() ? steps_[cursor_].label : ""; }

void History::mark_clean() {
  clean_ = cursor_;
  sealed_ = true;
}

void History::clear() {
  steps_.clear();
  cursor_ = 0;
  clean_ = 0;
  sealed_ = true;
}

}  // namespace coif::project
