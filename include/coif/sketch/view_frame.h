#pragma once
// The orthographic camera of each reference view, as an orthonormal frame in world space.
//
// A view's head-view coordinates (u, v, d), cm (document.h), are a world point expressed in the
// frame (right, up, toward):  p = u * right + v * up + d * toward,  so u = dot(p, right) ...
// "toward" points at the camera, so d grows toward the viewer, and the camera looks along
// -toward. The frame is right-handed: right x up = toward.
//
//   side   camera at  looks along  image right (+u)      image up (+v)  toward (+d)
//   front     +z         -z          +x (subject's left)    +y           +z
//   back      -z         +z          -x                     +y           -z
//   left      +x         -x          -z                     +y           +x
//   right     -x         +x          +z                     +y           -x
//   other   R_y(yaw) +z  -toward     (cos yaw, 0, -sin yaw) +y     (sin yaw, 0, cos yaw)
//
// (The subject faces the front camera, so their left hand, world +x, is on the viewer's right.
// `other` turns the front camera by `yaw` degrees about +y: yaw 90 is the left view, 180 the
// back, -90 the right.) Photo pixels map to (u, v) by the view's alignment (alignment.h):
// with rotation 0 the photo's column x grows with +u and its row y (which goes down) with -v.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/project/document.h"

namespace coif::sketch {

struct ViewFrame {
  glm::dvec3 right{1, 0, 0};   ///< world direction of +u (unit)
  glm::dvec3 up{0, 1, 0};      ///< world direction of +v (unit)
  glm::dvec3 toward{0, 0, 1};  ///< world direction of +d, toward the camera (unit)
};

/// The frame of a view side; `yaw_deg` is used by ViewSide::Other only.
ViewFrame view_frame(project::ViewSide side, double yaw_deg = 0.0);
inline ViewFrame view_frame(const project::View& v) { return view_frame(v.side, v.yaw); }

/// Head-view (u, v) cm and depth d cm -> world point, cm.
glm::dvec3 to_world(const ViewFrame& f, glm::dvec2 uv, double depth);
/// World point -> (u, v, d) in the view.
glm::dvec3 to_view(const ViewFrame& f, const glm::dvec3& p);
/// World direction -> head-view (du, dv) (the component along the view axis is dropped).
glm::dvec2 project_direction(const ViewFrame& f, const glm::dvec3& dir);

}  // namespace coif::sketch
