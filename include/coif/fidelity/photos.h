#pragma once
// The suite's photos (issue #12 item 1): each groom rendered from the front, the subject's left
// and the back by orthographic cameras that frame 48 x 48 cm centred on head-view (0, -10) cm,
// the convention of the bundled example (scripts/make-example.sh), so a project's alignment is
// scale = 48 cm / size px and translation [-24, 14]. The head is drawn and the photo is opaque
// (no alpha channel: real photos have none, so Coif must find the hair itself); the key light
// stands above and to one side of each camera (the front view's position turned with the view).
// The same frame also gives the truth's orientation AOV, which the scores compare against.
#include <array>
#include <filesystem>
#include <memory>

#include "coif/core/result.h"
#include "coif/fidelity/groom.h"
#include "coif/growth/strands.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"
#include "coif/render/camera.h"
#include "coif/render/hair_renderer.h"

namespace coif::fidelity {

/// The three views of every groom, in this order.
inline constexpr std::array<project::ViewSide, 3> kSuiteSides = {
    project::ViewSide::Front, project::ViewSide::Left, project::ViewSide::Back};

struct PhotoFraming {
  int size = 640;                 ///< photo width = height, px
  double extent_cm = 48.0;        ///< what the photo's side spans, cm
  glm::dvec2 centre{0.0, -10.0};  ///< head-view (u, v) cm at the photo's centre
};

/// The alignment a project stores for a photo of this framing (scale cm/px, translation of
/// pixel (0, 0)), the same for every side.
project::Alignment framing_alignment(const PhotoFraming& framing);

/// The orthographic camera of `side` for this framing: pixel (x, y) of its image is pixel
/// (x, y) of the photo under framing_alignment().
render::Camera view_camera(project::ViewSide side, const PhotoFraming& framing);

/// Renderer settings for a photo of `groom` from `side`: its hair colour, its lights (the key
/// turned with the view), an opaque backdrop, the orientation AOV on, and each of the
/// `strand_count` strands drawn as dense as 60000 / strand_count fibres (at least 1).
render::RenderSettings photo_settings(const GroomLook& look, project::ViewSide side,
                                      const PhotoFraming& framing, int strand_count);

/// One renderer and the canonical head's arrays, reused for every frame of a run.
class SuiteRenderer {
 public:
  static Result<SuiteRenderer> create(const head::HeadModel& head,
                                      render::ContextOptions options = {});
  SuiteRenderer(SuiteRenderer&&) noexcept;
  SuiteRenderer& operator=(SuiteRenderer&&) noexcept;
  ~SuiteRenderer();

  /// The hair with the head from `side`; the image's rgba is the photo, its orientation the AOV.
  Result<render::Image> render(const Strands& strands, project::ViewSide side,
                               const GroomLook& look, const PhotoFraming& framing);
  const render::VulkanContext& context() const;

 private:
  struct Impl;
  explicit SuiteRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Writes an RGB PNG (no alpha channel) of image.rgba, atomically. Io error naming the path.
Status write_photo(const render::Image& image, const std::filesystem::path& path);

}  // namespace coif::fidelity
