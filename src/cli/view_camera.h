#pragma once
// The camera of a reference view: orthographic, looking along the view's axis, framed so that
// pixel (x, y) of the rendered image lands where pixel (x, y) of the aligned photo does. This is
// how renders are compared with the photos (`coif render PROJECT --view`, `coif score`).
#include <cstdint>

#include "coif/core/result.h"
#include "coif/project/document.h"
#include "coif/render/camera.h"

namespace coif::cli {

/// `alignment` is the resolved one (sketch::resolve_alignment); width/height the photo's pixels.
/// `distance_cm` only places the eye in front of the scene: orthographic, it changes nothing.
render::Camera aligned_view_camera(const project::View& view, const project::Alignment& alignment,
                                   std::uint32_t width, std::uint32_t height,
                                   double distance_cm = 200.0);

}  // namespace coif::cli
