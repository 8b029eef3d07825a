#include "coif/sketch/sketch.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace coif::sketch {

Result<head::HeadModel> load_project_head(const project::Document& doc) {
  if (doc.head.kind == project::HeadKind::Canonical) return head::HeadModel::canonical();
  head::ScalpSpec spec;
  spec.vertices = doc.head.scalp.vertices;
  spec.uv_range = doc.head.scalp.uv_range;
  auto model = head::HeadModel::load(project::resolve_path(doc, doc.head.mesh), spec);
  if (!model) model.error().prepend("head.mesh");
  return model;
}

bool view_needs_field(const project::View& view) {
  for (const auto& s : view.strokes)
    if (stroke_needs_field(s)) return true;
  return false;
}

Result<imaging::Image> load_view_photo(const project::Document& doc, std::size_t view) {
  if (view >= doc.views.size())
    return bad_input(fmt::format("view {} does not exist; the project has {} view(s)", view,
                                 doc.views.size()));
  auto img = imaging::load_image(project::resolve_path(doc, doc.views[view].photo));
  if (!img) img.error().prepend(fmt::format("views[{}].photo", view));
  return img;
}

Result<std::vector<imaging::OrientationField>> compute_view_fields(const project::Document& doc,
                                                                   Progress& progress) {
  std::vector<imaging::OrientationField> fields(doc.views.size());
  const auto params = orientation_params(doc.parameters.imaging);
  for (std::size_t v = 0; v < doc.views.size(); ++v) {
    if (progress.cancelled()) return cancelled();
    if (!view_needs_field(doc.views[v])) continue;
    auto photo = load_view_photo(doc, v);
    if (!photo) return photo.error();
    auto field = imaging::compute_photo_orientation_field(*photo, params);
    if (!field) {
      field.error().prepend(fmt::format("views[{}]", v));
      return field.error();
    }
    fields[v] = std::move(*field);
  }
  return fields;
}

SketchOptions sketch_options(const project::Document& doc) {
  SketchOptions o;
  o.lift.thickness = doc.parameters.sketch.thickness;
  return o;
}

std::optional<double> stroke_crossing_depth(const Sketch& sketch, std::size_t skip_view,
                                            const ViewFrame& a, glm::dvec2 uv,
                                            double tolerance_cm) {
  std::optional<double> best;
  double best_miss = tolerance_cm;
  for (std::size_t vb = 0; vb < sketch.views.size(); ++vb) {
    if (vb == skip_view) continue;
    const ViewFrame& b = sketch.views[vb].frame;
    // The ray p(d) = uv.x right_a + uv.y up_a + d toward_a seen in view b: its u_b changes
    // with d at rate toward_a . right_b; a view looking nearly along the ray sees a point.
    const double rate = glm::dot(a.toward, b.right);
    if (std::abs(rate) < 0.5) continue;
    const glm::dvec3 o = to_world(a, uv, 0.0);
    for (const SketchedStroke& s : sketch.views[vb].strokes) {
      // The lifted curve, finely sampled; a segment that spans the ray's height in view b
      // crosses the ray's image there (every view shares +y, so the image is that level).
      const std::vector<glm::dvec3> pts = sample_by_parameter(s.lifted.curve, 8);
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double h0 = glm::dot(pts[i] - o, a.up), h1 = glm::dot(pts[i + 1] - o, a.up);
        if ((h0 > 0) == (h1 > 0) || h0 == h1) continue;
        const glm::dvec3 q = pts[i] + (h0 / (h0 - h1)) * (pts[i + 1] - pts[i]);
        // The depth along a where the ray meets q's line of sight in view b, and how far the
        // stroke's own lifted point passes from the ray across it.
        const double d = glm::dot(q - o, b.right) / rate;
        const double miss = std::abs(glm::dot(q - o, a.right));
        if (miss < best_miss) best_miss = miss, best = d + glm::dot(o, a.toward);
      }
    }
  }
  return best;
}

Result<ViewSketch> build_view_sketch(const project::Document& doc, std::size_t vi,
                                     const head::HeadModel& head,
                                     const imaging::OrientationField* field,
                                     const SketchOptions& options) {
  if (vi >= doc.views.size())
    return bad_input(fmt::format("view {} does not exist; the project has {} view(s)", vi,
                                 doc.views.size()));
  const project::View& view = doc.views[vi];
  const std::string vp = fmt::format("views[{}]", vi);
  ViewSketch out;
  out.frame = view_frame(view);
  auto fit = resolve_alignment(view.alignment, vp + ".alignment");
  if (!fit) return fit.error();
  out.alignment = *fit;
  const project::Alignment& a = out.alignment.alignment;
  // Snapping's steps and reach are in analysis pixels (imaging::kAnalysisSize), like the field.
  SketchOptions scaled = options;
  if (field != nullptr && !field->empty()) {
    const double k = imaging::analysis_scale(field->width, field->height);
    scaled.spline.snap.trace_step *= k;
    scaled.spline.snap.max_step *= k;
    scaled.spline.snap.max_distance *= k;
  }
  for (std::size_t si = 0; si < view.strokes.size(); ++si) {
    const project::Stroke& stroke = view.strokes[si];
    const std::string where = fmt::format("{}.strokes[{}]", vp, si);
    SketchedStroke s;
    auto spline = build_stroke_spline(stroke, field, scaled.spline, where);
    if (!spline) return spline.error();
    s.photo = std::move(*spline);
    // A similarity is affine, so the Hermite curve of the mapped knots and tangents is exactly
    // the mapped curve.
    s.head_view.points.reserve(s.photo.curve.points.size());
    for (const auto& p : s.photo.curve.points) s.head_view.points.push_back(project::photo_to_head(a, p));
    for (const auto& m : s.photo.curve.out_tangents)
      s.head_view.out_tangents.push_back(photo_to_head_direction(a, m));
    for (const auto& m : s.photo.curve.in_tangents)
      s.head_view.in_tangents.push_back(photo_to_head_direction(a, m));
    LiftOptions lift = options.lift;
    if (vi < options.hair.size()) lift.hair = options.hair[vi];
    auto lifted = lift_spline(s.head_view, out.frame, head, stroke.depths, s.photo.source_index,
                              lift, where);
    if (!lifted) return lifted.error();
    s.lifted = std::move(*lifted);
    out.strokes.push_back(std::move(s));
  }
  return out;
}

Result<Sketch> build_sketch(const project::Document& doc, const head::HeadModel& head,
                            std::span<const imaging::OrientationField> fields,
                            const SketchOptions& options) {
  Sketch out;
  for (std::size_t v = 0; v < doc.views.size(); ++v) {
    const imaging::OrientationField* f = v < fields.size() && !fields[v].empty() ? &fields[v] : nullptr;
    auto vs = build_view_sketch(doc, v, head, f, options);
    if (!vs) return vs.error();
    out.views.push_back(std::move(*vs));
  }
  if (!options.cross_views || out.views.size() < 2) return out;
  // Second pass: points the head and the hull could not place take the depth of another
  // view's stroke crossing their ray, as that view lifted it in the first pass (a stroke
  // placed by its own head or hull is the evidence; the first pass is kept for reading, so
  // the order of the views does not matter).
  const Sketch first = out;
  for (std::size_t v = 0; v < out.views.size(); ++v) {
    ViewSketch& vs = out.views[v];
    for (std::size_t si = 0; si < vs.strokes.size(); ++si) {
      SketchedStroke& s = vs.strokes[si];
      const bool guessed = std::any_of(s.lifted.source.begin(), s.lifted.source.end(), [](DepthSource d) {
        return d == DepthSource::Interpolated || d == DepthSource::Plane;
      });
      if (!guessed) continue;
      LiftOptions lift = options.lift;
      if (v < options.hair.size()) lift.hair = options.hair[v];
      const ViewFrame frame = vs.frame;
      lift.strokes = [&first, v, frame](glm::dvec2 uv) {
        return stroke_crossing_depth(first, v, frame, uv);
      };
      const std::string where = fmt::format("views[{}].strokes[{}]", v, si);
      auto lifted = lift_spline(s.head_view, frame, head, doc.views[v].strokes[si].depths,
                                s.photo.source_index, lift, where);
      if (!lifted) return lifted.error();
      s.lifted = std::move(*lifted);
    }
  }
  return out;
}

}  // namespace coif::sketch
