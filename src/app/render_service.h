#pragma once
// The 3D view's hair renderer on its own thread. A frame on lavapipe takes from tens of
// milliseconds (level of detail) to seconds (100k strands at full quality), so the UI thread
// only posts requests and picks up finished images; the window never waits for the renderer.
// The thread owns its HairRenderer (and so its own Vulkan device): nothing Vulkan is shared
// with the window's context.
//
// Requests supersede each other: when the camera moves, only the newest pending request is
// rendered. Results carry the request's id so the UI knows which camera and which hair an
// image shows.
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

struct RenderRequest {
  std::uint64_t id = 0;
  std::shared_ptr<const Strands> strands;           ///< null: no hair
  std::shared_ptr<const head::MeshArrays> head;     ///< null: no head
  /// Level of detail: the strands to draw (sorted indices), null for all of them.
  std::shared_ptr<const std::vector<std::uint32_t>> subset;
  render::Camera camera;
  render::RenderSettings settings;
};

struct RenderResult {
  std::uint64_t id = 0;
  render::Image image;
  double wall_ms = 0;  ///< render() call, wall clock (the level of detail's measure)
};

class RenderService {
 public:
  explicit RenderService(render::ContextOptions options);
  ~RenderService();
  RenderService(const RenderService&) = delete;
  RenderService& operator=(const RenderService&) = delete;

  /// Replaces any pending request.
  void request(RenderRequest request);
  /// The newest finished frame since the last call, if any.
  std::optional<RenderResult> take();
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
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<RenderRequest> pending_;
  std::optional<RenderResult> done_;
  std::optional<Error> error_;
  bool rendering_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace coif::app
