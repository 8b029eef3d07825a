#include "coif/tools/view2d.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "coif/sketch/view_frame.h"

namespace coif::tools {

glm::dvec2 screen_to_head(const View2D& v, glm::dvec2 viewport, glm::dvec2 s) {
  const glm::dvec2 d = (s - 0.5 * viewport) / v.pixels_per_cm;
  return v.center + glm::dvec2(d.x, -d.y);
}

glm::dvec2 head_to_screen(const View2D& v, glm::dvec2 viewport, glm::dvec2 h) {
  const glm::dvec2 d = (h - v.center) * v.pixels_per_cm;
  return 0.5 * viewport + glm::dvec2(d.x, -d.y);
}

glm::dvec2 screen_to_photo(const View2D& v, glm::dvec2 viewport, const project::Alignment& a,
                           glm::dvec2 s) {
  return project::head_to_photo(a, screen_to_head(v, viewport, s));
}

glm::dvec2 photo_to_screen(const View2D& v, glm::dvec2 viewport, const project::Alignment& a,
                           glm::dvec2 p) {
  return head_to_screen(v, viewport, project::photo_to_head(a, p));
}

void pan(View2D& v, glm::dvec2 delta_px) {
  v.center -= glm::dvec2(delta_px.x, -delta_px.y) / v.pixels_per_cm;
}

void zoom_about(View2D& v, glm::dvec2 viewport, glm::dvec2 s, double factor) {
  if (!(factor > 0.0)) return;
  const glm::dvec2 fixed = screen_to_head(v, viewport, s);
  v.pixels_per_cm = std::clamp(v.pixels_per_cm * factor, kMinPixelsPerCm, kMaxPixelsPerCm);
  // Put `fixed` back under the cursor.
  const glm::dvec2 d = (s - 0.5 * viewport) / v.pixels_per_cm;
  v.center = fixed - glm::dvec2(d.x, -d.y);
}

void fit_head_box(View2D& v, glm::dvec2 viewport, glm::dvec2 lo, glm::dvec2 hi, double margin) {
  v.center = 0.5 * (lo + hi);
  const glm::dvec2 size = glm::max(hi - lo, glm::dvec2(1e-6)) * margin;
  v.pixels_per_cm = std::clamp(std::min(viewport.x / size.x, viewport.y / size.y),
                               kMinPixelsPerCm, kMaxPixelsPerCm);
}

void fit_photo(View2D& v, glm::dvec2 viewport, const project::Alignment& a, glm::dvec2 size,
               double margin) {
  glm::dvec2 lo(1e300), hi(-1e300);
  for (int i = 0; i < 4; ++i) {
    const glm::dvec2 h = project::photo_to_head(a, {i & 1 ? size.x : 0.0, i & 2 ? size.y : 0.0});
    lo = glm::min(lo, h);
    hi = glm::max(hi, h);
  }
  fit_head_box(v, viewport, lo, hi, margin);
}

ScreenProjection screen_projection(const View2D& v, glm::dvec2 viewport,
                                   const project::View& view, double depth_range) {
  const sketch::ViewFrame f = sketch::view_frame(view);
  // world -> (u, v, d) is a rotation; (u, v) -> NDC is the 2D map above; d -> NDC z runs from
  // 0 at d = +depth_range (nearest the camera) to 1 at -depth_range.
  const double sx = 2.0 * v.pixels_per_cm / viewport.x, sy = 2.0 * v.pixels_per_cm / viewport.y;
  glm::dmat4 m(0.0);  // column-major: m[col][row]
  for (int c = 0; c < 3; ++c) {
    m[c][0] = sx * f.right[c];
    m[c][1] = sy * f.up[c];
    m[c][2] = -0.5 / depth_range * f.toward[c];
  }
  m[3][0] = -sx * v.center.x;
  m[3][1] = -sy * v.center.y;
  m[3][2] = 0.5;
  m[3][3] = 1.0;
  return {m, viewport, true};
}

bool View2DController::handle(const InputEvent& e, View2D& view, glm::dvec2 viewport,
                              const View2DTargets& t) {
  switch (e.type) {
    case EventType::Press: {
      const bool pans = e.button == MouseButton::Middle &&
                        (preset_ == NavigationPreset::Blender ? !e.mods.alt && !e.mods.ctrl
                                                              : e.mods.alt && !e.mods.ctrl);
      if (!pans) return dragging_;
      dragging_ = true;
      last_ = e.position;
      return true;
    }
    case EventType::Move:
      if (!dragging_) return false;
      pan(view, e.position - last_);
      last_ = e.position;
      return true;
    case EventType::Release:
      if (!dragging_ || e.button != MouseButton::Middle) return dragging_;
      dragging_ = false;
      return true;
    case EventType::Wheel:
      if (e.mods.any() || e.wheel == 0.0) return false;
      zoom_about(view, viewport, e.position, std::pow(wheel_factor_, e.wheel));
      return true;
    case EventType::Key:
      if (e.key != Key::Home || e.mods.ctrl || e.mods.alt) return false;
      if (!e.mods.shift && t.head_lo && t.head_hi) {
        fit_head_box(view, viewport, *t.head_lo, *t.head_hi);
        return true;
      }
      if (t.alignment && t.photo_size.x > 0.0 && t.photo_size.y > 0.0) {
        fit_photo(view, viewport, *t.alignment, t.photo_size);
        return true;
      }
      return false;
  }
  return false;
}

}  // namespace coif::tools
