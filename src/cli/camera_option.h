#pragma once
// Parses the --camera option shared by `coif render` and later commands: a preset name
// (front, back, left, right, three-quarter) or "eye x y z, target x y z, fov F",
// or "eye x y z, target x y z, ortho H" for an orthographic camera H cm from centre to top.
#include <string>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/render/camera.h"

namespace coif::cli {

/// Frames [lo, hi] for a preset, or places the camera exactly as written.
Result<render::Camera> parse_camera_option(const std::string& text, const glm::vec3& lo,
                                           const glm::vec3& hi, float aspect);

}  // namespace coif::cli
