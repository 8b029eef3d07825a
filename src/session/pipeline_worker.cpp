#include "coif/session/pipeline_worker.h"

#include <exception>

#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "coif/sketch/sketch.h"

namespace coif::session {

using pipeline::PipelineStage;
using project::Stage;
using project::StageMask;

std::string_view to_string(CellState s) {
  switch (s) {
    case CellState::Free: return "free";
    case CellState::Surface: return "surface";
    case CellState::Scalp: return "scalp";
    case CellState::Skin: return "skin";
    case CellState::Body: return "body";
    case CellState::Deleted: return "deleted";
    case CellState::Selected: return "selected";
    case CellState::Hidden: return "hidden";
  }
  return "?";
}

std::string_view to_string(UpdateOutcome o) {
  switch (o) {
    case UpdateOutcome::Done: return "done";
    case UpdateOutcome::Failed: return "failed";
    case UpdateOutcome::Cancelled: return "cancelled";
    case UpdateOutcome::Superseded: return "superseded";
  }
  return "?";
}

CellState cell_state(volume::CellKind kind, std::uint8_t marks) {
  if (marks & volume::kHidden) return CellState::Hidden;
  if (marks & volume::kDeleted) return CellState::Deleted;
  if (marks & volume::kSelected) return CellState::Selected;
  switch (kind) {
    case volume::CellKind::Free: return CellState::Free;
    case volume::CellKind::Surface: return CellState::Surface;
    case volume::CellKind::Scalp: return CellState::Scalp;
    case volume::CellKind::Skin: return CellState::Skin;
    case volume::CellKind::Body: return CellState::Body;
  }
  return CellState::Free;
}

bool supersede_cancels(StageMask new_dirty, int running_stage) {
  int first = -1;
  for (int i = 0; i < project::kStageCount; ++i)
    if (new_dirty & (StageMask{1} << i)) {
      first = i;
      break;
    }
  if (first < 0 || first == int(Stage::Render)) return false;  // nothing the pipeline computes
  // The head load cannot stop midway: a cancel during it takes effect right after, when the
  // head is loaded and kept, so it loses nothing.
  if (running_stage <= int(PipelineStage::Head)) return true;
  return first + 1 <= running_stage;  // +1: the pipeline reports the head first
}

bool PipelineSnapshot::complete() const {
  if (outcome != UpdateOutcome::Done) return false;
  for (bool c : current)
    if (!c) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------

namespace {

// Pipeline stage of a document stage (the pipeline reports the head first).
int pipeline_index(Stage s) { return int(s) + 1; }

glm::vec3 to_float(const glm::dvec3& v) { return glm::vec3(v); }

DrawMesh head_mesh(const head::HeadModel& head) {
  DrawMesh m;
  m.name = "head";
  const head::TriMesh& mesh = head.mesh();
  m.positions.reserve(mesh.n_vertices());
  m.normals.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const auto& n = mesh.normal(v);
    m.positions.emplace_back(float(p[0]), float(p[1]), float(p[2]));
    m.normals.emplace_back(float(n[0]), float(n[1]), float(n[2]));
  }
  m.indices.reserve(3 * mesh.n_faces());
  for (auto f : mesh.faces())
    for (auto v : f.vertices()) m.indices.push_back(std::uint32_t(v.idx()));
  return m;
}

std::vector<DrawMesh> surface_meshes(const pipeline::Pipeline& p) {
  std::vector<DrawMesh> out;
  const auto views = p.surface_views();
  out.reserve(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    const volume::SurfaceView& s = views[i];
    DrawMesh m;
    m.name = "surfaces[" + std::to_string(i) + "]";
    m.positions.reserve(s.vertices.size());
    for (const auto& v : s.vertices) m.positions.push_back(to_float(v));
    m.flow.reserve(s.flow.size());
    for (const auto& f : s.flow) {
      const double len = glm::length(f);
      m.flow.push_back(len > 0 ? to_float(f / len) : glm::vec3(0.0f));
    }
    m.indices.reserve(3 * s.triangles.size());
    for (const auto& t : s.triangles)
      for (int k = 0; k < 3; ++k) m.indices.push_back(std::uint32_t(t[k]));
    out.push_back(std::move(m));
  }
  return out;
}

VolumeCells volume_cells(const volume::Volume& v) {
  VolumeCells c;
  c.dims = v.grid.dims;
  c.origin = glm::vec3(v.grid.origin);
  c.cell_size = float(v.grid.cell);
  c.kind = v.kind;
  c.marks = v.marks;
  c.state.resize(v.kind.size());
  for (std::size_t i = 0; i < v.kind.size(); ++i) c.state[i] = cell_state(v.kind[i], v.marks[i]);
  return c;
}

std::vector<ViewField> view_fields(const pipeline::Pipeline& p) {
  std::vector<ViewField> out;
  // One per view of the document even when the pipeline's list is shorter (no later view
  // needs a field).
  out.resize(p.document().views.size());
  const auto& fields = p.view_fields();
  for (std::size_t i = 0; i < fields.size() && i < out.size(); ++i) {
    out[i].width = fields[i].width;
    out[i].height = fields[i].height;
    out[i].angle = fields[i].angle;
    out[i].confidence = fields[i].confidence;
  }
  return out;
}

std::vector<ViewMask> view_masks(const pipeline::Pipeline& p) {
  std::vector<ViewMask> out(p.document().views.size());
  const pipeline::PhotoMasks& masks = p.photo_masks();
  const auto& states = masks.states();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (i < states.size()) {
      out[i].used = states[i].used;
      out[i].method = states[i].method;
      out[i].skipped = states[i].skipped;
    }
    if (const imaging::HairMask* m = masks.mask(i); m && !m->empty()) {
      out[i].width = m->width;
      out[i].height = m->height;
      out[i].hair = m->pixels;
    }
  }
  return out;
}

// The pipeline's own splines, sampled for drawing (none before the sketch stage has run).
std::vector<StrokeCurves> stroke_curves(const pipeline::Pipeline& p) {
  std::vector<StrokeCurves> out;
  const sketch::Sketch* sketch = p.sketch();
  if (sketch == nullptr) return out;
  constexpr int kSamplesPerSegment = 12;
  for (std::size_t v = 0; v < sketch->views.size(); ++v) {
    const auto& strokes = sketch->views[v].strokes;
    for (std::size_t s = 0; s < strokes.size(); ++s) {
      StrokeCurves c;
      c.view = int(v);
      c.stroke = int(s);
      for (const auto& q : sketch::sample_by_parameter(strokes[s].photo.curve, kSamplesPerSegment))
        c.photo.emplace_back(float(q.x), float(q.y));
      for (const auto& q : strokes[s].photo.control) c.control.emplace_back(float(q.x), float(q.y));
      for (const auto& q : sketch::sample_by_parameter(strokes[s].lifted.curve, kSamplesPerSegment))
        c.lifted.push_back(to_float(q));
      for (const auto& q : strokes[s].lifted.curve.points) c.lifted_control.push_back(to_float(q));
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

class PipelineWorker::Reporter final : public Progress {
 public:
  void begin(std::string_view stage) override {
    std::lock_guard lock(mutex_);
    stage_ = std::string(stage);
    fraction_.store(0.0);
    index_ = -1;
    for (int i = 0; i < pipeline::kPipelineStageCount; ++i)
      if (pipeline::to_string(PipelineStage(i)) == stage) index_ = i;
  }
  void update(double fraction) override { fraction_.store(fraction, std::memory_order_relaxed); }
  void end() override { fraction_.store(1.0, std::memory_order_relaxed); }

  void reset() {
    std::lock_guard lock(mutex_);
    stage_.clear();
    index_ = -1;
    fraction_.store(0.0);
    reset_cancel();
  }
  std::string stage() const {
    std::lock_guard lock(mutex_);
    return stage_;
  }
  int index() const {
    std::lock_guard lock(mutex_);
    return index_;
  }
  double fraction() const { return fraction_.load(std::memory_order_relaxed); }

 private:
  mutable std::mutex mutex_;
  std::string stage_;
  int index_ = -1;
  std::atomic<double> fraction_{0.0};
};

PipelineWorker::PipelineWorker(pipeline::PipelineOptions options)
    : reporter_(std::make_unique<Reporter>()) {
  // A named empty document (not a temporary): GCC 12 warns of an uninitialised std::map when
  // a value-initialised Document is moved straight into the constructor.
  project::Document empty;
  pipeline_ = std::make_unique<pipeline::Pipeline>(std::move(empty), options);
  thread_ = std::thread([this] { run(); });
}

PipelineWorker::~PipelineWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    pending_.reset();
    reporter_->request_cancel();
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void PipelineWorker::submit(project::Document doc, StageMask dirty, std::uint64_t revision) {
  {
    std::lock_guard lock(mutex_);
    if (pending_) {
      dirty |= pending_->dirty;  // the superseded submission's invalidations still apply
    } else {
      pending_.emplace();
      pending_->options = std::exchange(early_options_, std::nullopt);
    }
    pending_->doc = std::move(doc);
    pending_->dirty = dirty;
    pending_->revision = revision;
    last_submitted_ = std::max(last_submitted_, revision);
    submitted_ = true;
    if (running_) {
      // Cancel when the edit invalidates the stage being computed (or an earlier one): that
      // work would be redone anyway. A later-stage edit lets the running update finish.
      if (supersede_cancels(dirty, reporter_->index())) reporter_->request_cancel();
    }
  }
  changed_.notify_all();
}

void PipelineWorker::set_options(pipeline::PipelineOptions options) {
  {
    std::lock_guard lock(mutex_);
    if (!submitted_) {  // nothing to update yet: keep them for the first submission
      early_options_ = options;
      return;
    }
    if (!pending_) {
      pending_.emplace();
      pending_->revision = last_submitted_;
    }
    pending_->options = options;
  }
  changed_.notify_all();
}

std::shared_ptr<const PipelineSnapshot> PipelineWorker::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

WorkerProgress PipelineWorker::progress() const {
  std::lock_guard lock(mutex_);
  WorkerProgress p;
  p.busy = running_ || pending_.has_value();
  if (running_) {
    p.stage = reporter_->stage();
    p.stage_index = reporter_->index();
    p.fraction = reporter_->fraction();
    p.revision = running_revision_;
  }
  return p;
}

bool PipelineWorker::busy() const {
  std::lock_guard lock(mutex_);
  return running_ || pending_.has_value();
}

void PipelineWorker::pause() {
  std::lock_guard lock(mutex_);
  paused_ = true;
}

void PipelineWorker::resume() {
  {
    std::lock_guard lock(mutex_);
    paused_ = false;
  }
  changed_.notify_all();
}

void PipelineWorker::cancel() {
  std::lock_guard lock(mutex_);
  pending_.reset();
  if (running_) {
    user_cancel_ = true;
    reporter_->request_cancel();
  }
}

bool PipelineWorker::wait_for(std::uint64_t revision, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] {
    return !running_ && !pending_ && latest_ && latest_->revision >= revision;
  });
}

void PipelineWorker::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stop_ || (pending_.has_value() && !paused_); });
    if (stop_) return;
    Job job = std::move(*pending_);
    pending_.reset();
    running_ = true;
    running_revision_ = job.revision;
    user_cancel_ = false;
    reporter_->reset();  // a cancel meant for the previous update must not stop this one
    lock.unlock();
    run_job(std::move(job));
    lock.lock();
    running_ = false;
    changed_.notify_all();
  }
}

void PipelineWorker::run_job(Job job) {
  pipeline::Pipeline& p = *pipeline_;
  if (job.options) p.set_options(*job.options);
  if (job.doc) p.set_document(std::move(*job.doc), job.dirty);
  else p.mark_dirty(job.dirty);
  ++updates_started_;

  const auto t0 = std::chrono::steady_clock::now();
  Status status;
  try {
    status = p.update(*reporter_);
  } catch (const std::exception& e) {
    // A bug or an allocation failure: report it and rebuild everything next time.
    status = internal_error(std::string("the pipeline stopped: ") + e.what());
    p.mark_dirty(project::kAllStages);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  UpdateOutcome outcome = UpdateOutcome::Done;
  if (!status) {
    outcome = UpdateOutcome::Failed;
    if (status.error().kind == ErrorKind::Cancelled || reporter_->cancelled()) {
      std::lock_guard lock(mutex_);
      outcome = user_cancel_ ? UpdateOutcome::Cancelled : UpdateOutcome::Superseded;
      if (outcome == UpdateOutcome::Superseded)
        status = cancelled("superseded by a newer edit");
      else if (status.error().kind != ErrorKind::Cancelled)
        status = cancelled();
    }
  }
  auto snap = make_snapshot(job, status, outcome, seconds);
  std::lock_guard lock(mutex_);
  latest_ = std::move(snap);
}

std::shared_ptr<const PipelineSnapshot> PipelineWorker::make_snapshot(const Job& job,
                                                                      const Status& status,
                                                                      UpdateOutcome outcome,
                                                                      double seconds) {
  const pipeline::Pipeline& p = *pipeline_;
  std::shared_ptr<const PipelineSnapshot> prev;
  {
    std::lock_guard lock(mutex_);
    prev = latest_;
  }
  auto s = std::make_shared<PipelineSnapshot>();
  s->revision = job.revision;
  s->status = status;
  s->outcome = outcome;
  s->update_seconds = seconds;
  s->reports = p.reports();
  if (prev) {  // start from the previous parts: stale until proven current below
    s->head = prev->head;
    s->view_fields = prev->view_fields;
    s->curves = prev->curves;
    s->surfaces = prev->surfaces;
    s->volume = prev->volume;
    s->view_masks = prev->view_masks;
    s->strands = prev->strands;
    s->grown_strand_count = prev->grown_strand_count;
  }

  const StageMask dirty = p.dirty();
  const std::string failed_stage = status ? std::string() : reporter_->stage();
  // The head is loaded unless this update failed while loading it.
  const bool head_ok = status || failed_stage != "head" ||
                       p.report(PipelineStage::Head).ran_last_update;
  // Only a stage that is not dirty has an output the accessors may read.
  auto valid = [&](Stage st) { return head_ok && !project::has_stage(dirty, st); };
  auto ran = [&](PipelineStage st) { return p.report(st).ran_last_update; };
  auto current_before = [&](PipelineStage st) { return prev && prev->current[int(st)]; };

  if (head_ok && (ran(PipelineStage::Head) || !s->head || !current_before(PipelineStage::Head)))
    s->head = std::make_shared<const DrawMesh>(head_mesh(p.head()));
  s->current[int(PipelineStage::Head)] = head_ok;

  // For each stage: rebuild its part when it ran now, or when it is valid but the previous
  // snapshot's part was stale (an earlier update failed before it); otherwise keep the part.
  auto refresh = [&](Stage st, auto build) {
    const PipelineStage ps = PipelineStage(pipeline_index(st));
    const bool ok = valid(st);
    if (ok && (ran(ps) || !current_before(ps))) build();
    s->current[int(ps)] = ok;
  };
  refresh(Stage::Imaging, [&] {
    s->view_fields = std::make_shared<const std::vector<ViewField>>(view_fields(p));
  });
  refresh(Stage::Sketch, [&] {
    s->curves = std::make_shared<const std::vector<StrokeCurves>>(stroke_curves(p));
  });
  refresh(Stage::Surfaces, [&] {
    s->surfaces = std::make_shared<const std::vector<DrawMesh>>(surface_meshes(p));
  });
  refresh(Stage::Volume, [&] {
    s->volume = std::make_shared<const VolumeCells>(volume_cells(p.volume()));
    s->view_masks = std::make_shared<const std::vector<ViewMask>>(view_masks(p));
  });
  refresh(Stage::Field, [] {});
  refresh(Stage::Growth, [&] { s->grown_strand_count = p.grown_strands().strand_count(); });
  refresh(Stage::Styling, [&] { s->strands = std::make_shared<const Strands>(p.strands()); });
  return s;
}

}  // namespace coif::session
