#include "coif/sketch/suggest_view.h"

#include <algorithm>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/sketch/alignment.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/stroke_spline.h"
#include "coif/sketch/view_frame.h"

namespace coif::sketch {
namespace {

// The artist's partner spacing on the suite's photos (fidelity/trace.h pairs strokes 1-4 cm
// apart); in the middle of that range a surface stays on the hair's layer.
constexpr double kPartnerGapCm = 1.5;
// Samples per stroke of the guide surfaces suggestion_command makes (as the suite's traced ones).
constexpr int kSurfaceSamples = 24;

bool has_placement(const project::Alignment& a) {
  const project::Alignment identity;
  return !a.landmarks.empty() || a.scale != identity.scale || a.rotation != identity.rotation ||
         a.translation != identity.translation;
}

// The weave's crossing test (surfaces/weave.cpp) on two lifted neighbours: matched by arc
// length, the normal of their common direction and gap must not turn over; a pair lifted to
// different depths can cross in 3D though side by side in the photo.
bool weaves(const Spline3& a, const Spline3& b, int samples) {
  const ArcSamples<glm::dvec3> ra = sample_by_arc_length(a, samples);
  const ArcSamples<glm::dvec3> rb = sample_by_arc_length(b, samples);
  glm::dvec3 prev(0.0);
  for (int j = 0; j < samples; ++j) {
    const glm::dvec3 gap = rb.points[std::size_t(j)] - ra.points[std::size_t(j)];
    if (glm::length(gap) < 0.05) return false;  // they touch
    const glm::dvec3 n = glm::cross(ra.tangents[std::size_t(j)] + rb.tangents[std::size_t(j)], gap);
    if (glm::length(n) <= 1e-6 * glm::length(gap)) continue;
    if (glm::length(prev) > 0 && glm::dot(glm::normalize(n), prev) < -0.5) return false;
    prev = glm::normalize(n);
  }
  return true;
}

// Which of the suggestion's groups would weave once lifted as the sketch stage lifts them.
Result<std::vector<bool>> groups_that_weave(const project::Document& doc, std::size_t view,
                                            const head::HeadModel& head,
                                            const imaging::OrientationField& field,
                                            const SuggestResult& r) {
  project::Document trial = doc;
  const std::size_t first = trial.views[view].strokes.size();
  for (const SuggestedStroke& st : r.strokes) trial.views[view].strokes.push_back(st.stroke);
  auto vs = build_view_sketch(trial, view, head, &field, sketch_options(trial));
  if (!vs) return vs.error();
  std::vector<bool> ok(r.groups.size(), true);
  for (std::size_t g = 0; g < r.groups.size(); ++g)
    for (std::size_t i = 1; i < r.groups[g].size(); ++i) {
      const Spline3& a = vs->strokes[first + std::size_t(r.groups[g][i - 1])].lifted.curve;
      const Spline3& b = vs->strokes[first + std::size_t(r.groups[g][i])].lifted.curve;
      if (!weaves(a, b, kSurfaceSamples)) ok[g] = false;
    }
  return ok;
}

// Keeps the groups that weave, in order, up to `count` strokes.
SuggestResult keep_groups(const SuggestResult& r, const std::vector<bool>& ok, int count) {
  SuggestResult out = r;
  out.strokes.clear();
  out.groups.clear();
  for (std::size_t g = 0; g < r.groups.size(); ++g) {
    if (!ok[g]) continue;
    if (int(out.strokes.size() + r.groups[g].size()) > count) continue;
    std::vector<int> group;
    for (int i : r.groups[g]) {
      group.push_back(int(out.strokes.size()));
      out.strokes.push_back(r.strokes[std::size_t(i)]);
    }
    out.groups.push_back(std::move(group));
  }
  return out;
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
  // Groups whose strokes would cross once lifted are dropped and more are asked for (the same
  // parity, so an odd k still ends with its group of three), a few times.
  const int k = options.count;
  for (int round = 0; head != nullptr && round < 4; ++round) {
    auto ok = groups_that_weave(doc, view, *head, *field, *r);
    if (!ok) return fail(ok.error());
    const int failed = int(std::count(ok->begin(), ok->end(), false));
    SuggestResult kept = keep_groups(*r, *ok, k);
    if (failed == 0 || int(kept.strokes.size()) >= k || round == 3 ||
        int(r->strokes.size()) < options.count) {
      out.dropped_groups += failed;
      r = std::move(kept);
      break;
    }
    options.count += 2 * failed + 2;
    auto more = suggest_strokes(in, options);
    if (!more) return fail(more.error());
    r = std::move(more);
  }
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
    surface.samples = kSurfaceSamples;
    for (int i : g) surface.strokes.push_back(project::StrokeRef{c.view, first + i, {}});
    c.surfaces.push_back(std::move(surface));
  }
  return c;
}

}  // namespace coif::sketch
