#include "coif/sketch/suggest_view.h"

#include <fmt/format.h>

#include "coif/sketch/alignment.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/stroke_spline.h"
#include "coif/sketch/view_frame.h"

namespace coif::sketch {
namespace {

// The artist's partner spacing on the suite's photos (fidelity/trace.h pairs strokes 1-4 cm
// apart); in the middle of that range a surface stays on the hair's layer.
constexpr double kPartnerGapCm = 1.5;

bool has_placement(const project::Alignment& a) {
  const project::Alignment identity;
  return !a.landmarks.empty() || a.scale != identity.scale || a.rotation != identity.rotation ||
         a.translation != identity.translation;
}

}  // namespace

Result<ViewSuggestion> suggest_view_strokes(const project::Document& doc, std::size_t view,
                                            const head::HeadModel* head,
                                            const imaging::HairMask* mask,
                                            const imaging::OrientationField* field,
                                            SuggestOptions options) {
  if (view >= doc.views.size())
    return bad_input(fmt::format("suggest: view {} does not exist; the project has {} view(s)",
                                 view, doc.views.size()));
  const project::View& v = doc.views[view];
  const std::string name = fmt::format("views[{}] ({})", view, v.photo);
  auto fail = [&](Error e) { return e.prepend(name); };

  auto fit = resolve_alignment(v.alignment, fmt::format("views[{}].alignment", view));
  if (!fit) return fit.error();
  const project::Alignment& a = fit->alignment;

  std::optional<imaging::Image> photo;
  auto load_photo = [&]() -> Status {
    if (photo) return {};
    auto img = load_view_photo(doc, view);
    if (!img) return img.error();
    photo = std::move(*img);
    return {};
  };
  std::optional<imaging::OrientationField> own_field;
  if (field == nullptr || field->empty()) {
    if (auto st = load_photo(); !st) return st.error();
    auto f = imaging::compute_photo_orientation_field(*photo,
                                                      orientation_params(doc.parameters.imaging));
    if (!f) return fail(f.error());
    own_field = std::move(*f);
    field = &*own_field;
  }

  ViewSuggestion out;
  out.view = view;
  std::optional<imaging::HairMask> own_mask;
  if (mask != nullptr && mask->width == field->width && mask->height == field->height &&
      imaging::mask_problem(*mask).empty()) {
    out.mask_source = "the hull's hair mask";
  } else {
    if (auto st = load_photo(); !st) return st.error();
    auto m = imaging::texture_hair_region(*photo, *field);
    if (!m) return fail(m.error());
    own_mask = std::move(*m);
    mask = &*own_mask;
    out.mask_source = "the photo's texture region";
  }

  SuggestInput in;
  in.field = field;
  in.mask = mask->pixels;
  in.down = photo_down(a);
  if (head != nullptr) {
    const glm::dvec3 c = to_view(view_frame(v), head->scalp_center());
    in.scalp_px = project::head_to_photo(a, {c.x, c.y});
  }
  if (options.partner_gap_px <= 0 && has_placement(v.alignment) && a.scale > 0)
    options.partner_gap_px = kPartnerGapCm / a.scale;
  auto r = suggest_strokes(in, options);
  if (!r) return fail(r.error());
  out.result = std::move(*r);
  return out;
}

project::AddStrokes suggestion_command(const project::Document& doc,
                                       const ViewSuggestion& s) {
  project::AddStrokes c;
  c.view = int(s.view);
  const int first = s.view < doc.views.size() ? int(doc.views[s.view].strokes.size()) : 0;
  for (const SuggestedStroke& st : s.result.strokes) c.strokes.push_back(st.stroke);
  for (const std::vector<int>& g : s.result.groups) {
    if (g.size() < 2) continue;  // a lone stroke weaves no surface
    project::Surface surface;
    surface.samples = 24;
    for (int i : g) surface.strokes.push_back(project::StrokeRef{c.view, first + i, {}});
    c.surfaces.push_back(std::move(surface));
  }
  return c;
}

}  // namespace coif::sketch
