// Stage-by-stage losses of a rebuilt groom against its truth (fidelity/diagnose.h). Silhouettes
// are compared by compare_views itself (masks and projected hulls turned into coverage AOVs), so
// the diagnosis and the suite's IoU share one rule.
#include "coif/fidelity/diagnose.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/fidelity/cell_occupancy.h"
#include "coif/pipeline/pipeline.h"
#include "coif/sketch/view_frame.h"

namespace coif::fidelity {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double line_angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la <= 0 || lb <= 0) return 90.0;
  return std::acos(std::clamp(std::abs(glm::dot(a, b)) / (la * lb), 0.0, 1.0)) * kDeg;
}

/// Per volume cell, the principal line direction of the strands there (zero where none).
struct CellLines {
  std::vector<std::uint8_t> occupied;
  std::vector<glm::dvec3> line;
  std::int64_t outside_box = 0;
};

Result<CellLines> cell_lines(const Strands& s, const volume::Grid& grid, const char* what) {
  auto occ = occupy(s, grid.cell, what);
  if (!occ) return occ.error();
  CellLines r;
  r.occupied.assign(std::size_t(grid.count()), 0);
  r.line.assign(std::size_t(grid.count()), glm::dvec3(0.0));
  for (std::size_t n = 0; n < occ->size(); ++n) {
    const auto ijk = unpack_cell(occ->keys[n]);
    const glm::dvec3 lattice(static_cast<double>(ijk[0]), static_cast<double>(ijk[1]),
                             static_cast<double>(ijk[2]));
    const glm::dvec3 centre = (lattice + 0.5) * grid.cell;
    const glm::ivec3 c = grid.cell_of(centre);
    if (!grid.contains(c)) {
      ++r.outside_box;
      continue;
    }
    const std::size_t i = std::size_t(grid.index(c));
    r.occupied[i] = 1;
    r.line[i] = principal_axis(occ->tensor[n]);
  }
  return r;
}

/// A coverage-only AOV (angle 0) from a 0/1 raster.
std::vector<float> coverage_aov(const std::vector<std::uint8_t>& on) {
  std::vector<float> aov(on.size() * 2, 0.0f);
  for (std::size_t i = 0; i < on.size(); ++i) aov[2 * i + 1] = on[i] ? 1.0f : 0.0f;
  return aov;
}

struct Overlap {
  double iou = 0, precision = 0, recall = 0;
};

Result<Overlap> overlap(std::span<const float> truth_aov, const std::vector<std::uint8_t>& on,
                        int size, const ViewCompareParams& params) {
  const std::vector<float> aov = coverage_aov(on);
  auto m = compare_views(truth_aov, aov, size, size, params);
  if (!m) return m.error();
  Overlap o;
  o.iou = m->iou;
  o.precision = m->rebuilt_pixels > 0 ? double(m->intersection) / double(m->rebuilt_pixels) : 0;
  o.recall = m->truth_pixels > 0 ? double(m->intersection) / double(m->truth_pixels) : 0;
  return o;
}

}  // namespace

LengthStats length_stats(const Strands& s) {
  std::vector<double> len;
  len.reserve(s.strand_count());
  for (std::size_t k = 0; k + 1 < s.offsets.size(); ++k) {
    double l = 0;
    for (std::size_t p = s.offsets[k] + 1; p < s.offsets[k + 1]; ++p)
      l += glm::length(glm::dvec3(s.positions[p]) - glm::dvec3(s.positions[p - 1]));
    len.push_back(l);
  }
  LengthStats r;
  r.strands = std::int64_t(len.size());
  if (len.empty()) return r;
  std::sort(len.begin(), len.end());
  const auto at = [&](double q) { return len[std::size_t(q * double(len.size() - 1) + 0.5)]; };
  r.p10 = at(0.1);
  r.median = at(0.5);
  r.p90 = at(0.9);
  return r;
}

Result<Diagnosis> diagnose(const Strands& truth, const Strands& rebuilt,
                           const pipeline::Pipeline& pipe,
                           const std::array<render::Image, 3>& truth_photos,
                           const PhotoFraming& framing, const ViewCompareParams& params) {
  Diagnosis d;
  const volume::Volume& vol = pipe.volume();
  const volume::Grid& grid = vol.grid;
  const field::OrientationField& field = pipe.field();
  const int size = framing.size;

  // (a) masks and the projected hull, per view.
  const project::Alignment align = framing_alignment(framing);
  const auto& doc_views = pipe.document().views;
  for (std::size_t v = 0; v < kSuiteSides.size(); ++v) {
    const auto& truth_aov = truth_photos[v].orientation;
    MaskDiagnosis& m = d.views[v];
    std::size_t doc_view = doc_views.size();
    for (std::size_t i = 0; i < doc_views.size(); ++i)
      if (doc_views[i].side == kSuiteSides[v]) doc_view = i;
    if (const imaging::HairMask* mask =
            doc_view < doc_views.size() ? pipe.photo_masks().mask(doc_view) : nullptr;
        mask != nullptr && mask->width == size && mask->height == size) {
      std::vector<std::uint8_t> on(mask->pixels.size());
      for (std::size_t i = 0; i < on.size(); ++i) on[i] = mask->pixels[i] != 0;
      auto o = overlap(truth_aov, on, size, params);
      if (!o) return o.error();
      m.has_mask = doc_view < pipe.photo_masks().states().size() &&
                   pipe.photo_masks().states()[doc_view].used;
      m.mask_iou = o->iou;
      m.mask_precision = o->precision;
      m.mask_recall = o->recall;
    }
    // Orthographic views along the axes: a cubic cell projects to a square of its edge.
    const sketch::ViewFrame frame = sketch::view_frame(kSuiteSides[v]);
    std::vector<std::uint8_t> hull(std::size_t(size) * size, 0);
    const double half_px = 0.5 * grid.cell / align.scale;
    // Cells the head hides from this camera (the photo shows skin in front of them) are not
    // drawn: the truth's silhouette is rendered with the head, which hides its hair there too.
    std::vector<std::uint8_t> visible(std::size_t(grid.count()), 0);
    const head::HeadModel& head = pipe.head();
    parallel_for(0, grid.count(), [&](std::int64_t i) {
      if (vol.removed(i)) return;
      const glm::dvec3 c = grid.center(grid.coords(i));
      visible[std::size_t(i)] = !head.segment_hits(c, c + 200.0 * frame.toward);
    });
    for (std::int64_t i = 0; i < grid.count(); ++i) {
      if (!visible[std::size_t(i)]) continue;
      const glm::dvec3 uvd = sketch::to_view(frame, grid.center(grid.coords(i)));
      const glm::dvec2 px = project::head_to_photo(align, {uvd.x, uvd.y});
      const int x0 = std::max(0, int(std::floor(px.x - half_px)));
      const int x1 = std::min(size - 1, int(std::ceil(px.x + half_px)) - 1);
      const int y0 = std::max(0, int(std::floor(px.y - half_px)));
      const int y1 = std::min(size - 1, int(std::ceil(px.y + half_px)) - 1);
      for (int y = y0; y <= y1; ++y)
        std::fill(hull.begin() + std::ptrdiff_t(y) * size + x0,
                  hull.begin() + std::ptrdiff_t(y) * size + std::max(x0, x1 + 1), 1);
    }
    auto o = overlap(truth_aov, hull, size, params);
    if (!o) return o.error();
    m.hull_iou = o->iou;
    m.hull_precision = o->precision;
    m.hull_recall = o->recall;
  }

  // (b) the hull in 3D, (c) growth's reach, (d) the field at the truth's cells.
  auto t = cell_lines(truth, grid, "diagnose: truth strands");
  if (!t) return t.error();
  auto r = cell_lines(rebuilt, grid, "diagnose: rebuilt strands");
  if (!r) return r.error();
  d.truth_outside_box = t->outside_box;
  std::int64_t hull_and_rebuilt = 0, truth_and_rebuilt = 0, union_hull_truth = 0;
  double field_truth = 0, field_both = 0, strands_both = 0, field_missed = 0;
  std::int64_t n_field_truth = 0, n_missed = 0;
  for (std::int64_t i = 0; i < grid.count(); ++i) {
    const std::size_t u = std::size_t(i);
    const bool in_hull = !vol.removed(i);
    const bool tr = t->occupied[u] != 0, rb = r->occupied[u] != 0;
    d.hull_cells += in_hull;
    d.rebuilt_cells += rb;
    if (in_hull && rb) ++hull_and_rebuilt;
    if (in_hull || tr) ++union_hull_truth;
    if (!tr) continue;
    ++d.truth_cells;
    if (vol.kind[u] == volume::CellKind::Body) ++d.truth_body;
    else if (vol.wall(i)) ++d.truth_carved;
    else ++d.truth_in_hull;
    const glm::dvec3 f(field.direction[u]);
    if (rb) {
      ++truth_and_rebuilt;
      field_both += line_angle_deg(f, t->line[u]);
      strands_both += line_angle_deg(r->line[u], t->line[u]);
    }
    if (in_hull) {
      field_truth += line_angle_deg(f, t->line[u]);
      ++n_field_truth;
      if (!rb) {
        field_missed += line_angle_deg(f, t->line[u]);
        ++n_missed;
      }
    }
  }
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  d.hull_iou = ratio(double(d.truth_in_hull), double(union_hull_truth));
  d.hull_reached = ratio(double(hull_and_rebuilt), double(d.hull_cells));
  d.truth_reached = ratio(double(truth_and_rebuilt), double(d.truth_cells));
  d.rebuilt_in_truth = ratio(double(truth_and_rebuilt), double(d.rebuilt_cells));
  d.field_error_truth_deg = ratio(field_truth, double(n_field_truth));
  d.field_error_both_deg = ratio(field_both, double(truth_and_rebuilt));
  d.strands_error_both_deg = ratio(strands_both, double(truth_and_rebuilt));
  d.field_error_missed_deg = ratio(field_missed, double(n_missed));
  d.truth_lengths = length_stats(truth);
  d.rebuilt_lengths = length_stats(rebuilt);
  return d;
}

}  // namespace coif::fidelity
