#include "coif/tools/stroke_tool.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "coif/sketch/spline.h"
#include "coif/sketch/view_frame.h"

namespace coif::tools {

using project::Command;
using project::Document;
using project::StrokeRef;

namespace {

bool valid_stroke(const Document& d, int view, int stroke) {
  return view >= 0 && view < static_cast<int>(d.views.size()) && stroke >= 0 &&
         stroke < static_cast<int>(d.views[view].strokes.size());
}

std::vector<glm::dvec2> to_screen(const Document& d, const PhotoViewContext& c, int stroke) {
  const project::View& v = d.views[c.view];
  std::vector<glm::dvec2> out;
  out.reserve(v.strokes[stroke].points.size());
  for (const glm::dvec2& p : v.strokes[stroke].points)
    out.push_back(photo_to_screen(c.view2d, c.viewport, v.alignment, p));
  return out;
}

project::SplineKind toggled(project::SplineKind k) {
  return k == project::SplineKind::Hermite ? project::SplineKind::CatmullRom
                                           : project::SplineKind::Hermite;
}

}  // namespace

CurvePick pick_curve(std::span<const glm::dvec2> pts, glm::dvec2 s) {
  CurvePick best;
  if (pts.size() < 2) return best;
  bool distinct = true;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    distinct = distinct && glm::length(pts[i + 1] - pts[i]) > 1e-9;
  constexpr int kPerSegment = 16;
  std::vector<glm::dvec2> samples;
  if (distinct) {
    samples = sketch::sample_by_parameter(sketch::catmull_rom<glm::dvec2>(pts), kPerSegment);
  } else {  // a zero-length segment has no Catmull-Rom shape: pick the control polygon
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      for (int k = 0; k < kPerSegment; ++k)
        samples.push_back(glm::mix(pts[i], pts[i + 1], double(k) / kPerSegment));
    samples.push_back(pts.back());
  }
  for (std::size_t j = 0; j + 1 < samples.size(); ++j) {
    double t = 0.0;
    const double dist = distance_to_segment(s, samples[j], samples[j + 1], &t);
    if (dist < best.distance_px) {
      best.distance_px = dist;
      best.segment = static_cast<int>(j / kPerSegment);
      best.closest_px = glm::mix(samples[j], samples[j + 1], t);
    }
  }
  return best;
}

std::vector<int> order_across(std::span<const std::vector<glm::dvec3>> lines) {
  const std::size_t n = lines.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n < 2) return order;
  // Mean direction, each stroke flipped to agree with the first (users draw either way).
  glm::dvec3 first(0.0), dir(0.0);
  std::vector<glm::dvec3> centroid(n, glm::dvec3(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    const auto& l = lines[i];
    if (l.empty()) continue;
    glm::dvec3 d = l.back() - l.front();
    if (glm::length(d) > 0.0) d = glm::normalize(d);
    if (i == 0) first = d;
    dir += glm::dot(d, first) < 0.0 ? -d : d;
    // Arc-length centroid, so unevenly spaced clicks do not pull the position.
    double total = 0.0;
    glm::dvec3 acc(0.0);
    for (std::size_t k = 0; k + 1 < l.size(); ++k) {
      const double len = glm::length(l[k + 1] - l[k]);
      acc += len * 0.5 * (l[k] + l[k + 1]);
      total += len;
    }
    centroid[i] = total > 0.0 ? acc / total : l.front();
  }
  dir = glm::length(dir) > 1e-12 ? glm::normalize(dir) : glm::dvec3(0.0);
  glm::dvec3 mean(0.0);
  for (const auto& c : centroid) mean += c;
  mean /= double(n);
  std::vector<glm::dvec3> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 r = centroid[i] - mean;
    q[i] = r - glm::dot(r, dir) * dir;
  }
  // Principal axis of the projected positions (power iteration on their scatter matrix).
  glm::dvec3 axis = *std::max_element(q.begin(), q.end(), [](const auto& a, const auto& b) {
    return glm::length(a) < glm::length(b);
  });
  if (glm::length(axis) < 1e-12) return order;
  axis = glm::normalize(axis);
  for (int it = 0; it < 50; ++it) {
    glm::dvec3 next(0.0);
    for (const auto& v : q) next += glm::dot(v, axis) * v;
    if (glm::length(next) < 1e-15) break;
    axis = glm::normalize(next);
  }
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(axis[k]) > std::abs(axis[big]) + 1e-9) big = k;
  if (axis[big] < 0.0) axis = -axis;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return glm::dot(q[a], axis) < glm::dot(q[b], axis);
  });
  return order;
}

std::optional<StrokeRef> StrokeTool::active_stroke() const {
  if (active_stroke_ < 0) return std::nullopt;
  StrokeRef r;
  r.view = active_view_;
  r.stroke = active_stroke_;
  return r;
}

void StrokeTool::finish() {
  active_view_ = active_stroke_ = -1;
  pending_.reset();
  pending_view_ = -1;
  if (drag_ && drag_->target.point < 0) drag_.reset();
}

void StrokeTool::clear_selection() {
  selected_.clear();
  selected_point_.reset();
}

void StrokeTool::sync(const Document& d) {
  // Undo, redo or another tool may have changed the document since the last event.
  if (active_stroke_ >= 0 && !valid_stroke(d, active_view_, active_stroke_))
    active_view_ = active_stroke_ = -1;
  if (selected_point_) {
    const PointRef& p = *selected_point_;
    if (!valid_stroke(d, p.view, p.stroke) || p.point < 0 ||
        p.point >= static_cast<int>(d.views[p.view].strokes[p.stroke].points.size()))
      selected_point_.reset();
  }
  std::erase_if(selected_, [&](const StrokeRef& r) { return !valid_stroke(d, r.view, r.stroke); });
  if (pending_ && (pending_view_ < 0 || pending_view_ >= static_cast<int>(d.views.size())))
    pending_.reset();
  if (drag_ && drag_->target.point >= 0) {
    const PointRef& p = drag_->target;
    if (!valid_stroke(d, p.view, p.stroke) ||
        p.point >= static_cast<int>(d.views[p.view].strokes[p.stroke].points.size()))
      drag_.reset();
  }
}

void StrokeTool::select_stroke(StrokeRef ref, bool add, bool toggle) {
  auto it = std::find_if(selected_.begin(), selected_.end(), [&](const StrokeRef& r) {
    return r.view == ref.view && r.stroke == ref.stroke;
  });
  if (!add) {
    selected_.clear();
    selected_.push_back(ref);
    return;
  }
  if (it == selected_.end())
    selected_.push_back(ref);
  else if (toggle)
    selected_.erase(it);
}

void StrokeTool::forget_stroke(int view, int stroke) {
  // The stroke is removed: later strokes of the view shift down by one.
  if (active_view_ == view) {
    if (active_stroke_ == stroke) active_view_ = active_stroke_ = -1;
    else if (active_stroke_ > stroke) --active_stroke_;
  }
  std::erase_if(selected_, [&](const StrokeRef& r) { return r.view == view && r.stroke == stroke; });
  for (StrokeRef& r : selected_)
    if (r.view == view && r.stroke > stroke) --r.stroke;
  if (selected_point_ && selected_point_->view == view) {
    if (selected_point_->stroke == stroke) selected_point_.reset();
    else if (selected_point_->stroke > stroke) --selected_point_->stroke;
  }
}

ToolResult StrokeTool::handle(const InputEvent& e, const Document& doc, const PhotoViewContext& c) {
  sync(doc);
  if (c.view < 0 || c.view >= static_cast<int>(doc.views.size())) return {};
  switch (e.type) {
    case EventType::Press:
      if (e.button != MouseButton::Left || e.mods.alt) return {};
      return press(e, doc, c);
    case EventType::Move: {
      if (!drag_) return {};
      Drag& d = *drag_;
      if (!d.started && glm::length(e.position - d.press_px) < options_.drag_threshold_px)
        return {true, {}};
      d.started = true;
      const int view = d.target.point < 0 ? pending_view_ : d.target.view;
      if (view != c.view) return {true, {}};  // the cursor left for another view
      const glm::dvec2 p =
          screen_to_photo(c.view2d, c.viewport, doc.views[view].alignment, e.position) +
          d.grab_offset;
      if (d.target.point < 0) {
        pending_ = p;
        return {true, {}};
      }
      std::vector<glm::dvec2> pts = doc.views[view].strokes[d.target.stroke].points;
      if (pts[d.target.point] == p) return {true, {}};
      pts[d.target.point] = p;
      return {true, {project::SetStrokePoints{view, d.target.stroke, std::move(pts),
                                              project::PointEdit::Move, d.target.point}}};
    }
    case EventType::Release:
      if (e.button != MouseButton::Left || !drag_) return {};
      drag_.reset();
      return {true, {}};
    case EventType::Key: return key(e, doc);
    case EventType::Wheel: return {};
  }
  return {};
}

ToolResult StrokeTool::press(const InputEvent& e, const Document& doc, const PhotoViewContext& c) {
  const project::View& view = doc.views[c.view];
  const glm::dvec2 photo = screen_to_photo(c.view2d, c.viewport, view.alignment, e.position);
  const int n_strokes = static_cast<int>(view.strokes.size());
  auto start_drag = [&](PointRef target, glm::dvec2 point_photo) {
    drag_ = Drag{target, point_photo - photo, e.position, false};
  };

  // 1. A control point (the pending point counts too).
  double best = options_.pick_radius_px;
  std::optional<PointRef> hit;
  for (int s = 0; s < n_strokes; ++s) {
    const auto px = to_screen(doc, c, s);
    for (int i = 0; i < static_cast<int>(px.size()); ++i) {
      const double dist = glm::length(px[i] - e.position);
      if (dist <= best) {
        best = dist;
        hit = PointRef{c.view, s, i};
      }
    }
  }
  if (pending_ && pending_view_ == c.view) {
    const double dist =
        glm::length(photo_to_screen(c.view2d, c.viewport, view.alignment, *pending_) - e.position);
    if (dist <= best) {
      start_drag(PointRef{c.view, -1, -1}, *pending_);
      return {true, {}};
    }
  }
  if (hit) {
    selected_point_ = hit;
    StrokeRef ref;
    ref.view = hit->view;
    ref.stroke = hit->stroke;
    select_stroke(ref, e.mods.shift, false);
    start_drag(*hit, view.strokes[hit->stroke].points[hit->point]);
    return {true, {}};
  }

  // 2./3. A curve: Ctrl inserts a point, otherwise it selects the stroke unless drawing.
  const bool drawing = (active_stroke_ >= 0 && active_view_ == c.view) ||
                       (pending_ && pending_view_ == c.view);
  CurvePick curve;
  int curve_stroke = -1;
  for (int s = 0; s < n_strokes; ++s) {
    const CurvePick p = pick_curve(to_screen(doc, c, s), e.position);
    if (p.distance_px <= options_.curve_pick_radius_px && p.distance_px < curve.distance_px) {
      curve = p;
      curve_stroke = s;
    }
  }
  if (curve_stroke >= 0 && e.mods.ctrl) {
    std::vector<glm::dvec2> pts = view.strokes[curve_stroke].points;
    const int at = curve.segment + 1;
    pts.insert(pts.begin() + at, photo);
    selected_point_ = PointRef{c.view, curve_stroke, at};
    start_drag(*selected_point_, photo);
    return {true, {project::SetStrokePoints{c.view, curve_stroke, std::move(pts),
                                            project::PointEdit::Insert, at}}};
  }
  if (curve_stroke >= 0 && !drawing) {
    StrokeRef ref;
    ref.view = c.view;
    ref.stroke = curve_stroke;
    select_stroke(ref, e.mods.shift, true);
    selected_point_.reset();
    return {true, {}};
  }

  // 4. Empty space: extend the stroke being drawn, complete a pending one, or start one.
  if (active_stroke_ >= 0 && active_view_ != c.view) finish();
  if (pending_ && pending_view_ != c.view) finish();
  if (active_stroke_ >= 0) {
    std::vector<glm::dvec2> pts = view.strokes[active_stroke_].points;
    const int at = static_cast<int>(pts.size());
    pts.push_back(photo);
    selected_point_ = PointRef{c.view, active_stroke_, at};
    start_drag(*selected_point_, photo);
    return {true, {project::SetStrokePoints{c.view, active_stroke_, std::move(pts),
                                            project::PointEdit::Insert, at}}};
  }
  if (pending_) {
    project::Stroke stroke;
    stroke.points = {*pending_, photo};
    stroke.kind = options_.new_stroke_kind;
    stroke.snap = options_.new_stroke_snap;
    stroke.role = options_.new_stroke_role;
    pending_.reset();
    pending_view_ = -1;
    active_view_ = c.view;
    active_stroke_ = n_strokes;  // AddStroke with index -1 appends
    selected_point_ = PointRef{c.view, n_strokes, 1};
    start_drag(*selected_point_, photo);
    return {true, {project::AddStroke{c.view, std::move(stroke), -1}}};
  }
  pending_ = photo;
  pending_view_ = c.view;
  selected_point_.reset();
  if (!e.mods.shift) selected_.clear();
  start_drag(PointRef{c.view, -1, -1}, photo);
  return {true, {}};
}

ToolResult StrokeTool::key(const InputEvent& e, const Document& doc) {
  switch (e.key) {
    case Key::Delete:
    case Key::Backspace: {
      if (selected_point_) {
        const PointRef p = *selected_point_;
        const auto& pts = doc.views[p.view].strokes[p.stroke].points;
        drag_.reset();
        if (pts.size() <= 2) {
          forget_stroke(p.view, p.stroke);
          return {true, {project::RemoveStroke{p.view, p.stroke}}};
        }
        std::vector<glm::dvec2> rest = pts;
        rest.erase(rest.begin() + p.point);
        // Keep a point selected so repeated Delete keeps removing (the previous one).
        selected_point_->point = std::max(0, p.point - 1);
        return {true, {project::SetStrokePoints{p.view, p.stroke, std::move(rest),
                                                project::PointEdit::Delete, p.point}}};
      }
      if (pending_) {
        finish();
        return {true, {}};
      }
      if (selected_.empty()) return {};
      std::vector<StrokeRef> doomed = selected_;
      std::sort(doomed.begin(), doomed.end(), [](const StrokeRef& a, const StrokeRef& b) {
        return a.view != b.view ? a.view < b.view : a.stroke > b.stroke;
      });
      ToolResult r{true, {}};
      for (const StrokeRef& s : doomed) {
        r.commands.push_back(project::RemoveStroke{s.view, s.stroke});
        forget_stroke(s.view, s.stroke);
      }
      return r;
    }
    case Key::Enter:
    case Key::Escape: {
      const bool drawing = active_stroke_ >= 0 || pending_;
      finish();
      if (!drawing && e.key == Key::Escape) {
        if (selected_.empty() && !selected_point_) return {};
        clear_selection();
      }
      return {true, {}};
    }
    default: break;
  }
  if (e.key == options_.toggle_kind_key && !e.mods.any()) {
    std::vector<std::pair<int, int>> targets;
    if (selected_point_) targets.emplace_back(selected_point_->view, selected_point_->stroke);
    else if (active_stroke_ >= 0) targets.emplace_back(active_view_, active_stroke_);
    else
      for (const StrokeRef& s : selected_) targets.emplace_back(s.view, s.stroke);
    if (targets.empty()) return {};
    ToolResult r{true, {}};
    for (auto [v, s] : targets)
      r.commands.push_back(project::SetStrokeKind{v, s, toggled(doc.views[v].strokes[s].kind)});
    return r;
  }
  return {};
}

Result<Command> StrokeTool::connect_selected(const Document& doc) const {
  std::vector<StrokeRef> refs;
  for (const StrokeRef& r : selected_) {
    if (!valid_stroke(doc, r.view, r.stroke)) continue;
    const bool dup = std::any_of(refs.begin(), refs.end(), [&](const StrokeRef& o) {
      return o.view == r.view && o.stroke == r.stroke;
    });
    if (!dup) refs.push_back(r);
  }
  if (refs.size() < 2)
    return bad_input(
        "connect: select at least two strokes to connect into a guide surface (click a curve, "
        "Shift+click to add more)");
  // Strokes of different views are compared in world space on their views' planes through
  // the origin (depth 0): their lifted depths are not known here, and the order only needs
  // where they lie across the surface.
  std::vector<std::vector<glm::dvec3>> lines;
  for (const StrokeRef& r : refs) {
    const project::View& v = doc.views[r.view];
    const sketch::ViewFrame f = sketch::view_frame(v);
    std::vector<glm::dvec3> l;
    for (const glm::dvec2& p : v.strokes[r.stroke].points)
      l.push_back(sketch::to_world(f, project::photo_to_head(v.alignment, p), 0.0));
    lines.push_back(std::move(l));
  }
  project::Surface surface;
  surface.samples = options_.surface_samples;
  for (int i : order_across(lines)) surface.strokes.push_back(refs[i]);
  return Command{project::AddSurface{std::move(surface)}};
}

}  // namespace coif::tools
