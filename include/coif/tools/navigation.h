#pragma once
// 3D-view navigation in the conventions artists know (issue 7): a NavigationController turns
// input events into OrbitCamera moves and says which events it used, so the sketching and
// selection tools get the rest.
//
// Mouse drags (drag_action):
//   Blender: middle = orbit, Shift+middle = pan, Ctrl+middle = zoom (drag up = in), wheel = zoom
//   Maya:    Alt+left = tumble (orbit), Alt+middle = track (pan), Alt+right = dolly
//            (drag right or up = in), wheel = zoom
// Keys (both presets): Home = frame all, F = frame the selection (all when nothing is
// selected); Maya also A = frame all. Blender's numpad: 1 front, Ctrl+1 back, 3 left (subject's
// left, +x), Ctrl+3 right, 7 top, Ctrl+7 bottom, 9 the opposite side, 5 perspective/orthographic,
// 2/8 orbit down/up and 4/6 left/right by `numpad_step_degrees`, both presets. With
// `auto_perspective` (Blender's default) a numpad view switches to orthographic, and orbiting
// out of it switches back to perspective.
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/tools/input.h"
#include "coif/tools/orbit_camera.h"

namespace coif::tools {

enum class NavigationPreset { Blender, Maya };
enum class NavAction { None, Orbit, Pan, Zoom };

/// The drag a mouse button with modifiers starts in a preset (None: not navigation).
NavAction drag_action(NavigationPreset preset, MouseButton button, Modifiers mods);

struct NavigationOptions {
  NavigationPreset preset = NavigationPreset::Blender;
  double orbit_degrees_per_px = 0.4;
  double wheel_factor = 1.2;          ///< distance divided by this per wheel step
  double drag_zoom_steps_per_px = 0.02;  ///< zoom drags: wheel steps per pixel
  double numpad_step_degrees = 15.0;
  double frame_margin = 1.1;
  bool auto_perspective = true;
  double moving_window_s = 0.15;      ///< moving() stays true this long after a change
};

/// World boxes the frame keys use, cm; `selection` unset = nothing selected.
struct FrameTargets {
  glm::dvec3 scene_lo{-15.0}, scene_hi{15.0};
  std::optional<glm::dvec3> selection_lo, selection_hi;
};

class NavigationController {
 public:
  explicit NavigationController(NavigationOptions options = {}) : options_(options) {}

  /// Handles one event of the 3D view of `viewport` pixels at time `now_s` (any monotonic
  /// clock, seconds). Returns true when the event was navigation (the camera may have changed);
  /// false leaves it to the other tools. A release of the button that started a drag is
  /// consumed too.
  bool handle(const InputEvent& e, OrbitCamera& camera, glm::dvec2 viewport, double now_s,
              const FrameTargets& targets = {});

  /// True while the camera changed within the last moving_window_s (renderer level of detail).
  bool moving(double now_s) const;
  /// True between the press and the release of a navigation drag.
  bool dragging() const { return action_ != NavAction::None; }
  NavAction action() const { return action_; }

  const NavigationOptions& options() const { return options_; }
  void set_options(const NavigationOptions& o) { options_ = o; }

 private:
  void changed(double now_s) { last_change_ = now_s; }
  bool handle_key(const InputEvent& e, OrbitCamera& camera, glm::dvec2 viewport,
                  const FrameTargets& targets);

  NavigationOptions options_;
  NavAction action_ = NavAction::None;
  MouseButton drag_button_ = MouseButton::None;
  glm::dvec2 last_pos_{0.0};
  std::optional<double> last_change_;
  bool auto_ortho_ = false;  ///< the orthographic projection was set by a numpad view
};

}  // namespace coif::tools
