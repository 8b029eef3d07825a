#pragma once
// Window-free input events for the tool state machines (issue 7). The app translates GLFW's
// callbacks into these; tests build them by hand. Positions are view pixels: the origin is the
// top-left corner of the view (not the window), x right, y down, like mouse coordinates.
#include <vector>

#include <glm/vec2.hpp>

#include "coif/project/commands.h"

namespace coif::tools {

enum class MouseButton { None, Left, Middle, Right };

/// Keyboard modifiers held during an event.
struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
  bool any() const { return shift || ctrl || alt; }
  bool operator==(const Modifiers&) const = default;
};
inline constexpr Modifiers kNoMods{};
inline constexpr Modifiers kShift{true, false, false};
inline constexpr Modifiers kCtrl{false, true, false};
inline constexpr Modifiers kAlt{false, false, true};

/// The keys the tools react to (letters only where a tool binds them).
enum class Key {
  None,
  Delete, Backspace, Enter, Escape, Home, Tab,
  A, C, F, G, H, I, K, R, S, X,
  LeftBracket, RightBracket,  ///< [ and ] (the mask brush's radius)
  Numpad0, Numpad1, Numpad2, Numpad3, Numpad4, Numpad5, Numpad6, Numpad7, Numpad8, Numpad9,
};

enum class EventType {
  Press,    ///< mouse button pressed at `position`
  Release,  ///< mouse button released at `position`
  Move,     ///< cursor moved to `position` (buttons may be held)
  Wheel,    ///< wheel turned by `wheel` steps at `position` (> 0: away from the user, zoom in)
  Key,      ///< key `key` pressed (repeats arrive as more presses)
};

/// One event of one view. The app sends each event of a view to its handlers in this order and
/// stops at the first that reports `consumed`: the navigation (NavigationController in the 3D
/// view, View2DController in a photo view), then DepthDrag (lifted points of other views), then
/// the active tool (StrokeTool, AlignTool, VolumeTool or TemplateTool). The constructors below
/// (mouse_press, mouse_move, ...) are for tests and scripted input.
struct InputEvent {
  EventType type = EventType::Move;
  MouseButton button = MouseButton::None;  ///< Press / Release
  glm::dvec2 position{0.0};                ///< view pixels, top-left origin, y down
  double wheel = 0.0;                      ///< Wheel: steps (one notch = 1)
  Key key = Key::None;                     ///< Key
  Modifiers mods;                          ///< modifiers held during the event
};

inline InputEvent mouse_press(MouseButton b, glm::dvec2 p, Modifiers m = {}) {
  return {EventType::Press, b, p, 0.0, Key::None, m};
}
inline InputEvent mouse_release(MouseButton b, glm::dvec2 p, Modifiers m = {}) {
  return {EventType::Release, b, p, 0.0, Key::None, m};
}
inline InputEvent mouse_move(glm::dvec2 p, Modifiers m = {}) {
  return {EventType::Move, MouseButton::None, p, 0.0, Key::None, m};
}
inline InputEvent mouse_wheel(double steps, glm::dvec2 p, Modifiers m = {}) {
  return {EventType::Wheel, MouseButton::None, p, steps, Key::None, m};
}
inline InputEvent key_press(Key k, Modifiers m = {}) {
  return {EventType::Key, MouseButton::None, glm::dvec2(0.0), 0.0, k, m};
}

/// What a tool did with one event: whether it used it (so no other tool should), and the
/// document edits to apply, in order, through project::History (which coalesces commands with
/// one merge key, e.g. a drag; the app calls History::seal() on mouse release).
struct ToolResult {
  bool consumed = false;
  std::vector<project::Command> commands;
};

}  // namespace coif::tools
