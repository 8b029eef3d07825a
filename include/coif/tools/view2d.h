#pragma once
// 2D pan and zoom of a photo view. The view is anchored on the head, not on the photo: it maps
// view pixels to head-view cm (document.h) by a zoom and an offset, and the photo is drawn
// through its alignment (photo px -> head cm), so all photo views share the head's scale,
// overlays of other views' 3D splines are simply projected, and aligning a photo moves the
// photo under a fixed head.
//
//   screen = viewport / 2 + pixels_per_cm * (u - center.x, -(v - center.y))
// (screen y goes down, v up). Photo pixels go through the view's Alignment:
//   screen <-> head (this file) <-> photo (project::photo_to_head / head_to_photo).
#include <optional>

#include <glm/vec2.hpp>

#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/navigation.h"
#include "coif/tools/screen.h"

namespace coif::tools {

struct View2D {
  glm::dvec2 center{0.0, 5.0};  ///< head-view (u, v) cm shown at the viewport's centre
  double pixels_per_cm = 15.0;  ///< zoom, > 0
  bool operator==(const View2D&) const = default;
};

inline constexpr double kMinPixelsPerCm = 1e-3, kMaxPixelsPerCm = 1e5;

glm::dvec2 screen_to_head(const View2D& v, glm::dvec2 viewport, glm::dvec2 screen_px);
glm::dvec2 head_to_screen(const View2D& v, glm::dvec2 viewport, glm::dvec2 head_cm);
glm::dvec2 screen_to_photo(const View2D& v, glm::dvec2 viewport,
                           const project::Alignment& a, glm::dvec2 screen_px);
glm::dvec2 photo_to_screen(const View2D& v, glm::dvec2 viewport,
                           const project::Alignment& a, glm::dvec2 photo_px);

/// Moves the view content by `delta_px` (it follows the cursor).
void pan(View2D& v, glm::dvec2 delta_px);
/// Zooms by `factor` (> 1 = in) keeping the head point (and so the photo point) under
/// `screen_px` fixed.
void zoom_about(View2D& v, glm::dvec2 viewport, glm::dvec2 screen_px, double factor);
/// Centres the head-view box [lo, hi] (cm) and zooms so it fills the viewport up to `margin`.
void fit_head_box(View2D& v, glm::dvec2 viewport, glm::dvec2 lo, glm::dvec2 hi,
                  double margin = 1.1);
/// Fits the whole photo of `photo_size` pixels (w, h), drawn through its alignment.
void fit_photo(View2D& v, glm::dvec2 viewport, const project::Alignment& a,
               glm::dvec2 photo_size, double margin = 1.05);

/// The view as a world projection (orthographic along the view's axis, depth +-depth_range
/// cm), for the tools that work in any view (volume, templates, depth drags).
ScreenProjection screen_projection(const View2D& v, glm::dvec2 viewport,
                                   const project::View& view, double depth_range = 1000.0);

/// What the Home key fits: the head's silhouette box (head-view cm) when given, else the photo.
struct View2DTargets {
  std::optional<glm::dvec2> head_lo, head_hi;  ///< silhouette bounds, head-view cm
  glm::dvec2 photo_size{0.0};                  ///< photo pixels; 0 = no photo
  const project::Alignment* alignment = nullptr;
};

/// Pan with the middle button (Blender) or Alt+middle (Maya), zoom with the plain wheel about
/// the cursor, Home fits the head's silhouette (or the photo when none is given), Shift+Home
/// the photo.
class View2DController {
 public:
  explicit View2DController(NavigationPreset preset = NavigationPreset::Blender,
                            double wheel_factor = 1.2)
      : preset_(preset), wheel_factor_(wheel_factor) {}
  /// True when the event was 2D navigation.
  bool handle(const InputEvent& e, View2D& view, glm::dvec2 viewport,
              const View2DTargets& targets = {});
  bool dragging() const { return dragging_; }
  void set_preset(NavigationPreset p) { preset_ = p; }

 private:
  NavigationPreset preset_;
  double wheel_factor_;
  bool dragging_ = false;
  glm::dvec2 last_{0.0};
};

}  // namespace coif::tools
