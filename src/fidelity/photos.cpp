#include "coif/fidelity/photos.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <OpenImageIO/imageio.h>

#include "coif/core/atomic_write.h"
#include "coif/head/mesh_arrays.h"
#include "coif/sketch/view_frame.h"

namespace coif::fidelity {

project::Alignment framing_alignment(const PhotoFraming& f) {
  project::Alignment a;
  a.scale = f.extent_cm / f.size;
  a.rotation = 0.0;
  a.translation = {f.centre.x - 0.5 * f.extent_cm, f.centre.y + 0.5 * f.extent_cm};
  return a;
}

render::Camera view_camera(project::ViewSide side, const PhotoFraming& f) {
  const sketch::ViewFrame frame = sketch::view_frame(side);
  const glm::dvec3 target = sketch::to_world(frame, f.centre, 0.0);
  render::Camera camera;
  camera.projection = render::Projection::Orthographic;
  camera.target = glm::vec3(target);
  camera.eye = glm::vec3(target + frame.toward * 200.0);
  camera.up = glm::vec3(frame.up);
  camera.ortho_half_height = static_cast<float>(0.5 * f.extent_cm);
  return camera;
}

namespace {

// The view's turn about +y from the front (left: 90 degrees, back: 180), so a light placed for
// the front camera stands in the same place relative to every camera.
glm::vec3 turn_with_view(project::ViewSide side, const glm::vec3& p) {
  const double yaw = side == project::ViewSide::Left    ? 90.0
                     : side == project::ViewSide::Back  ? 180.0
                     : side == project::ViewSide::Right ? -90.0
                                                        : 0.0;
  const double a = yaw * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  return glm::vec3(static_cast<float>(c * p.x + s * p.z), p.y, static_cast<float>(-s * p.x + c * p.z));
}

}  // namespace

render::RenderSettings photo_settings(const GroomLook& look, project::ViewSide side,
                                      const PhotoFraming& f, int strand_count) {
  render::RenderSettings s;
  s.width = s.height = static_cast<std::uint32_t>(f.size);
  s.background = glm::vec4(look.background, 1.0f);
  s.hair.base_color = look.hair_color;
  s.key.position = turn_with_view(side, look.key_light);
  s.key.intensity = look.key_intensity;
  s.fill.position = turn_with_view(side, s.fill.position);
  s.fill.color = look.fill_color;
  s.fill.intensity = look.fill_intensity;
  s.orientation_aov = true;
  // A groom of a few thousand strands stands for a real head of ~80k fibres: each drawn strand
  // covers like a thin lock (RenderSettings::strand_density), so the hair looks as dense as
  // real hair and the scalp does not show through.
  s.strand_density = std::max(1.0f, 60000.0f / static_cast<float>(std::max(1, strand_count)));
  return s;
}

struct SuiteRenderer::Impl {
  render::HairRenderer renderer;
  head::MeshArrays head;
};

SuiteRenderer::SuiteRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SuiteRenderer::SuiteRenderer(SuiteRenderer&&) noexcept = default;
SuiteRenderer& SuiteRenderer::operator=(SuiteRenderer&&) noexcept = default;
SuiteRenderer::~SuiteRenderer() = default;

Result<SuiteRenderer> SuiteRenderer::create(const head::HeadModel& head,
                                            render::ContextOptions options) {
  auto renderer = render::HairRenderer::create(std::move(options));
  if (!renderer) return renderer.error();
  auto impl = std::make_unique<Impl>(Impl{std::move(*renderer), head::mesh_arrays(head.mesh())});
  return SuiteRenderer(std::move(impl));
}

Result<render::Image> SuiteRenderer::render(const Strands& strands, project::ViewSide side,
                                            const GroomLook& look, const PhotoFraming& framing) {
  render::Scene scene;
  scene.strands = &strands;
  scene.head_positions = impl_->head.positions;
  scene.head_indices = impl_->head.indices;
  return impl_->renderer.render(scene, view_camera(side, framing),
                                photo_settings(look, side, framing,
                                               static_cast<int>(strands.strand_count())));
}

const render::VulkanContext& SuiteRenderer::context() const { return impl_->renderer.context(); }

Status write_photo(const render::Image& image, const std::filesystem::path& path) {
  const std::size_t n = std::size_t(image.width) * image.height;
  if (n == 0 || image.rgba.size() != n * 4)
    return bad_input(fmt::format("{}: the image has no RGBA pixels to write", path.string()));
  std::vector<std::uint8_t> rgb(n * 3);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = image.rgba[i * 4 + c];
  OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3,
                       OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out)
    return io_error(fmt::format("{}: OpenImageIO cannot write this file type: use .png", path.string()));
  return write_file_atomically(path, [&](const std::filesystem::path& tmp) -> Status {
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) ||
        !out->close())
      return io_error(fmt::format("{}: writing failed: {}", path.string(), out->geterror()));
    return {};
  });
}

}  // namespace coif::fidelity
