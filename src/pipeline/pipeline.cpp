#include "coif/pipeline/pipeline.h"

#include <algorithm>
#include <cassert>
#include <chrono>

#include <fmt/format.h>

#include "coif/core/log.h"
#include "coif/field/photo_constraints.h"
#include "coif/growth/growth_settings.h"
#include "coif/volume/head_body.h"
#include "coif/pipeline/photo_masks.h"
#include "hair_probe.h"
#include "hair_shaping.h"
#include "coif/volume/part_line.h"
#include "coif/pipeline/project_volume.h"
#include "coif/volume/constraints.h"
#include "coif/volume/photo_hull.h"
#include "coif/volume/volume_edit.h"
#include "coif/volume/voxelize.h"

#if COIF_PIPELINE_HAS_SURFACES
#include "coif/sketch/alignment.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/stroke_spline.h"
#include "coif/sketch/view_frame.h"
#include "coif/surfaces/build.h"
#include "coif/surfaces/templates.h"
#endif
#if COIF_PIPELINE_HAS_STYLING
#include "coif/styling/context.h"
#include "coif/styling/styling_step.h"
#endif

namespace coif::pipeline {

using project::Stage;
using project::StageMask;

std::string_view to_string(PipelineStage s) {
  switch (s) {
    case PipelineStage::Head: return "head";
    case PipelineStage::Imaging: return "imaging";
    case PipelineStage::Sketch: return "sketch";
    case PipelineStage::Surfaces: return "surfaces";
    case PipelineStage::Volume: return "volume";
    case PipelineStage::Field: return "field";
    case PipelineStage::Growth: return "growth";
    case PipelineStage::Styling: return "styling";
  }
  return "?";
}

namespace {

// The stage's own progress bar: inner stages' begin/end (a solve, "follicles") are folded into
// it, their fractions forwarded, and a cancel of the outer progress reaches them.
class InnerProgress final : public Progress {
 public:
  explicit InnerProgress(Progress& outer) : outer_(outer) {
    if (outer.cancelled()) request_cancel();
  }
  void begin(std::string_view) override {}
  void update(double fraction) override {
    outer_.update(fraction);
    if (outer_.cancelled()) request_cancel();
  }
  void end() override {}

 private:
  Progress& outer_;
};

Result<head::HeadModel> load_head(const project::Document& doc) {
  if (doc.head.kind == project::HeadKind::Canonical) return head::HeadModel::canonical();
  head::ScalpSpec spec;
  spec.vertices = doc.head.scalp.vertices;
  spec.uv_range = doc.head.scalp.uv_range;
  auto h = head::HeadModel::load(project::resolve_path(doc, doc.head.mesh), spec);
  if (!h) h.error().prepend("head.mesh");
  return h;
}

PipelineStage pipeline_stage(Stage s) {
  return static_cast<PipelineStage>(static_cast<int>(s) + 1);
}

field::FieldOptions field_options(const project::FieldParams& p) {
  field::FieldOptions o;
  o.preconditioner = p.solver == project::SolverKind::Jacobi ? field::Preconditioner::Jacobi
                                                             : field::Preconditioner::Multigrid;
  o.tolerance = p.tolerance;
  o.max_iterations = p.max_iterations;
  return o;
}

bool same_grid(const volume::Grid& a, const volume::Grid& b) {
  return a.origin == b.origin && a.cell == b.cell && a.dims == b.dims;
}

}  // namespace

struct Pipeline::Impl {
  project::Document doc;
  PipelineOptions options;
  StageMask dirty = project::kAllStages;

  std::optional<head::HeadModel> head;
  std::optional<project::Head> head_key;     // doc.head the model was loaded from
  std::optional<std::filesystem::path> head_base;
  int head_generation = 0;

  std::vector<imaging::OrientationField> fields;
#if COIF_PIPELINE_HAS_SURFACES
  std::optional<sketch::Sketch> sketch;
  std::vector<surfaces::GuideSurface> surfaces;
#endif
  bool surfaces_done = false;

  std::optional<volume::Volume> base_volume;  // after make_volume: the costly body removal
  int base_head_generation = -1;
  std::optional<volume::Volume> volume;
  PhotoMasks masks;  // the hull's hair masks, cached per photo across updates

  field::FieldSolver solver;
  // The solve with the photos' soft targets (its own solver: the screened system has its own
  // hierarchy, and both warm-start from their own last solution).
  field::FieldSolver photo_solver;
  // Orientation fields the imaging stage skipped (views without strokes that need snapping)
  // but the photo constraints read; dropped with the imaging stage's.
  std::vector<imaging::OrientationField> photo_fields;
  std::optional<project::FieldParams> solver_params;
  std::optional<field::OrientationField> field;

  std::optional<Strands> grown, styled;
  growth::GrowOptions grow_options;  // of the last growth run: styling grows new strands alike
  StageReport reports[kPipelineStageCount];

  Impl(project::Document d, PipelineOptions o) : doc(std::move(d)), options(o) {
    for (int i = 0; i < kPipelineStageCount; ++i) reports[i].stage = PipelineStage(i);
#if !COIF_PIPELINE_HAS_SURFACES
    reports[int(PipelineStage::Imaging)].available = false;
    reports[int(PipelineStage::Sketch)].available = false;
    reports[int(PipelineStage::Surfaces)].available = false;
#endif
#if !COIF_PIPELINE_HAS_STYLING
    reports[int(PipelineStage::Styling)].available = false;
#endif
  }

  std::vector<volume::SurfaceView> surface_views() const {
    std::vector<volume::SurfaceView> v;
#if COIF_PIPELINE_HAS_SURFACES
    for (const auto& s : surfaces) v.push_back({s.vertices, s.triangles, s.flow});
#endif
    return v;
  }

  void drop_from(Stage s) {
    if (s <= Stage::Imaging) {
      fields.clear();
      photo_fields.clear();
    }
#if COIF_PIPELINE_HAS_SURFACES
    if (s <= Stage::Sketch) sketch.reset();
    if (s <= Stage::Surfaces) surfaces.clear();
#endif
    if (s <= Stage::Surfaces) surfaces_done = false;
    if (s <= Stage::Volume) volume.reset();
    if (s <= Stage::Field) field.reset();
    if (s <= Stage::Growth) grown.reset();
    if (s <= Stage::Styling) styled.reset();
  }

  Status run_head() {
    auto h = load_head(doc);
    if (!h) return h.error();
    head = std::move(*h);
    head_key = doc.head;
    head_base = doc.base_dir;
    ++head_generation;
    auto& r = reports[int(PipelineStage::Head)];
    r.sizes = {{"vertices", double(head->mesh().n_vertices())},
               {"triangles", double(head->mesh().n_faces())},
               {"scalp_cm2", head->scalp_area()}};
    return {};
  }

  Status run_imaging(Progress& progress) {
#if COIF_PIPELINE_HAS_SURFACES
    auto computed = sketch::compute_view_fields(doc, progress);
    if (!computed) return computed.error();
    fields = std::move(*computed);
#endif
    double pixels = 0;
    int with = 0;
    for (const auto& f : fields)
      if (!f.empty()) {
        ++with;
        pixels += double(f.width) * f.height;
      }
    reports[int(PipelineStage::Imaging)].sizes = {
        {"views", double(doc.views.size())}, {"fields", double(with)}, {"pixels", pixels}};
    return {};
  }

  Status run_sketch() {
    double strokes = 0;
#if COIF_PIPELINE_HAS_SURFACES
    // Strokes off the head are lifted onto the photo hull, so the masks come first (cached per
    // photo: the volume stage's own update below finds them computed). Mask edits and hull
    // settings therefore dirty the sketch (project/dirty.cpp).
    sketch::SketchOptions options = sketch::sketch_options(doc);
    if (doc.volume.hull.enabled) {
      masks.update(doc, *head, head_generation);
      options.hair = hair_probes(doc, masks);
    }
    auto s = sketch::build_sketch(doc, *head, fields, options);
    if (!s) return s.error();
    sketch = std::move(*s);
    for (const auto& v : sketch->views) strokes += double(v.strokes.size());
#endif
    reports[int(PipelineStage::Sketch)].sizes = {{"strokes", strokes}};
    return {};
  }

  Status run_surfaces() {
#if COIF_PIPELINE_HAS_SURFACES
    const surfaces::TemplateLibrary library = surfaces::default_template_library(doc.base_dir);
    auto s = surfaces::build_guide_surfaces(doc, *sketch, library);
    if (!s) return s.error();
    surfaces = std::move(*s);
#else
    if (!doc.surfaces.empty() || !doc.templates.empty())
      log::warning("this build of Coif has no surfaces stage: the project's {} guide surfaces "
                   "and {} templates are ignored",
                   doc.surfaces.size(), doc.templates.size());
#endif
    surfaces_done = true;
    double triangles = 0;
    const auto views = surface_views();
    for (const auto& v : views) triangles += double(v.triangles.size());
    reports[int(PipelineStage::Surfaces)].sizes = {{"surfaces", double(views.size())},
                                                   {"triangles", triangles}};
    return {};
  }

  Status run_volume(Progress& progress) {
    const auto views = surface_views();
    // The masks first: the automatic box reaches as far as the photos show hair.
    AutoBoxHints hints;
    hints.hair_length = doc.parameters.growth.length;
    if (doc.volume.hull.enabled) {
      masks.update(doc, *head, head_generation);
      masks.hair_extent(hints.hair_min, hints.hair_max);
    }
    auto spec = volume_spec(doc.volume, *head, views, hints);
    if (!spec) return spec.error();
    auto grid = volume::make_grid(*spec);
    if (!grid) {
      grid.error().prepend("volume");
      return grid.error();
    }
    volume::HeadBody body(*head);
    if (!base_volume || base_head_generation != head_generation ||
        !same_grid(base_volume->grid, *grid)) {
      auto v = volume::make_volume(*spec, &body, progress);
      if (!v) {
        v.error().prepend("volume");
        return v.error();
      }
      base_volume = std::move(*v);
      base_head_generation = head_generation;
    }
    volume::Volume v = *base_volume;
    const auto edits = volume_edits(doc.volume.edits);
    if (auto s = volume::apply_edits(v, edits); !s) {
      s.error().prepend("volume.edits");
      return s.error();
    }
    auto vox = volume::voxelize_surfaces(v, views, progress);
    if (!vox) return vox.error();
    // The visual hull after the surfaces (their cells are spared) and with the pruning edits
    // already replayed (apply_edits starts from clear marks; carving is its own mark, so the
    // order of the two does not change which cells end up walls).
    double hull_views = 0;
    if (doc.volume.hull.enabled) {
      const std::vector<volume::HullView> hv = masks.hull_views();
      hull_views = double(hv.size());
      if (!hv.empty()) {
        const volume::HullResult r = volume::carve_photo_hull(v, hv, doc.volume.hull.margin);
        if (!r.applied)
          log::warning("volume.hull: the photos' hair masks would carve away all {} hair cells; "
                       "the hull is not applied (check the views' alignment and masks, or set "
                       "volume.hull.enabled to false)",
                       r.candidates);
      }
    }
    auto bc = volume::apply_body_constraints(v, body, {}, progress);
    if (!bc) return bc.error();
    // Part lines comb the scalp away from them; ties hold the field along their rings (#18).
    double part_cells = 0, tie_cells = 0;
    if (sketch) {
      const auto parts = part_lines(doc, *sketch);
      auto pl = volume::apply_part_lines(v, body, parts);
      if (!pl) return pl.error();
      part_cells = double(pl->cells);
    }
    auto ties = placed_ties(doc);
    if (!ties) return ties.error();
    std::vector<volume::TieRing> rings;
    for (const PlacedTie& t : *ties) rings.push_back(t.ring);
    auto tc = volume::apply_tie_constraints(v, rings);
    if (!tc) return tc.error();
    tie_cells = double(tc->cells);
    const volume::VolumeCounts c = volume::count_cells(v);
    reports[int(PipelineStage::Volume)].sizes = {
        {"cells", double(v.grid.count())}, {"free", double(c.free)},
        {"surface", double(c.surface)},    {"scalp", double(c.scalp)},
        {"skin", double(c.skin)},          {"body", double(c.body)},
        {"deleted", double(c.deleted)},    {"carved", double(c.carved)},
        {"hull_views", hull_views},        {"masks_computed", double(masks.computed())}};
    reports[int(PipelineStage::Volume)].sizes.push_back({"part_cells", part_cells});
    reports[int(PipelineStage::Volume)].sizes.push_back({"tie_cells", tie_cells});
    volume = std::move(v);
    return {};
  }

  // The photo constraints' view of each aligned photo whose hull mask is used and whose photo
  // weight is above 0 (field/photo_constraints.h). The views keep pointers into `fields`,
  // `photo_fields` and the masks: use them before those change.
  Result<std::vector<field::PhotoView>> photo_views(Progress& progress) {
    std::vector<field::PhotoView> out;
#if COIF_PIPELINE_HAS_SURFACES
    if (!doc.volume.hull.enabled) return out;   // no hull: no visible layer to constrain
    const auto& states = masks.states();
    photo_fields.resize(doc.views.size());
    for (std::size_t i = 0; i < doc.views.size() && i < states.size(); ++i) {
      const project::View& view = doc.views[i];
      const imaging::HairMask* mask = masks.mask(i);
      if (view.photo_weight <= 0 || !states[i].used || mask == nullptr) continue;
      const imaging::OrientationField* of =
          i < fields.size() && !fields[i].empty() ? &fields[i] : nullptr;
      if (of == nullptr) {
        if (progress.cancelled()) return cancelled();
        if (photo_fields[i].empty()) {
          auto photo = sketch::load_view_photo(doc, i);
          if (!photo) return photo.error();
          auto computed = imaging::compute_photo_orientation_field(
              *photo, sketch::orientation_params(doc.parameters.imaging));
          if (!computed) {
            computed.error().prepend(fmt::format("views[{}]", i));
            return computed.error();
          }
          photo_fields[i] = std::move(*computed);
        }
        of = &photo_fields[i];
      }
      if (of->width != mask->width || of->height != mask->height) continue;
      auto fit = sketch::resolve_alignment(view.alignment, fmt::format("views[{}].alignment", i));
      if (!fit) return fit.error();
      const project::Alignment& a = fit->alignment;
      const sketch::ViewFrame frame = sketch::view_frame(view);
      // World -> photo pixel is affine (frame, then alignment): read off the origin and axes.
      auto px = [&](const glm::dvec3& p) {
        const glm::dvec3 q = sketch::to_view(frame, p);
        return project::head_to_photo(a, {q.x, q.y});
      };
      field::PhotoView pv;
      const glm::dvec2 o = px(glm::dvec3(0.0));
      const glm::dvec2 ex = px({1, 0, 0}) - o, ey = px({0, 1, 0}) - o, ez = px({0, 0, 1}) - o;
      pv.to_x = {ex.x, ey.x, ez.x};
      pv.to_y = {ex.y, ey.y, ez.y};
      pv.offset = o;
      pv.toward = frame.toward;
      pv.width = of->width;
      pv.height = of->height;
      pv.angle = of->angle;
      pv.confidence = of->confidence;
      pv.mask = mask->pixels;
      pv.weight = view.photo_weight;
      pv.name = fmt::format("views[{}] ({})", i, view.photo);
      out.push_back(std::move(pv));
    }
#else
    (void)progress;
#endif
    return out;
  }

  Status run_field(Progress& progress) {
    if (!solver_params || !(*solver_params == doc.parameters.field)) {
      field::FieldOptions o = field_options(doc.parameters.field);
      solver.set_options(o);
      photo_solver.set_options(o);
      solver_params = doc.parameters.field;
    }
    // First the strokes, scalp and body alone: the photos' targets take their signs from it.
    auto f = solver.solve(*volume, progress);
    if (!f) return f.error();
    const field::FieldSolver* used = &solver;
    field::PhotoConstraintStats pst;
    auto views = photo_views(progress);
    if (!views) return views.error();
    if (!views->empty()) {
      auto targets = field::photo_constraints(*volume, *views, &*f, {}, &pst);
      if (!targets) return targets.error();
      if (!targets->empty()) {
        auto g = photo_solver.solve(*volume, &*targets, progress);
        if (!g) return g.error();
        f = std::move(g);
        used = &photo_solver;
      }
    }
    field = std::move(*f);
    const field::FieldStats& st = used->stats();
    reports[int(PipelineStage::Field)].sizes = {
        {"unknowns", double(st.unknowns)},
        {"iterations", double(std::max({st.iterations[0], st.iterations[1], st.iterations[2]}))},
        {"levels", double(st.levels)},
        {"converged", st.converged ? 1.0 : 0.0},
        {"warm", st.warm ? 1.0 : 0.0},
        {"photo_views", double(views->size())},
        {"photo_cells", double(pst.cells)}};
    return {};
  }

  Status run_growth(Progress& progress) {
    auto settings = growth::growth_settings(doc, options.strand_count);
    if (!settings) return settings.error();
    growth::GrowthStats st;
    auto s = growth::grow_hair(*head, *volume, *field, *settings, &st, progress);
    if (!s) {
      s.error().prepend("growth");
      return s.error();
    }
    grown = std::move(*s);
    grow_options = settings->grow;
    // Ties gather their regions' strands and send them on along the field (#18).
    auto ties = placed_ties(doc);
    if (!ties) return ties.error();
    auto routed = route_ties(*grown, *ties, *head, *volume, *field, settings->grow,
                             project::derive_seed(settings->grow.seed, "ties"));
    if (!routed) return routed.error();
    reports[int(PipelineStage::Growth)].sizes = {
        {"follicles", double(st.follicles.placed)},
        {"strands", double(st.grow.strands)},
        {"points", double(st.grow.points)},
        {"steps", double(st.grow.steps)},
        {"stopped_length", double(st.grow.stopped_length)},
        {"stopped_edge", double(st.grow.stopped_edge)},
        {"stopped_wall", double(st.grow.stopped_wall)},
        {"stopped_body", double(st.grow.stopped_body)},
        {"slid_body", double(st.grow.slid_body)},
        {"slid_wall", double(st.grow.slid_wall)},
        {"dropped", double(st.grow.dropped + st.grow.bald)},
        {"body_tests", double(st.grow.body_tests)},
        {"follicle_seconds", st.follicle_seconds},
        {"grow_seconds", st.grow_seconds},
        {"mean_length_cm", st.grow.mean_length},
        {"bald", double(st.grow.bald)}};
    if (!ties->empty()) {
      reports[int(PipelineStage::Growth)].sizes.push_back({"tied", double(routed->routed + routed->ended)});
      reports[int(PipelineStage::Growth)].sizes.push_back({"tie_too_short", double(routed->too_short)});
    }
    return {};
  }

  Status run_styling() {
    Strands s = *grown;
#if COIF_PIPELINE_HAS_STYLING
    styling::ToolContext ctx;
    ctx.head = &*head;
    ctx.field = &*field;
    ctx.volume = &*volume;
    ctx.growth = grow_options;
    ctx.project_seed = doc.seeds.project;
    COIF_TRY(styling::apply_styling_steps(s, doc.styling, ctx));
#else
    if (!doc.styling.empty())
      log::warning("this build of Coif has no styling stage: the project's {} styling steps are "
                   "skipped and the strands are exported as grown",
                   doc.styling.size());
#endif
    reports[int(PipelineStage::Styling)].sizes = {{"steps", double(doc.styling.size())},
                                                  {"strands", double(s.strand_count())},
                                                  {"points", double(s.point_count())}};
    styled = std::move(s);
    return {};
  }

  Status run(Stage s, Progress& progress) {
    InnerProgress inner(progress);
    switch (s) {
      case Stage::Imaging: return run_imaging(inner);
      case Stage::Sketch: return run_sketch();
      case Stage::Surfaces: return run_surfaces();
      case Stage::Volume: return run_volume(inner);
      case Stage::Field: return run_field(inner);
      case Stage::Growth: return run_growth(inner);
      case Stage::Styling: return run_styling();
      case Stage::Render: return {};
    }
    return {};
  }
};

std::vector<project::Problem> check_stage_inputs(const project::Document& doc) {
  std::vector<project::Problem> out;
#if COIF_PIPELINE_HAS_STYLING
  // The seed does not affect the checks; prepare_step's message names the step's field.
  for (std::size_t i = 0; i < doc.styling.size(); ++i)
    if (!doc.styling[i].enabled) continue;  // a disabled step is not run, so it cannot fail
    else if (auto prep = styling::prepare_step(doc.styling[i], i, 0); !prep)
      out.push_back({project::Severity::Error, prep.error().kind, "", prep.error().message});
#else
  (void)doc;
#endif
  return out;
}

Pipeline::Pipeline(project::Document doc, PipelineOptions options)
    : impl_(std::make_unique<Impl>(std::move(doc), options)) {}
Pipeline::~Pipeline() = default;
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;

const project::Document& Pipeline::document() const { return impl_->doc; }

void Pipeline::set_document(project::Document doc, StageMask dirty) {
  impl_->doc = std::move(doc);
  mark_dirty(dirty);
}

Status Pipeline::apply(const project::Command& command) {
  COIF_TRY(project::apply_command(impl_->doc, command));
  mark_dirty(project::dirty_stages(command));
  return {};
}

void Pipeline::mark_dirty(StageMask mask) {
  for (int i = 0; i < project::kStageCount; ++i)
    if (mask & (StageMask{1} << i)) {
      impl_->dirty |= project::from_stage(Stage(i));
      break;
    }
}

StageMask Pipeline::dirty() const { return impl_->dirty; }

void Pipeline::set_options(const PipelineOptions& options) {
  if (options.strand_count != impl_->options.strand_count) mark_dirty(project::stage_bit(Stage::Growth));
  impl_->options = options;
}
const PipelineOptions& Pipeline::options() const { return impl_->options; }

Status Pipeline::update(Progress& progress) { return update_through(Stage::Styling, progress); }

Status Pipeline::update_through(Stage last, Progress& progress) {
  Impl& m = *impl_;
  using clock = std::chrono::steady_clock;
  for (auto& r : m.reports) r.ran_last_update = false;
  if (project::has_stage(m.dirty, Stage::Styling))
    if (const auto problems = check_stage_inputs(m.doc); !problems.empty())
      return Error{problems.front().kind, problems.front().text()};

  // The head: reloaded when the document names another one (or a relative mesh path now
  // resolves elsewhere); everything it feeds (sketch onwards) then recomputes.
  if (!m.head || !(*m.head_key == m.doc.head) ||
      (m.doc.head.kind == project::HeadKind::Mesh && *m.head_base != m.doc.base_dir)) {
    ProgressStage stage(progress, "head");
    const auto t0 = clock::now();
    if (auto s = m.run_head(); !s) {
      m.head.reset();
      m.drop_from(Stage::Imaging);
      m.dirty = project::kAllStages;
      return s.error();
    }
    auto& r = m.reports[int(PipelineStage::Head)];
    r.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    ++r.runs;
    r.ran_last_update = true;
    m.dirty |= project::from_stage(Stage::Sketch);
  }

#if COIF_PIPELINE_HAS_SURFACES
  // A stroke edit dirties only the sketch, but the first snapping stroke of a view needs the
  // photo's orientation field, which the imaging stage skipped while the view had none.
  if (project::has_stage(m.dirty, Stage::Sketch) && !project::has_stage(m.dirty, Stage::Imaging)) {
    for (std::size_t v = 0; v < m.doc.views.size(); ++v)
      if (sketch::view_needs_field(m.doc.views[v]) && (v >= m.fields.size() || m.fields[v].empty())) {
        m.dirty |= project::from_stage(Stage::Imaging);
        break;
      }
  }
#endif
  for (int i = 0; i < int(Stage::Render) && i <= int(last); ++i) {
    const Stage s = Stage(i);
    if (!project::has_stage(m.dirty, s)) continue;
    if (progress.cancelled()) return cancelled();
    auto& r = m.reports[int(pipeline_stage(s))];
    const auto t0 = clock::now();
    Status status;
    {
      ProgressStage stage(progress, project::to_string(s));
      status = m.run(s, progress);
    }
    if (!status) {
      m.drop_from(s);
      m.dirty |= project::from_stage(s);
      return status.error();
    }
    r.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    ++r.runs;
    r.ran_last_update = true;
    m.dirty &= ~project::stage_bit(s);
  }
  if (last >= Stage::Styling) m.dirty &= ~project::stage_bit(Stage::Render);
  return {};
}

const sketch::Sketch* Pipeline::sketch() const {
#if COIF_PIPELINE_HAS_SURFACES
  return impl_->sketch ? &*impl_->sketch : nullptr;
#else
  return nullptr;
#endif
}

const head::HeadModel& Pipeline::head() const {
  assert(impl_->head);
  return *impl_->head;
}
const std::vector<imaging::OrientationField>& Pipeline::view_fields() const {
  return impl_->fields;
}
std::vector<volume::SurfaceView> Pipeline::surface_views() const { return impl_->surface_views(); }
const PhotoMasks& Pipeline::photo_masks() const { return impl_->masks; }

const volume::Volume& Pipeline::volume() const {
  assert(impl_->volume);
  return *impl_->volume;
}
const field::OrientationField& Pipeline::field() const {
  assert(impl_->field);
  return *impl_->field;
}
const Strands& Pipeline::grown_strands() const {
  assert(impl_->grown);
  return *impl_->grown;
}
const Strands& Pipeline::strands() const {
  assert(impl_->styled);
  return *impl_->styled;
}
const StageReport& Pipeline::report(PipelineStage stage) const {
  return impl_->reports[int(stage)];
}
std::vector<StageReport> Pipeline::reports() const {
  return {std::begin(impl_->reports), std::end(impl_->reports)};
}

}  // namespace coif::pipeline
