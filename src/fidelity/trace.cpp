#include "coif/fidelity/trace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/growth/resample.h"
#include "coif/project/validate.h"
#include "coif/sketch/view_frame.h"

namespace coif::fidelity {

using glm::dvec2;
using glm::dvec3;

namespace {

struct Run {
  std::size_t strand = 0;
  int first = 0, last = 0;     // point indices, inclusive
  double length = 0;           // in the photo plane, cm
  dvec2 start{0.0}, mid{0.0}, chord{0.0};  // head-view cm
};

// Front-most depth per cell of the view.
struct DepthBuffer {
  dvec2 lo{0.0};
  double cell = 0.5;
  int n = 0;
  std::vector<double> depth;
  int index(dvec2 uv) const {
    const int i = static_cast<int>(std::floor((uv.x - lo.x) / cell));
    const int j = static_cast<int>(std::floor((uv.y - lo.y) / cell));
    if (i < 0 || j < 0 || i >= n || j >= n) return -1;
    return j * n + i;
  }
};

bool segments_cross(dvec2 a, dvec2 b, dvec2 c, dvec2 d) {
  auto side = [](dvec2 p, dvec2 q, dvec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Whether two runs, seen in the photo, cross or touch: a surface woven through them would fold.
bool runs_cross(const Strands& truth, const sketch::ViewFrame& frame, const Run& a, const Run& b) {
  auto line = [&](const Run& r) {
    std::vector<dvec3> pts;
    const auto p = truth.strand_positions(r.strand);
    for (int i = r.first; i <= r.last; ++i) pts.push_back(sketch::to_view(frame, dvec3(p[i])));
    std::vector<dvec3> out;
    growth::resample_polyline(pts, 16, out);
    std::vector<dvec2> uv;
    for (const dvec3& q : out) uv.push_back({q.x, q.y});
    return uv;
  };
  const auto la = line(a), lb = line(b);
  // The weave's own test (surfaces/weave.cpp), in the photo plane: matching points by arc-length
  // fraction, the gap between the strokes must keep to one side of their common direction.
  int sign = 0;
  for (std::size_t j = 0; j < la.size(); ++j) {
    const std::size_t j0 = j == 0 ? 0 : j - 1, j1 = std::min(j + 1, la.size() - 1);
    const dvec2 t = (la[j1] - la[j0]) + (lb[j1] - lb[j0]);
    const dvec2 gap = lb[j] - la[j];
    const double c = t.x * gap.y - t.y * gap.x;
    // Side by side, not one ahead of the other: lifted into 3D with different depths, a gap
    // that runs along the strokes turns over easily.
    if (std::abs(c) < 0.35 * glm::length(t) * std::max(glm::length(gap), 1e-9)) return true;
    const int sj = c > 0 ? 1 : -1;
    if (sign != 0 && sj != sign) return true;
    sign = sj;
  }
  for (std::size_t i = 0; i + 1 < la.size(); ++i)
    for (std::size_t j = 0; j + 1 < lb.size(); ++j) {
      if (segments_cross(la[i], la[i + 1], lb[j], lb[j + 1])) return true;
      if (glm::distance(la[i], lb[j]) < 0.3) return true;
    }
  return false;
}

double angle_between(dvec2 a, dvec2 b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la < 1e-9 || lb < 1e-9) return 180.0;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

double median_strand_length(const Strands& strands) {
  std::vector<double> lengths;
  lengths.reserve(strands.strand_count());
  for (std::size_t s = 0; s < strands.strand_count(); ++s) {
    const auto p = strands.strand_positions(s);
    double l = 0;
    for (std::size_t i = 1; i < p.size(); ++i) l += glm::distance(p[i - 1], p[i]);
    lengths.push_back(l);
  }
  if (lengths.empty()) return 0.0;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

Result<std::vector<TracedStroke>> trace_view(const Strands& truth, const head::HeadModel& head,
                                             project::ViewSide side, const PhotoFraming& framing,
                                             int surfaces, const TraceOptions& o,
                                             std::span<const std::size_t> exclude) {
  auto excluded = [&](std::size_t strand) {
    return std::find(exclude.begin(), exclude.end(), strand) != exclude.end();
  };
  if (o.points_per_stroke < 2 || o.candidate_stride < 1 || !(o.cell_cm > 0) || surfaces < 1)
    return bad_input("fidelity trace: points_per_stroke >= 2, candidate_stride >= 1, cell_cm > 0 "
                     "and at least one surface are needed");
  const sketch::ViewFrame frame = sketch::view_frame(side);
  const project::Alignment alignment = framing_alignment(framing);

  DepthBuffer buffer;
  buffer.cell = o.cell_cm;
  buffer.lo = framing.centre - dvec2(0.5 * framing.extent_cm);
  buffer.n = static_cast<int>(std::ceil(framing.extent_cm / o.cell_cm));
  buffer.depth.assign(static_cast<std::size_t>(buffer.n) * buffer.n,
                      -std::numeric_limits<double>::max());
  for (const glm::vec3& p : truth.positions) {
    const dvec3 v = sketch::to_view(frame, dvec3(p));
    const int k = buffer.index({v.x, v.y});
    if (k >= 0) buffer.depth[k] = std::max(buffer.depth[k], v.z);
  }

  // Candidates: each one's longest visible run.
  const std::size_t count = truth.strand_count();
  std::vector<Run> runs;
  std::vector<Run> per_strand((count + o.candidate_stride - 1) / o.candidate_stride);
  std::vector<unsigned char> found(per_strand.size(), 0);
  parallel_for_dynamic(0, static_cast<std::int64_t>(per_strand.size()), [&](std::int64_t c) {
    const std::size_t s = static_cast<std::size_t>(c) * o.candidate_stride;
    const auto pts = truth.strand_positions(s);
    const int n = static_cast<int>(pts.size());
    std::vector<unsigned char> visible(pts.size(), 0);
    for (int i = 0; i < n; ++i) {
      const dvec3 p(pts[i]);
      const dvec3 v = sketch::to_view(frame, p);
      const int k = buffer.index({v.x, v.y});
      if (k < 0 || v.z < buffer.depth[k] - o.depth_tolerance_cm) continue;
      if (head.segment_hits(p, p + frame.toward * 80.0)) continue;
      // Where the strand lies over the head, the head must face the camera: a stroke over skin
      // seen edge-on (the top of the head from the front) is lifted onto it at an unreliable
      // depth, and an artist traces where the hair faces them.
      if (auto hit = head.ray_cast(p + frame.toward * 80.0, -frame.toward, 100.0);
          hit && glm::dot(hit->normal, frame.toward) < o.min_facing)
        continue;
      visible[i] = 1;
    }
    Run best;
    for (int i = 0; i < n;) {
      if (!visible[i]) { ++i; continue; }
      int j = i;
      double length = 0;
      while (j + 1 < n && visible[j + 1]) {
        length += glm::length(dvec2(sketch::to_view(frame, dvec3(pts[j + 1]))) -
                              dvec2(sketch::to_view(frame, dvec3(pts[j]))));
        ++j;
      }
      if (length > best.length) best = Run{s, i, j, length, {}, {}, {}};
      i = j + 1;
    }
    if (best.length >= 2.0 && !excluded(s)) {
      const dvec2 a(sketch::to_view(frame, dvec3(pts[best.first])));
      const dvec2 b(sketch::to_view(frame, dvec3(pts[best.last])));
      const dvec2 m(sketch::to_view(frame, dvec3(pts[(best.first + best.last) / 2])));
      best.start = a, best.mid = m, best.chord = b - a;
      per_strand[c] = best;
      found[c] = 1;
    }
  }, 8);
  // Short hair (a crop) shows short runs only: the shortest traced run is min_length_cm or half
  // the longest run there is, whichever is shorter (but 2 cm at least).
  double longest = 0;
  for (std::size_t c = 0; c < per_strand.size(); ++c)
    if (found[c]) longest = std::max(longest, per_strand[c].length);
  const double min_length = std::max(2.0, std::min(o.min_length_cm, 0.5 * longest));
  for (std::size_t c = 0; c < per_strand.size(); ++c)
    if (found[c] && per_strand[c].length >= min_length) runs.push_back(per_strand[c]);
  // A view where the hair shows no traceable strand (combed back, seen from the front) gets
  // no strokes, as an artist would leave it.
  if (runs.size() < 2) return std::vector<TracedStroke>{};

  // Anchors spread by farthest-point sampling over run midpoints, longest run first; each
  // paired with the longest nearby parallel run.
  std::vector<double> spread(runs.size(), std::numeric_limits<double>::max());
  std::vector<unsigned char> used(runs.size(), 0);
  std::size_t next = 0;
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (runs[i].length > runs[next].length) next = i;
  std::vector<TracedStroke> strokes;
  int made = 0;
  for (int attempt = 0; attempt < 8 * surfaces && made < surfaces; ++attempt) {
    const Run& anchor = runs[next];
    used[next] = 1;
    int partner = -1;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (used[i]) continue;
      const double gap = glm::distance(runs[i].start, anchor.start);
      if (gap < 1.0 || gap > 4.0) continue;
      if (angle_between(runs[i].chord, anchor.chord) > 35.0) continue;
      if (runs[i].length < 0.75 * anchor.length || runs[i].length > anchor.length / 0.75) continue;
      if (partner >= 0 && runs[i].length <= runs[partner].length) continue;
      if (runs_cross(truth, frame, anchor, runs[i])) continue;
      partner = static_cast<int>(i);
    }
    if (partner >= 0) {
      used[partner] = 1;
      for (const Run* r : {&anchor, static_cast<const Run*>(&runs[partner])}) {
        const auto pts = truth.strand_positions(r->strand);
        std::vector<dvec3> run;
        for (int i = r->first; i <= r->last; ++i) run.push_back(dvec3(pts[i]));
        std::vector<dvec3> control;
        growth::resample_polyline(run, o.points_per_stroke, control);
        TracedStroke t;
        t.strand = r->strand;
        t.first_point = r->first;
        t.last_point = r->last;
        for (const dvec3& p : control) {
          const dvec2 px = project::head_to_photo(alignment, dvec2(sketch::to_view(frame, p)));
          t.pixels.push_back({std::round(px.x * 10.0) / 10.0, std::round(px.y * 10.0) / 10.0});
        }
        strokes.push_back(std::move(t));
      }
      ++made;
    }
    // The next anchor: the unused run farthest from every anchor and partner so far, weighted
    // toward long runs (an artist traces the strands that show most).
    for (std::size_t i = 0; i < runs.size(); ++i) {
      spread[i] = std::min(spread[i], glm::distance(runs[i].mid, anchor.mid));
      if (partner >= 0) spread[i] = std::min(spread[i], glm::distance(runs[i].mid, runs[partner].mid));
    }
    double best = -1;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (used[i]) continue;
      const double score = spread[i] * std::sqrt(runs[i].length);
      if (score > best) best = score, next = i;
    }
    if (best < 0) break;
  }
  return strokes;
}

Result<project::Document> trace_project(const Strands& truth, const head::HeadModel& head,
                                        const PhotoFraming& framing, const ProjectSetup& setup,
                                        const TraceOptions& o,
                                        std::vector<std::size_t>* r_strands) {
  if (setup.photos.size() != kSuiteSides.size())
    return bad_input(fmt::format("fidelity trace: {} photo names for {} views", setup.photos.size(),
                                 kSuiteSides.size()));
  if (o.max_strokes < 2) return bad_input("fidelity trace: max_strokes must be at least 2");
  project::Document doc;
  doc.name = setup.name;
  doc.head.kind = project::HeadKind::Canonical;
  int budget = o.max_strokes;
  for (std::size_t v = 0; v < kSuiteSides.size(); ++v) {
    project::View view;
    view.photo = setup.photos[v];
    view.side = kSuiteSides[v];
    view.alignment = framing_alignment(framing);
    // The budget's surfaces shared out over the views still to trace (a view that shows too
    // little for its share leaves the rest to the views after it).
    const int views_left = static_cast<int>(kSuiteSides.size() - v);
    const int surfaces = (budget / 2 + views_left - 1) / views_left;
    if (surfaces >= 1) {
      auto traced = trace_view(truth, head, view.side, framing, surfaces, o, setup.excluded);
      if (!traced) return traced.error();
      for (const TracedStroke& t : *traced)
        if (r_strands) r_strands->push_back(t.strand);
      for (std::size_t k = 0; k + 1 < traced->size(); k += 2) {
        project::Surface surface;
        surface.samples = 24;
        for (std::size_t j = k; j < k + 2; ++j) {
          project::Stroke stroke;
          stroke.points = (*traced)[j].pixels;
          stroke.kind = project::SplineKind::Hermite;
          stroke.snap = true;
          view.strokes.push_back(std::move(stroke));
          surface.strokes.push_back(project::StrokeRef{static_cast<int>(v),
                                                       static_cast<int>(view.strokes.size() - 1), {}});
        }
        doc.surfaces.push_back(std::move(surface));
      }
      budget -= static_cast<int>(traced->size());
    }
    doc.views.push_back(std::move(view));
  }
  if (doc.surfaces.empty())
    return bad_input("fidelity trace: " + setup.name +
                     ": no view shows two neighbouring visible strands to weave a surface through");
  doc.volume.cell_size = 1.0;
  doc.parameters.growth.strand_count = setup.strand_count;
  doc.parameters.growth.length = std::clamp(setup.strand_length, 1.0, 500.0);
  doc.parameters.growth.points_per_strand = 48;
  doc.parameters.render.hair_color = glm::dvec3(setup.look.hair_color);
  doc.parameters.render.key_light.position = glm::dvec3(setup.look.key_light);
  doc.parameters.render.key_light.intensity = setup.look.key_intensity;
  doc.parameters.render.fill_light.color = glm::dvec3(setup.look.fill_color);
  doc.parameters.render.fill_light.intensity = setup.look.fill_intensity;
  doc.seeds.project = setup.seed;
  if (Status ok = project::validate(doc); !ok)
    return internal_error("fidelity trace: the traced project is invalid: " + ok.error().message);
  return doc;
}

}  // namespace coif::fidelity
