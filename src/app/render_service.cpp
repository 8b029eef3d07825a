#include "render_service.h"

#include <chrono>

#include "coif/core/log.h"
#include "coif/render/preview_renderer.h"

namespace coif::app {
namespace {

// One of the two renderers behind the same request/result loop.
class Engine {
 public:
  virtual ~Engine() = default;
  virtual Result<render::Image> render(const RenderRequest& req) = 0;
};

render::Scene scene_of(const RenderRequest& req) {
  render::Scene scene;
  scene.strands = req.strands && req.strands->strand_count() > 0 ? req.strands.get() : nullptr;
  if (req.subset) scene.strand_subset = *req.subset;
  if (req.head) {
    scene.head_positions = req.head->positions;
    scene.head_indices = req.head->indices;
  }
  return scene;
}

class FullEngine final : public Engine {
 public:
  explicit FullEngine(render::HairRenderer r) : renderer_(std::move(r)) {}
  Result<render::Image> render(const RenderRequest& req) override {
    return renderer_.render(scene_of(req), req.camera, req.settings);
  }

 private:
  render::HairRenderer renderer_;
};

class PreviewEngine final : public Engine {
 public:
  static Result<std::unique_ptr<PreviewEngine>> create(const render::ContextOptions& options) {
    auto ctx = render::create_vulkan_context(options);
    if (!ctx) return ctx.error();
    auto e = std::unique_ptr<PreviewEngine>(new PreviewEngine(std::move(*ctx)));
    auto p = render::PreviewRenderer::create(e->ctx_);
    if (!p) return p.error();
    e->preview_.emplace(std::move(*p));
    return e;
  }
  Result<render::Image> render(const RenderRequest& req) override {
    // The hair is uploaded once per new groom (or head, or subset), not once per frame.
    if (!uploaded_ || req.strands != strands_ || req.head != head_ || req.subset != subset_) {
      uploaded_ = false;
      COIF_TRY(preview_->set_scene(scene_of(req)));
      strands_ = req.strands, head_ = req.head, subset_ = req.subset;
      uploaded_ = true;
    }
    return preview_->render(req.camera, req.settings);
  }

 private:
  explicit PreviewEngine(render::VulkanContext ctx) : ctx_(std::move(ctx)) {}
  render::VulkanContext ctx_;  // before preview_: destroyed after it
  std::optional<render::PreviewRenderer> preview_;
  bool uploaded_ = false;
  std::shared_ptr<const Strands> strands_;
  std::shared_ptr<const head::MeshArrays> head_;
  std::shared_ptr<const std::vector<std::uint32_t>> subset_;
};

Result<std::unique_ptr<Engine>> make_engine(RenderEngine kind, const render::ContextOptions& options) {
  if (kind == RenderEngine::Preview) {
    auto e = PreviewEngine::create(options);
    if (!e) return e.error();
    return std::unique_ptr<Engine>(std::move(*e));
  }
  auto r = render::HairRenderer::create(options);
  if (!r) return r.error();
  return std::unique_ptr<Engine>(std::make_unique<FullEngine>(std::move(*r)));
}

}  // namespace

RenderService::RenderService(render::ContextOptions options, RenderEngine engine)
    : options_(std::move(options)), engine_(engine) {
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

std::optional<RenderResult> RenderService::take_waiting(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  done_cv_.wait_for(lock, timeout, [&] { return stop_ || done_ || (!rendering_ && !pending_); });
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
  std::unique_ptr<Engine> engine;
  {
    auto made = make_engine(engine_, options_);
    std::lock_guard lock(mutex_);
    if (made) {
      engine = std::move(*made);
    } else {
      error_ = made.error();
      log::error("3D view{}: {}", engine_ == RenderEngine::Preview ? " preview" : "",
                 made.error().message);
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
    if (engine) {
      const auto t0 = std::chrono::steady_clock::now();
      auto image = engine->render(req);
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
    done_cv_.notify_all();
    idle_.notify_all();
  }
  done_cv_.notify_all();
  idle_.notify_all();
}

}  // namespace coif::app
