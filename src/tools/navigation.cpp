#include "coif/tools/navigation.h"

#include <cmath>

namespace coif::tools {

NavAction drag_action(NavigationPreset preset, MouseButton button, Modifiers m) {
  if (preset == NavigationPreset::Blender) {
    if (button != MouseButton::Middle || m.alt) return NavAction::None;
    if (m.shift && !m.ctrl) return NavAction::Pan;
    if (m.ctrl && !m.shift) return NavAction::Zoom;
    if (!m.shift && !m.ctrl) return NavAction::Orbit;
    return NavAction::None;
  }
  // Maya: every camera drag holds Alt alone.
  if (!m.alt || m.shift || m.ctrl) return NavAction::None;
  switch (button) {
    case MouseButton::Left: return NavAction::Orbit;
    case MouseButton::Middle: return NavAction::Pan;
    case MouseButton::Right: return NavAction::Zoom;
    default: return NavAction::None;
  }
}

bool NavigationController::moving(double now_s) const {
  return last_change_ && now_s - *last_change_ <= options_.moving_window_s;
}

bool NavigationController::handle(const InputEvent& e, OrbitCamera& camera, glm::dvec2 viewport,
                                  double now_s, const FrameTargets& targets) {
  switch (e.type) {
    case EventType::Press: {
      if (action_ != NavAction::None) return true;  // a second button during a drag
      const NavAction a = drag_action(options_.preset, e.button, e.mods);
      if (a == NavAction::None) return false;
      action_ = a;
      drag_button_ = e.button;
      last_pos_ = e.position;
      return true;
    }
    case EventType::Move: {
      if (action_ == NavAction::None) return false;
      const glm::dvec2 d = e.position - last_pos_;
      last_pos_ = e.position;
      if (d == glm::dvec2(0.0)) return true;
      switch (action_) {
        case NavAction::Orbit:
          if (auto_ortho_ && camera.projection == render::Projection::Orthographic) {
            camera.projection = render::Projection::Perspective;
          }
          auto_ortho_ = false;
          orbit(camera, d, options_.orbit_degrees_per_px);
          break;
        case NavAction::Pan: pan(camera, d, viewport.y); break;
        case NavAction::Zoom: {
          // Blender: drag up zooms in; Maya's dolly: right or up zooms in.
          const double px = options_.preset == NavigationPreset::Maya ? d.x - d.y : -d.y;
          dolly(camera, px * options_.drag_zoom_steps_per_px, options_.wheel_factor);
          break;
        }
        case NavAction::None: break;
      }
      changed(now_s);
      return true;
    }
    case EventType::Release:
      if (action_ == NavAction::None || e.button != drag_button_) return action_ != NavAction::None;
      action_ = NavAction::None;
      drag_button_ = MouseButton::None;
      return true;
    case EventType::Wheel:
      // Modified wheels belong to the tools (e.g. scaling a photo).
      if (e.mods.any() || e.wheel == 0.0) return false;
      dolly(camera, e.wheel, options_.wheel_factor);
      changed(now_s);
      return true;
    case EventType::Key:
      if (!handle_key(e, camera, viewport, targets)) return false;
      changed(now_s);
      return true;
  }
  return false;
}

bool NavigationController::handle_key(const InputEvent& e, OrbitCamera& camera,
                                      glm::dvec2 viewport, const FrameTargets& t) {
  const double aspect = viewport.y > 0.0 ? viewport.x / viewport.y : 1.0;
  const bool plain = !e.mods.any();
  auto numpad_view = [&](StandardView v) {
    set_view(camera, v);
    if (options_.auto_perspective && camera.projection == render::Projection::Perspective) {
      camera.projection = render::Projection::Orthographic;
      auto_ortho_ = true;
    }
    return true;
  };
  switch (e.key) {
    case Key::Home:
      frame(camera, t.scene_lo, t.scene_hi, aspect, options_.frame_margin);
      return true;
    case Key::A:
      if (options_.preset != NavigationPreset::Maya || !plain) return false;
      frame(camera, t.scene_lo, t.scene_hi, aspect, options_.frame_margin);
      return true;
    case Key::F:
      if (!plain) return false;
      if (t.selection_lo && t.selection_hi)
        frame(camera, *t.selection_lo, *t.selection_hi, aspect, options_.frame_margin);
      else
        frame(camera, t.scene_lo, t.scene_hi, aspect, options_.frame_margin);
      return true;
    case Key::Numpad1: return numpad_view(e.mods.ctrl ? StandardView::Back : StandardView::Front);
    case Key::Numpad3: return numpad_view(e.mods.ctrl ? StandardView::Right : StandardView::Left);
    case Key::Numpad7: return numpad_view(e.mods.ctrl ? StandardView::Bottom : StandardView::Top);
    case Key::Numpad9:
      camera.yaw = std::remainder(camera.yaw + 180.0, 360.0);
      camera.pitch = -camera.pitch;
      return true;
    case Key::Numpad5:
      toggle_projection(camera);
      auto_ortho_ = false;
      return true;
    case Key::Numpad2: case Key::Numpad4: case Key::Numpad6: case Key::Numpad8: {
      const double s = options_.numpad_step_degrees / options_.orbit_degrees_per_px;
      const glm::dvec2 d = e.key == Key::Numpad4   ? glm::dvec2(-s, 0.0)
                           : e.key == Key::Numpad6 ? glm::dvec2(s, 0.0)
                           : e.key == Key::Numpad8 ? glm::dvec2(0.0, -s)
                                                   : glm::dvec2(0.0, s);
      orbit(camera, d, options_.orbit_degrees_per_px);
      return true;
    }
    default: return false;
  }
}

}  // namespace coif::tools
