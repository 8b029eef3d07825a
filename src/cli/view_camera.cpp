#include "view_camera.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "coif/sketch/view_frame.h"

namespace coif::cli {

render::Camera aligned_view_camera(const project::View& view, const project::Alignment& alignment,
                                   std::uint32_t width, std::uint32_t height, double distance_cm) {
  const sketch::ViewFrame frame = sketch::view_frame(view);
  // The photo's centre and its "up" (pixel -y), both carried into head-view cm by the alignment.
  const glm::dvec2 centre = project::photo_to_head(alignment, {width * 0.5, height * 0.5});
  const glm::dvec2 top = project::photo_to_head(alignment, {width * 0.5, 0.0});
  const glm::dvec2 up2 = glm::normalize(top - centre);

  const glm::dvec3 target = sketch::to_world(frame, centre, 0.0);
  render::Camera camera;
  camera.projection = render::Projection::Orthographic;
  camera.target = glm::vec3(target);
  camera.eye = glm::vec3(target + frame.toward * distance_cm);
  camera.up = glm::vec3(frame.right * up2.x + frame.up * up2.y);
  camera.ortho_half_height = static_cast<float>(glm::length(top - centre));
  return camera;
}

}  // namespace coif::cli
