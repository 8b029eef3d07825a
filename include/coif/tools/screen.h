#pragma once
// World <-> view-pixel mapping shared by the tools that work in any view (volume selection,
// template handles, depth drags): one world -> clip matrix and the viewport size.
//
// The pixel convention is the one of styling/selection.h and project::Selection, so the same
// matrix can be stored in a "screen_rect" selection: clip = world_to_clip * (p, 1),
// ndc = clip.xyz / clip.w, x_px = (ndc.x * 0.5 + 0.5) * w, y_px = (0.5 - ndc.y * 0.5) * h
// (OpenGL-style y up in NDC; the Vulkan flip of render::projection_matrix is undone here),
// depth ndc.z in [0, 1], 0 at the near plane.
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/render/camera.h"

namespace coif::tools {

/// A half line in world space, cm; `direction` is unit.
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
};

struct ScreenProjection {
  glm::dmat4 world_to_clip{1.0};  ///< OpenGL-style clip (NDC y up, z in [0, 1])
  glm::dvec2 viewport{1.0};       ///< view size, pixels (> 0)
  bool orthographic = false;      ///< rays through pixels are parallel
};

/// The projection of a renderer camera for a view of `viewport` pixels with clip planes
/// [near_cm, far_cm] (the camera's own near_cm/far_cm when set).
ScreenProjection screen_projection(const render::Camera& camera, glm::dvec2 viewport,
                                   double near_cm = 0.1, double far_cm = 10000.0);

/// World point -> (x_px, y_px, ndc depth); nullopt behind a perspective camera.
std::optional<glm::dvec3> to_pixel(const ScreenProjection& s, const glm::dvec3& world);
/// The point at pixel `px` and NDC depth `ndc_z` (0 near, 1 far).
glm::dvec3 from_pixel(const ScreenProjection& s, glm::dvec2 px, double ndc_z);
/// The ray through pixel `px`, starting on the near plane.
Ray pixel_ray(const ScreenProjection& s, glm::dvec2 px);
/// Pixels per world cm at `world` for a small offset across the view (handle sizes, radii).
double pixels_per_cm(const ScreenProjection& s, const glm::dvec3& world);
/// Unit world direction the camera looks along at pixel `px` (ray direction).
glm::dvec3 view_direction(const ScreenProjection& s, glm::dvec2 px);

/// Distance from point p to the segment [a, b] (2D, pixels).
double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, double* t = nullptr);

}  // namespace coif::tools
