#include "coif/pipeline/photo_masks.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "coif/core/parallel.h"
#include "coif/head/mesh_arrays.h"

#if COIF_PIPELINE_HAS_SURFACES
#include "coif/sketch/alignment.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/view_frame.h"
#endif

namespace coif::pipeline {

bool view_is_aligned(const project::View& view) {
  const project::Alignment& a = view.alignment;
  return !a.landmarks.empty() || a.scale != 1.0 || a.rotation != 0.0 ||
         a.translation != glm::dvec2(0.0);
}

namespace {

// Everything the computed mask (before the brush edits) depends on.
struct MaskKey {
  std::string photo;                   // resolved path
  std::uintmax_t bytes = 0;
  std::filesystem::file_time_type modified{};
  project::MaskSource source = project::MaskSource::Auto;
  std::vector<project::Stroke> strokes;
  project::Alignment alignment;        // as resolved (landmarks fitted)
  project::ViewSide side = project::ViewSide::Front;
  double yaw = 0;
  int head_generation = -1;
  bool operator==(const MaskKey&) const = default;
};

struct ViewCache {
  std::optional<MaskKey> key;
  imaging::HairMask computed;          // before edits; empty when it could not be made
  std::string method;
  std::string failure;                 // why computed is empty
  std::optional<std::vector<project::MaskEdit>> edits_key;
  imaging::HairMask edited;
  std::string problem;                 // mask_problem of `edited`
  imaging::MaskDistance distance;
  glm::ivec4 bbox{0};                  // hair pixels' [x0, y0, x1, y1) of `edited`
  volume::HullView view;               // projection and distance, ready to carve
  std::vector<float> head_depth;       // the head's depth per map pixel (HullView::head_depth)
};

glm::ivec4 bounding_box(const imaging::HairMask& m) {
  glm::ivec4 b(m.width, m.height, 0, 0);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (m.pixels[std::size_t(y) * m.width + x]) {
        b.x = std::min(b.x, x), b.y = std::min(b.y, y);
        b.z = std::max(b.z, x + 1), b.w = std::max(b.w, y + 1);
      }
  return b;
}

std::string view_name(const project::Document& doc, std::size_t i) {
  return fmt::format("views[{}] ({})", i, doc.views[i].photo);
}

}  // namespace

struct PhotoMasks::Impl {
  std::vector<ViewCache> cache;
  std::vector<ViewMaskState> states;
  glm::dvec3 hair_lo{NAN}, hair_hi{NAN};
  int computed = 0;
};

void PhotoMasks::hair_extent(glm::dvec3& lo, glm::dvec3& hi) const {
  lo = impl_->hair_lo;
  hi = impl_->hair_hi;
}

PhotoMasks::PhotoMasks() : impl_(std::make_unique<Impl>()) {}
PhotoMasks::~PhotoMasks() = default;
PhotoMasks::PhotoMasks(PhotoMasks&&) noexcept = default;
PhotoMasks& PhotoMasks::operator=(PhotoMasks&&) noexcept = default;

const std::vector<ViewMaskState>& PhotoMasks::states() const { return impl_->states; }
int PhotoMasks::computed() const { return impl_->computed; }

const imaging::HairMask* PhotoMasks::mask(std::size_t view) const {
  if (view >= impl_->cache.size() || view >= impl_->states.size()) return nullptr;
  const ViewCache& c = impl_->cache[view];
  return c.edited.empty() ? nullptr : &c.edited;
}

std::vector<volume::HullView> PhotoMasks::hull_views() const {
  std::vector<volume::HullView> out;
  for (std::size_t i = 0; i < impl_->states.size(); ++i)
    if (impl_->states[i].used) out.push_back(impl_->cache[i].view);
  return out;
}

#if COIF_PIPELINE_HAS_SURFACES

namespace {

// The head as the view's camera sees it, in photo pixels, for grabCut's seeds.
imaging::HeadSilhouette project_head(const head::HeadModel& head, const sketch::ViewFrame& f,
                                     const project::Alignment& a) {
  const head::MeshArrays m = head::mesh_arrays(head.mesh());
  imaging::HeadSilhouette s;
  s.points.reserve(m.positions.size());
  s.depth.reserve(m.positions.size());
  for (const glm::vec3& p : m.positions) {
    const glm::dvec3 q = sketch::to_view(f, glm::dvec3(p));
    s.points.push_back(project::head_to_photo(a, {q.x, q.y}));
    s.depth.push_back(q.z);
  }
  const std::size_t t = m.indices.size() / 3;
  s.triangles.reserve(t);
  s.part.reserve(t);
  for (std::size_t i = 0; i < t; ++i) {
    s.triangles.push_back(glm::ivec3(int(m.indices[3 * i]), int(m.indices[3 * i + 1]),
                                     int(m.indices[3 * i + 2])));
    // Only the front of the face keeps texture out (a veil over it); the head's other
    // non-scalp skin (temples, ears, nape) is often under hair, so it is "body" here.
    const head::BodyPart part = head.face_part(int(i));
    const glm::dvec3 a(m.positions[m.indices[3 * i]]), b(m.positions[m.indices[3 * i + 1]]),
        c(m.positions[m.indices[3 * i + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const bool front = glm::length(n) > 0 && glm::normalize(n).z > 0.5;
    s.part.push_back(part == head::BodyPart::Scalp          ? imaging::HeadPart::Scalp
                     : part == head::BodyPart::Face && front ? imaging::HeadPart::Face
                                                             : imaging::HeadPart::Body);
  }
  return s;
}

// The affine world -> map-pixel projection of a view: head-view (u, v) by the frame, photo
// pixels by the alignment, map pixels by the distance map's scale. Affine all the way, so it is
// read off the images of the origin and the three axes.
void set_projection(volume::HullView& hv, const sketch::ViewFrame& f, const project::Alignment& a,
                    double map_scale) {
  auto map_px = [&](const glm::dvec3& p) {
    const glm::dvec3 q = sketch::to_view(f, p);
    return project::head_to_photo(a, {q.x, q.y}) / map_scale;
  };
  const glm::dvec2 o = map_px(glm::dvec3(0.0));
  const glm::dvec2 ex = map_px({1, 0, 0}) - o, ey = map_px({0, 1, 0}) - o,
                   ez = map_px({0, 0, 1}) - o;
  hv.to_x = {ex.x, ey.x, ez.x};
  hv.to_y = {ex.y, ey.y, ez.y};
  hv.offset = o;
  hv.cm_per_pixel = a.scale * map_scale;
}

// The depth toward the camera of the nearest head surface each map pixel shows (-infinity where
// none): a z-buffer of the triangles, each at its mean depth (they are smaller than a cell),
// covering the pixels whose centres they contain and the pixel of their centroid (so a
// triangle smaller than a pixel leaves no hole).
std::vector<float> head_depth_map(const imaging::HeadSilhouette& hs, int width, int height,
                                  double map_scale) {
  std::vector<float> depth(std::size_t(width) * std::size_t(height), -INFINITY);
  const auto put = [&](int x, int y, float d) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    float& at = depth[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    at = std::max(at, d);
  };
  for (const glm::ivec3& tri : hs.triangles) {
    const glm::dvec2 a = hs.points[tri.x] / map_scale, b = hs.points[tri.y] / map_scale,
                     c = hs.points[tri.z] / map_scale;
    const float d = float((hs.depth[tri.x] + hs.depth[tri.y] + hs.depth[tri.z]) / 3.0);
    const glm::dvec2 centroid = (a + b + c) / 3.0;
    put(int(std::floor(centroid.x)), int(std::floor(centroid.y)), d);
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-12) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(width - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(height - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        const double w0 = ((b.x - p.x) * (c.y - p.y) - (b.y - p.y) * (c.x - p.x)) / area;
        const double w1 = ((c.x - p.x) * (a.y - p.y) - (c.y - p.y) * (a.x - p.x)) / area;
        if (w0 >= 0 && w1 >= 0 && w0 + w1 <= 1) put(x, y, d);
      }
  }
  return depth;
}

// The mask of one view as computed from its photo (step 1 of the header).
void compute_mask(const project::Document& doc, std::size_t i, const head::HeadModel& head,
                  const project::Alignment& aligned, ViewCache& c) {
  c.computed = {};
  c.head_depth.clear();
  c.method.clear();
  c.failure.clear();
  const project::View& view = doc.views[i];
  auto photo = sketch::load_view_photo(doc, i);
  if (!photo) {
    c.failure = photo.error().message;
    return;
  }
  const bool alpha = view.mask.source == project::MaskSource::Alpha ||
                     (view.mask.source == project::MaskSource::Auto &&
                      imaging::has_informative_alpha(*photo));
  if (alpha) {
    c.method = "alpha";
    if (!imaging::has_informative_alpha(*photo)) {
      c.failure = "the mask's source is \"alpha\" but the photo has no alpha channel below 1; "
                  "use a photo with a hair matte or set views[" + std::to_string(i) +
                  "].mask.source to \"auto\"";
      return;
    }
    auto m = imaging::alpha_hair_mask(*photo);
    if (!m) c.failure = m.error().message;
    else c.computed = std::move(*m);
    return;
  }
  c.method = "segment";
  imaging::SegmentSeeds seeds;
  for (const project::Stroke& s : view.strokes) seeds.strokes.push_back(s.points);
  const imaging::HeadSilhouette silhouette = project_head(head, sketch::view_frame(view), aligned);
  seeds.head = &silhouette;
  auto m = imaging::segment_hair(*photo, seeds);
  if (!m) {
    c.failure = "the hair segmentation failed: " + m.error().message;
    return;
  }
  c.computed = std::move(*m);
}

}  // namespace

void PhotoMasks::update(const project::Document& doc, const head::HeadModel& head,
                        int head_generation) {
  Impl& s = *impl_;
  const std::size_t n = doc.views.size();
  s.cache.resize(n);
  // Warnings are given when a view's reason changes, not on every update: several stages read
  // the masks, and the app updates after every edit.
  const std::vector<ViewMaskState> previous = std::move(s.states);
  s.states.assign(n, ViewMaskState{});
  s.hair_lo = s.hair_hi = glm::dvec3(NAN);
  // Keys first (serially: cheap), then the misses in parallel (grabCut is the cost).
  std::vector<std::optional<MaskKey>> keys(n);
  std::vector<std::optional<project::Alignment>> aligned(n);
  for (std::size_t i = 0; i < n; ++i) {
    const project::View& v = doc.views[i];
    if (v.mask.source == project::MaskSource::None) {
      s.states[i].skipped = "its mask's source is \"none\"";
      continue;
    }
    if (!view_is_aligned(v)) {
      s.states[i].skipped = "it is not aligned to the head";
      continue;
    }
    auto fit = sketch::resolve_alignment(v.alignment, fmt::format("views[{}].alignment", i));
    if (!fit) {
      s.states[i].skipped = fit.error().message;
      continue;
    }
    aligned[i] = fit->alignment;
    MaskKey k;
    const std::filesystem::path path = project::resolve_path(doc, v.photo);
    k.photo = path.string();
    std::error_code ec;
    k.bytes = std::filesystem::file_size(path, ec);
    k.modified = std::filesystem::last_write_time(path, ec);
    k.source = v.mask.source;
    k.strokes = v.strokes;
    k.alignment = fit->alignment;
    k.side = v.side;
    k.yaw = v.yaw;
    k.head_generation = head_generation;
    keys[i] = std::move(k);
  }
  std::vector<std::int64_t> misses;
  for (std::size_t i = 0; i < n; ++i)
    if (keys[i] && !(s.cache[i].key && *s.cache[i].key == *keys[i])) misses.push_back(std::int64_t(i));
  parallel_for_dynamic(0, std::int64_t(misses.size()), [&](std::int64_t m) {
    const std::size_t i = std::size_t(misses[std::size_t(m)]);
    compute_mask(doc, i, head, *aligned[i], s.cache[i]);
    s.cache[i].key = keys[i];
    s.cache[i].edits_key.reset();
  }, 1);
  s.computed += int(misses.size());

  for (std::size_t i = 0; i < n; ++i) {
    ViewMaskState& st = s.states[i];
    ViewCache& c = s.cache[i];
    if (!keys[i]) {
      c = ViewCache{};
      continue;
    }
    st.method = c.method;
    if (c.computed.empty()) {
      st.skipped = c.failure;
    } else {
      if (!c.edits_key || *c.edits_key != doc.views[i].mask.edits) {
        c.edited = c.computed;
        std::vector<imaging::MaskBrush> brush;
        for (const project::MaskEdit& e : doc.views[i].mask.edits)
          brush.push_back({e.mode == project::MaskEditMode::Add, e.radius, e.points});
        imaging::apply_mask_brush(c.edited, brush);
        c.problem = imaging::mask_problem(c.edited);
        c.distance = c.problem.empty() ? imaging::mask_distance(c.edited) : imaging::MaskDistance{};
        c.bbox = bounding_box(c.edited);
        c.edits_key = doc.views[i].mask.edits;
      }
      st.coverage = c.edited.coverage();
      st.skipped = c.problem;
    }
    if (!st.skipped.empty()) {
      if (i < previous.size() && previous[i].skipped == st.skipped) continue;
      log::warning("{}: {}; this view does not carve the volume (paint the hair with the mask "
                   "brush, set views[{}].mask.source, or turn volume.hull.enabled off)",
                   view_name(doc, i), st.skipped, i);
      continue;
    }
    volume::HullView& hv = c.view;
    hv.width = c.distance.width;
    hv.height = c.distance.height;
    hv.distance_px = c.distance.distance_px;
    hv.name = view_name(doc, i);
    const sketch::ViewFrame frame = sketch::view_frame(doc.views[i]);
    set_projection(hv, frame, *aligned[i], c.distance.scale);
    hv.to_depth = frame.toward;
    if (c.head_depth.size() != std::size_t(hv.width) * std::size_t(hv.height))
      c.head_depth = head_depth_map(project_head(head, frame, *aligned[i]), hv.width, hv.height,
                                    c.distance.scale);
    hv.head_depth = c.head_depth;
    st.used = true;
    // The mask's box in head-view cm, onto the world axes this view measures.
    glm::dvec2 ulo(INFINITY), uhi(-INFINITY);
    for (glm::dvec2 corner : {glm::dvec2(c.bbox.x, c.bbox.y), glm::dvec2(c.bbox.z, c.bbox.y),
                              glm::dvec2(c.bbox.x, c.bbox.w), glm::dvec2(c.bbox.z, c.bbox.w)}) {
      const glm::dvec2 uv = project::photo_to_head(*aligned[i], corner);
      ulo = glm::min(ulo, uv), uhi = glm::max(uhi, uv);
    }
    auto widen = [&](int axis, double a, double b) {
      s.hair_lo[axis] = std::isnan(s.hair_lo[axis]) ? a : std::min(s.hair_lo[axis], a);
      s.hair_hi[axis] = std::isnan(s.hair_hi[axis]) ? b : std::max(s.hair_hi[axis], b);
    };
    widen(1, ulo.y, uhi.y);  // v is world y in every view
    for (int axis : {0, 2})
      if (std::abs(std::abs(frame.right[axis]) - 1.0) < 1e-9) {
        const double a = ulo.x * frame.right[axis], b = uhi.x * frame.right[axis];
        widen(axis, std::min(a, b), std::max(a, b));
      }
  }
}

#else

void PhotoMasks::update(const project::Document& doc, const head::HeadModel&, int) {
  // Without the sketch stage there are no view cameras to carve through.
  impl_->states.assign(doc.views.size(), ViewMaskState{false, "", "this build has no sketch stage", 0});
}

#endif

}  // namespace coif::pipeline
