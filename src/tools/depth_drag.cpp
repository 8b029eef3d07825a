#include "coif/tools/depth_drag.h"

#include <glm/geometric.hpp>

#include "coif/sketch/view_frame.h"

namespace coif::tools {

namespace {
// The file records which view a depth was set in and refuses the stroke's own view; a depth
// dragged in the 3D view is recorded as set in the first other view.
int recorded_view(const project::Document& d, int in_view, int own_view) {
  if (in_view >= 0) return in_view;
  for (int v = 0; v < static_cast<int>(d.views.size()); ++v)
    if (v != own_view) return v;
  return -1;
}

bool valid_point(const project::Document& d, const PointRef& r) {
  return r.view >= 0 && r.view < static_cast<int>(d.views.size()) && r.stroke >= 0 &&
         r.stroke < static_cast<int>(d.views[r.view].strokes.size()) && r.point >= 0 &&
         r.point < static_cast<int>(d.views[r.view].strokes[r.stroke].points.size());
}
}  // namespace

ToolResult DepthDrag::handle(const InputEvent& e, const project::Document& doc, int in_view,
                             const ScreenProjection& proj, std::span<const LiftedPoint> points) {
  if (drag_ && !valid_point(doc, drag_->ref)) drag_.reset();
  if (picked_ && !valid_point(doc, *picked_)) picked_.reset();
  switch (e.type) {
    case EventType::Press: {
      if (e.button != MouseButton::Left || e.mods.any()) return {};
      double best = options_.pick_radius_px;
      const LiftedPoint* hit = nullptr;
      for (const LiftedPoint& p : points) {
        if (p.ref.view == in_view || !valid_point(doc, p.ref)) continue;
        const auto px = to_pixel(proj, p.world);
        if (!px) continue;
        const double d = glm::length(glm::dvec2(*px) - e.position);
        if (d <= best) {
          best = d;
          hit = &p;
        }
      }
      if (!hit) return {};
      const sketch::ViewFrame f = sketch::view_frame(doc.views[hit->ref.view]);
      const glm::dvec2 p0(*to_pixel(proj, hit->world));
      const auto p1 = to_pixel(proj, hit->world + f.toward);
      const double in_plane = pixels_per_cm(proj, hit->world);
      picked_ = hit->ref;
      picked_in_view_ = recorded_view(doc, in_view, hit->ref.view);
      if (picked_in_view_ < 0) {
        message_ = "a depth set in the 3D view needs a second photo view to record it in";
        picked_.reset();
        return {true, {}};
      }
      if (!p1 || glm::length(glm::dvec2(*p1) - p0) < options_.min_axis_ratio * in_plane) {
        message_ = "this view looks along the stroke's depth axis: drag the point in a side view";
        return {true, {}};
      }
      message_.clear();
      drag_ = Drag{hit->ref, picked_in_view_, e.position, glm::dvec2(*p1) - p0,
                   sketch::to_view(f, hit->world).z};
      return {true, {}};
    }
    case EventType::Move: {
      if (!drag_) return {};
      const Drag& d = *drag_;
      const double along = glm::dot(e.position - d.press_px, d.axis_px) /
                           glm::dot(d.axis_px, d.axis_px);
      project::SetPointDepth c;
      c.view = d.ref.view;
      c.stroke = d.ref.stroke;
      c.point = d.ref.point;
      c.set_in_view = d.in_view;
      c.depth = d.start_depth + along;
      return {true, {c}};
    }
    case EventType::Release:
      if (e.button != MouseButton::Left || !drag_) return {};
      drag_.reset();
      return {true, {}};
    case EventType::Key: {
      if ((e.key != Key::Delete && e.key != Key::Backspace) || !picked_ || drag_) return {};
      project::SetPointDepth c;
      c.view = picked_->view;
      c.stroke = picked_->stroke;
      c.point = picked_->point;
      c.set_in_view = picked_in_view_;
      c.depth = std::nullopt;
      picked_.reset();
      return {true, {c}};
    }
    case EventType::Wheel: return {};
  }
  return {};
}

}  // namespace coif::tools
