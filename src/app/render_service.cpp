#include "render_service.h"

#include <chrono>

#include "coif/core/log.h"

namespace coif::app {

RenderService::RenderService(render::ContextOptions options) : options_(std::move(options)) {
  if (!options_.validation_log) options_.validation_log = std::make_shared<render::ValidationLog>();
  thread_ = std::thread([this] { run(); });
}

RenderService::~RenderService() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void RenderService::request(RenderRequest request) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(request);
  }
  wake_.notify_one();
}

std::optional<RenderResult> RenderService::take() {
  std::lock_guard lock(mutex_);
  std::optional<RenderResult> r = std::move(done_);
  done_.reset();
  return r;
}

bool RenderService::busy() const {
  std::lock_guard lock(mutex_);
  return rendering_ || pending_.has_value();
}

std::optional<Error> RenderService::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void RenderService::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return stop_ || (!rendering_ && !pending_); });
}

int RenderService::validation_messages() const { return options_.validation_log->count(); }

void RenderService::run() {
  std::optional<render::HairRenderer> renderer;
  {
    auto made = render::HairRenderer::create(options_);
    std::lock_guard lock(mutex_);
    if (made) {
      renderer.emplace(std::move(*made));
    } else {
      error_ = made.error();
      log::error("3D view: {}", made.error().message);
    }
  }
  for (;;) {
    RenderRequest req;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) break;
      req = std::move(*pending_);
      pending_.reset();
      rendering_ = true;
    }
    std::optional<RenderResult> result;
    std::optional<Error> failure;
    if (renderer) {
      render::Scene scene;
      scene.strands = req.strands && req.strands->strand_count() > 0 ? req.strands.get() : nullptr;
      if (req.subset) scene.strand_subset = *req.subset;
      if (req.head) {
        scene.head_positions = req.head->positions;
        scene.head_indices = req.head->indices;
      }
      const auto t0 = std::chrono::steady_clock::now();
      auto image = renderer->render(scene, req.camera, req.settings);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (image) result = RenderResult{req.id, std::move(*image), ms};
      else failure = image.error();
    }
    {
      std::lock_guard lock(mutex_);
      if (result) done_ = std::move(result);
      if (failure) error_ = failure;
      else if (result) error_.reset();
      rendering_ = false;
    }
    idle_.notify_all();
  }
  idle_.notify_all();
}

}  // namespace coif::app
