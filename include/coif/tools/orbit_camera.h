#pragma once
// The 3D view's camera as an artist moves it: a target point, a direction given by yaw and
// pitch, and a distance (a turntable, as Blender's and Maya's default orbit), converted to a
// render::Camera for drawing and to a ScreenProjection for picking.
//
// Direction: the eye sits at target + distance * (cos p sin y, sin p, cos p cos y) for yaw y and
// pitch p in degrees: yaw 0, pitch 0 is the front view (eye on +z), yaw 90 the left view (eye on
// +x, the subject's left), pitch 90 the top view (eye on +y, image up = -z, the back of the
// head, as Blender's top view). The image's up vector is the derivative of that position by the
// pitch, so it is never parallel to the view and pitch can reach +-90 exactly.
//
// Orthographic cameras show the same size at the target as the perspective one would:
// half-height = distance * tan(fov / 2), so toggling (numpad 5) keeps the framing.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/render/camera.h"
#include "coif/tools/screen.h"

namespace coif::tools {

struct OrbitCamera {
  glm::dvec3 target{0.0, 5.0, 0.0};  ///< cm, the orbit centre and image centre
  double yaw = 0.0;                  ///< degrees about +y; 0 = eye on +z (front)
  double pitch = 0.0;                ///< degrees, [-90, 90]; > 0 = eye above the target
  double distance = 70.0;            ///< cm from the eye to the target, > 0
  double fov_y = 30.0;               ///< full vertical field of view, degrees, (0, 180)
  render::Projection projection = render::Projection::Perspective;
  bool operator==(const OrbitCamera&) const = default;
};

inline constexpr double kMinPitch = -90.0, kMaxPitch = 90.0;
inline constexpr double kMinDistance = 1e-2, kMaxDistance = 1e5;

/// The standard views (Blender numpad: 1 front, Ctrl+1 back, 3 left (the viewer's right side is
/// the subject's left, +x), Ctrl+3 right, 7 top, Ctrl+7 bottom).
enum class StandardView { Front, Back, Left, Right, Top, Bottom };

/// Unit vector from the target toward the eye.
glm::dvec3 toward_eye(const OrbitCamera& c);
glm::dvec3 eye_position(const OrbitCamera& c);
/// Camera frame: image right, image up (unit, orthogonal to toward_eye).
glm::dvec3 camera_right(const OrbitCamera& c);
glm::dvec3 camera_up(const OrbitCamera& c);
/// Half the image height at the target's depth, cm (the orthographic half-height).
double half_height_at_target(const OrbitCamera& c);

render::Camera to_render_camera(const OrbitCamera& c);
ScreenProjection screen_projection(const OrbitCamera& c, glm::dvec2 viewport,
                                   double near_cm = 0.1, double far_cm = 10000.0);
/// The ray through pixel `px` of a `viewport`-sized view (for picking).
Ray pixel_ray(const OrbitCamera& c, glm::dvec2 px, glm::dvec2 viewport);

/// Turntable orbit by a mouse drag of `delta_px` (x right, y down): dragging right turns the
/// scene to the right (the eye moves to its left), dragging down tilts its top toward the viewer.
void orbit(OrbitCamera& c, glm::dvec2 delta_px, double degrees_per_px = 0.4);
/// Moves the target so that the scene point at the target's depth under the cursor follows the
/// cursor by `delta_px`.
void pan(OrbitCamera& c, glm::dvec2 delta_px, double viewport_height_px);
/// Multiplies the distance by factor^-steps (steps > 0 moves in), clamped to
/// [kMinDistance, kMaxDistance].
void dolly(OrbitCamera& c, double steps, double factor = 1.2);
/// Keeps the direction; centres the box [lo, hi] (cm) and sets the distance so every corner,
/// its offset from the view axis scaled by `margin`, lies inside an image of `aspect` (w / h).
void frame(OrbitCamera& c, const glm::dvec3& lo, const glm::dvec3& hi, double aspect,
           double margin = 1.1);
void set_view(OrbitCamera& c, StandardView v);
void toggle_projection(OrbitCamera& c);

}  // namespace coif::tools
