#pragma once
// Cameras of the hair renderer and the five framing presets. Conventions (ARCHITECTURE.md):
// centimetres, +y up, +z out of the face. Matrices are for Vulkan: clip-space y points down the
// image (row 0 at the top shows the top of the scene) and depth runs 0 (near) to 1 (far).
#include <optional>
#include <string_view>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"

namespace coif::render {

enum class Projection { Perspective, Orthographic };

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 60.0f};  ///< cm
  glm::vec3 target{0.0f, 0.0f, 0.0f};  ///< cm, the point at the image centre
  glm::vec3 up{0.0f, 1.0f, 0.0f};  ///< need not be unit or orthogonal, only not parallel to the view
  Projection projection = Projection::Perspective;
  float fov_y_degrees = 30.0f;  ///< perspective: full vertical field of view, in (0, 180)
  float ortho_half_height = 15.0f;  ///< orthographic: half the image height, cm (> 0)
  /// Clip planes, cm from the eye along the view direction. Unset: the renderer fits them to
  /// the scene's bounding sphere.
  std::optional<float> near_cm, far_cm;
};

/// front: on +z looking down -z; back: on -z; left: on +x (the subject's left is +x);
/// right: on -x; three_quarter: halfway between front and left (direction (1, 0, 1)).
enum class ViewPreset { Front, Back, Left, Right, ThreeQuarter };

std::string_view to_string(ViewPreset preset);
/// Parses "front", "back", "left", "right", "three-quarter" (or "three_quarter", "34").
Result<ViewPreset> parse_view_preset(std::string_view text);

/// A camera looking at the centre of the box [lo, hi] from `preset`'s side (up +y), as close as
/// it can be while every corner of the box, with its offset from the view axis scaled by
/// `margin`, is inside an image of aspect width/height. Orthographic cameras get the smallest
/// half-height that holds the box.
Camera frame_bounds(ViewPreset preset, const glm::vec3& lo, const glm::vec3& hi, float aspect,
                    Projection projection = Projection::Perspective, float fov_y_degrees = 30.0f,
                    float margin = 1.05f);

/// Bad input (naming the field) for a non-finite eye/target/up, eye == target, up parallel to
/// the view direction, a field of view outside (0, 180), ortho_half_height <= 0, or clip planes
/// that are not 0 < near < far (perspective) / near < far (orthographic).
Status validate(const Camera& camera);

/// World to view (right-handed, the camera looks down its -z).
glm::mat4 view_matrix(const Camera& camera);

/// View to Vulkan clip space for an image of aspect width/height and the given clip planes.
glm::mat4 projection_matrix(const Camera& camera, float aspect, float near_cm, float far_cm);

/// Unit direction from the eye to the target.
glm::vec3 forward(const Camera& camera);

}  // namespace coif::render
