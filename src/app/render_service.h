#pragma once
// A renderer of the 3D view (or of the photo views' hair) on its own thread: the full-quality
// HairRenderer (seconds a frame on lavapipe) or the preview pass (render/preview_renderer.h,
// tens of milliseconds), so the UI thread only posts requests and picks up finished images.
// The app runs one service of each kind for the 3D view, so a preview is drawn while a full
// frame is still being rendered. The thread owns its renderer and its own Vulkan device:
// nothing Vulkan is shared with the window's context or with the other service.
//
// Requests supersede each other: when the camera moves, only the newest pending request is
// rendered. Results carry the request's id so the UI knows which camera and which hair an
// image shows.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/head/mesh_arrays.h"
#include "coif/render/hair_renderer.h"

namespace coif::app {

/// What a service renders with.
enum class RenderEngine { Full, Preview };

struct RenderRequest {
  std::uint64_t id = 0;
  std::shared_ptr<const Strands> strands;           ///< null: no hair
  std::shared_ptr<const head::MeshArrays> head;     ///< null: no head
  /// The strands to draw (sorted indices), null for all of them. The preview uploads the hair
  /// again only when strands, head or subset are other objects than the last request's.
  std::shared_ptr<const std::vector<std::uint32_t>> subset;
  render::Camera camera;
  render::RenderSettings settings;
};

struct RenderResult {
  std::uint64_t id = 0;
  render::Image image;
  double wall_ms = 0;  ///< render() call (and the preview's upload of new hair), wall clock
};

class RenderService {
 public:
  explicit RenderService(render::ContextOptions options, RenderEngine engine = RenderEngine::Full);
  ~RenderService();
  RenderService(const RenderService&) = delete;
  RenderService& operator=(const RenderService&) = delete;

  /// Replaces any pending request.
  void request(RenderRequest request);
  /// The newest finished frame since the last call, if any.
  std::optional<RenderResult> take();
  /// As take(), waiting up to `timeout` for a frame when none is ready and one is pending or
  /// being rendered (the 3D view waits for the preview of the camera it is about to show).
  std::optional<RenderResult> take_waiting(std::chrono::milliseconds timeout);
  /// A request is pending or being rendered.
  bool busy() const;
  /// The renderer's creation or the last frame's error, if any (shown in the status line).
  std::optional<Error> error() const;
  /// Blocks until nothing is pending or rendering (tests, screenshots, quitting).
  void wait_idle();
  /// Messages the validation layer counted on the renderer's device.
  int validation_messages() const;

 private:
  void run();
  render::ContextOptions options_;
  RenderEngine engine_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_, done_cv_;
  std::optional<RenderRequest> pending_;
  std::optional<RenderResult> done_;
  std::optional<Error> error_;
  bool rendering_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace coif::app
