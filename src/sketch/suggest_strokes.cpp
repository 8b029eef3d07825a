#include "coif/sketch/suggest_strokes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

namespace coif::sketch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Shortest chord of a candidate, as a fraction of its length.
constexpr double kMinChordRatio = 0.3;

struct Candidate {
  std::vector<glm::dvec2> points;  // seed-independent order: back half reversed, then forward
  double length = 0;
  double mean_confidence = 0;
  double score = 0;
  bool taken = false;
  bool apex_root = false;  // split at an apex: points.front() or back() (the higher) is the root
};

class Tracer {
 public:
  Tracer(const SuggestInput& in, const SuggestOptions& o, double step, double max_length)
      : field_(*in.field), mask_(in.mask), o_(o), step_(step), max_length_(max_length),
        cos_turn_(std::cos(o.max_turn_deg * std::numbers::pi / 180.0)) {}

  bool in_hair(glm::dvec2 p) const {
    if (!(p.x >= 0 && p.y >= 0 && p.x < field_.width && p.y < field_.height)) return false;
    return mask_[field_.index(int(p.x), int(p.y))] != 0;
  }

  // One half of a streamline from `start` along `heading`; appends to r_points (start not
  // included) and the confidences of the samples it took to r_conf.
  void trace(glm::dvec2 start, glm::dvec2 heading, std::vector<glm::dvec2>& r_points,
             double& r_conf_sum, int& r_conf_n, double& r_length,
             double max_length = 0) const {
    if (max_length <= 0) max_length = max_length_;
    glm::dvec2 x = start, dir = heading;
    const int steps = int(std::ceil(max_length / step_));
    for (int k = 0; k < steps; ++k) {
      const imaging::OrientationSample s0 = imaging::sample(field_, glm::vec2(x));
      if (s0.confidence < o_.min_confidence) break;
      const glm::dvec2 d0 = aligned(s0.angle, dir);
      const glm::dvec2 mid = x + 0.5 * step_ * d0;
      const glm::dvec2 d1 = aligned(imaging::sample(field_, glm::vec2(mid)).angle, d0);
      if (glm::dot(d1, dir) < cos_turn_) break;  // a crossing or a vortex, not a strand
      const glm::dvec2 next = x + step_ * d1;
      if (!in_hair(next)) break;
      // A closed loop (a curl seen end on) would trace forever around itself.
      if (r_length > 4 * step_ && glm::length(next - start) < step_) break;
      x = next;
      dir = d1;
      r_points.push_back(x);
      r_conf_sum += s0.confidence;
      ++r_conf_n;
      r_length += step_;
      if (r_length >= max_length) break;
    }
  }

 private:
  static glm::dvec2 aligned(float angle, glm::dvec2 ref) {
    const glm::dvec2 d(std::cos(double(angle)), std::sin(double(angle)));
    return glm::dot(d, ref) < 0 ? -d : d;
  }

  const imaging::OrientationField& field_;
  std::span<const std::uint8_t> mask_;
  const SuggestOptions& o_;
  double step_, max_length_, cos_turn_;
};

// Arc length positions along a polyline.
std::vector<double> arc_lengths(const std::vector<glm::dvec2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + glm::length(p[i] - p[i - 1]);
  return s;
}

// n points evenly spaced by arc length along the polyline, both ends included.
std::vector<glm::dvec2> resample(const std::vector<glm::dvec2>& p, int n) {
  const std::vector<double> s = arc_lengths(p);
  std::vector<glm::dvec2> out;
  out.reserve(std::size_t(n));
  std::size_t j = 0;
  for (int i = 0; i < n; ++i) {
    const double t = s.back() * double(i) / double(n - 1);
    while (j + 2 < p.size() && s[j + 1] < t) ++j;
    const double seg = s[j + 1] - s[j];
    const double a = seg > 0 ? std::clamp((t - s[j]) / seg, 0.0, 1.0) : 0.0;
    out.push_back(p[j] + a * (p[j + 1] - p[j]));
  }
  return out;
}

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

bool segments_cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double d1 = cross2(d - c, a - c), d2 = cross2(d - c, b - c);
  const double d3 = cross2(b - a, c - a), d4 = cross2(b - a, d - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// The weave's condition for a surface between two strokes (surfaces/weave.cpp), in the photo:
// points matched by arc-length fraction, the gap keeps to one side of the common direction and
// is across it, not along it; the two never cross or touch. Returns the side (+1 / -1), 0 when
// they cannot be woven.
int side_by_side(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b,
                 double min_gap) {
  const std::vector<glm::dvec2> la = resample(a, 16), lb = resample(b, 16);
  int sign = 0;
  for (std::size_t j = 0; j < la.size(); ++j) {
    const std::size_t j0 = j == 0 ? 0 : j - 1, j1 = std::min(j + 1, la.size() - 1);
    const glm::dvec2 t = (la[j1] - la[j0]) + (lb[j1] - lb[j0]);
    const glm::dvec2 gap = lb[j] - la[j];
    if (glm::length(gap) < min_gap) return 0;
    const double c = cross2(t, gap);
    if (std::abs(c) < 0.35 * glm::length(t) * glm::length(gap)) return 0;
    const int sj = c > 0 ? 1 : -1;
    if (sign != 0 && sj != sign) return 0;
    sign = sj;
  }
  for (std::size_t i = 0; i + 1 < la.size(); ++i)
    for (std::size_t j = 0; j + 1 < lb.size(); ++j)
      if (segments_cross(la[i], la[i + 1], lb[j], lb[j + 1])) return 0;
  return sign;
}

// A streamline that rises to an apex and falls again on both sides (over the crown seen from
// the back, over a parting) is two strands meeting there, not one: hair that has fallen does
// not climb back. Keeps the part holding the seed (index `seed`); true when it split.
bool split_at_apex(std::vector<glm::dvec2>& p, std::size_t seed, glm::dvec2 down) {
  if (p.size() < 3) return false;
  std::size_t top = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (glm::dot(p[i], down) < glm::dot(p[top], down)) top = i;
  if (top == 0 || top + 1 == p.size()) return false;
  const double h = glm::dot(p[top], down);
  const double length = arc_lengths(p).back();
  // Both ends clearly below the apex (1/20 of the length): a gentle sway is not a parting.
  if (glm::dot(p.front(), down) - h < 0.05 * length || glm::dot(p.back(), down) - h < 0.05 * length)
    return false;
  if (seed <= top)
    p.erase(p.begin() + std::ptrdiff_t(top) + 1, p.end());
  else
    p.erase(p.begin(), p.begin() + std::ptrdiff_t(top));
  return true;
}

// Root first: down the photo where the chord is clearly vertical, else away from the scalp.
void orient_root_to_tip(std::vector<glm::dvec2>& p, glm::dvec2 down,
                        const std::optional<glm::dvec2>& scalp, double vertical_cos) {
  const glm::dvec2 chord = p.back() - p.front();
  const double len = glm::length(chord);
  if (len <= 0) return;
  const glm::dvec2 c = chord / len;
  double sign = glm::dot(c, down);
  if (std::abs(sign) < vertical_cos && scalp) {
    const glm::dvec2 out = 0.5 * (p.front() + p.back()) - *scalp;
    const double away = glm::length(out) > 0 ? glm::dot(c, glm::normalize(out)) : 0.0;
    if (std::abs(away) > 0.1) sign = away;
  }
  if (sign < 0) std::reverse(p.begin(), p.end());
}

}  // namespace

Status validate(const SuggestOptions& o) {
  auto bad = [](std::string_view field, std::string_view range, double v) {
    return bad_input(fmt::format("suggest: {} is {}; expected {}", field, v, range));
  };
  if (o.count < 1 || o.count > 1000) return bad("count", "an integer in [1, 1000]", o.count);
  if (!(o.min_confidence >= 0 && o.min_confidence < 1))
    return bad("min_confidence", "a number in [0, 1)", o.min_confidence);
  for (auto [name, v] : {std::pair{"step_px", o.step_px}, {"seed_spacing_px", o.seed_spacing_px},
                         {"min_length_px", o.min_length_px}, {"max_length_px", o.max_length_px},
                         {"point_spacing_px", o.point_spacing_px}})
    if (!(v >= 0 && v < 1e6)) return bad(name, "0 (automatic) or a positive number of pixels", v);
  if (!(o.max_turn_deg > 0 && o.max_turn_deg <= 90))
    return bad("max_turn_deg", "degrees in (0, 90]", o.max_turn_deg);
  if (!(o.min_spacing >= 0 && o.min_spacing <= 1))
    return bad("min_spacing", "a fraction in [0, 1]", o.min_spacing);
  if (o.min_points < 2 || o.max_points < o.min_points || o.max_points > 100)
    return bad_input(fmt::format("suggest: min_points {} and max_points {}: expected 2 <= "
                                 "min_points <= max_points <= 100",
                                 o.min_points, o.max_points));
  if (!(o.vertical_cos >= 0 && o.vertical_cos <= 1))
    return bad("vertical_cos", "a cosine in [0, 1]", o.vertical_cos);
  return {};
}

glm::dvec2 photo_down(const project::Alignment& alignment) {
  // Every side's frame has +v along world +y, so gravity is -v in head-view coordinates.
  const glm::dvec2 d = project::head_to_photo(alignment, {0.0, -1.0}) -
                       project::head_to_photo(alignment, {0.0, 0.0});
  const double n = glm::length(d);
  return n > 0 ? d / n : glm::dvec2(0.0, 1.0);
}

Result<SuggestResult> suggest_strokes(const SuggestInput& in, const SuggestOptions& o) {
  if (auto st = validate(o); !st) return st.error();
  if (in.field == nullptr || in.field->empty())
    return bad_input("suggest: the photo has no orientation field");
  const imaging::OrientationField& f = *in.field;
  if (in.mask.size() != std::size_t(f.width) * std::size_t(f.height))
    return bad_input(fmt::format("suggest: the hair mask has {} pixels, the photo {} x {}",
                                 in.mask.size(), f.width, f.height));
  glm::dvec2 down = glm::length(in.down) > 0 ? glm::normalize(in.down) : glm::dvec2(0, 1);

  SuggestResult result;
  std::int64_t area = 0;
  for (std::size_t i = 0; i < in.mask.size(); ++i)
    if (in.mask[i] != 0 && f.confidence[i] >= o.min_confidence) ++area;
  result.hair_area_px = double(area);
  if (area == 0) return result;

  const double side = std::sqrt(double(area));
  const double step = o.step_px > 0 ? o.step_px : imaging::analysis_scale(f.width, f.height);
  const double spacing = o.seed_spacing_px > 0 ? o.seed_spacing_px : std::max(2 * step, side / 48);
  const double min_length = o.min_length_px > 0 ? o.min_length_px : side / 6;
  const double max_length =
      o.max_length_px > 0 ? o.max_length_px : double(std::max(f.width, f.height));
  const double point_spacing = o.point_spacing_px > 0 ? o.point_spacing_px : side / 10;

  // Candidates, one per confident seed in the mask, in lattice order.
  const Tracer tracer(in, o, step, max_length);
  std::vector<Candidate> cands;
  for (double y = 0.5 * spacing; y < f.height; y += spacing) {
    for (double x = 0.5 * spacing; x < f.width; x += spacing) {
      const glm::dvec2 seed(x, y);
      if (!tracer.in_hair(seed)) continue;
      const imaging::OrientationSample s = imaging::sample(f, glm::vec2(seed));
      if (s.confidence < o.min_confidence) continue;
      const glm::dvec2 d(std::cos(double(s.angle)), std::sin(double(s.angle)));
      std::vector<glm::dvec2> back, fwd;
      double conf = s.confidence, len_b = 0, len_f = 0;
      int n = 1;
      tracer.trace(seed, -d, back, conf, n, len_b);
      tracer.trace(seed, d, fwd, conf, n, len_f);
      Candidate c;
      if (len_b + len_f < min_length) continue;
      c.points.assign(back.rbegin(), back.rend());
      c.points.push_back(seed);
      c.points.insert(c.points.end(), fwd.begin(), fwd.end());
      c.mean_confidence = conf / n;
      c.length = len_b + len_f;
      if (split_at_apex(c.points, back.size(), down)) {
        c.apex_root = true;
        c.length = arc_lengths(c.points).back();
        if (c.length < min_length) continue;
      }
      // A loop (a curl seen end on, a vortex of the field) is no strand an artist would trace.
      if (glm::distance(c.points.front(), c.points.back()) < kMinChordRatio * c.length) continue;
      c.score = c.length * c.mean_confidence;
      cands.push_back(std::move(c));
    }
  }
  result.candidates = std::int64_t(cands.size());

  // Farthest-point greedy over anchors on a distance map of the chosen strokes.
  const int groups_wanted = std::max(1, o.count / 2);
  const double R = side / std::sqrt(double(groups_wanted));
  result.spread_px = R;
  const double gap0 = o.partner_gap_px > 0 ? o.partner_gap_px : side / 16;
  cv::Mat chosen(f.height, f.width, CV_8U, cv::Scalar(255));  // 0 on chosen strokes
  cv::Mat dist;
  auto distance_to_chosen = [&](const std::vector<glm::dvec2>& pts) {
    if (result.strokes.empty()) return kInf;
    double d = kInf;
    for (const glm::dvec2& p : pts) {
      const int xi = std::clamp(int(p.x), 0, f.width - 1), yi = std::clamp(int(p.y), 0, f.height - 1);
      d = std::min(d, double(dist.at<float>(yi, xi)));
    }
    return d;
  };
  // A partner beside `anchor` (root to tip) on `which` side (+1: cross(direction, offset) > 0
  // in the photo), or nothing. Seeded beside the anchor's middle and traced both ways for as
  // far as the anchor runs each way, so the two span the same stretch of hair (a root on the
  // region's edge would put a partner seeded beside it outside the region half the time).
  auto find_partner = [&](const std::vector<glm::dvec2>& anchor,
                          int which) -> std::optional<Candidate> {
    const std::size_t mid = anchor.size() / 2;
    const std::size_t m0 = mid >= 2 ? mid - 2 : 0, m1 = std::min(mid + 2, anchor.size() - 1);
    if (m1 <= m0) return std::nullopt;
    const glm::dvec2 t = glm::normalize(anchor[m1] - anchor[m0]);
    const glm::dvec2 n(-t.y, t.x);  // cross(t, n) = +1
    const std::vector<double> s = arc_lengths(anchor);
    const double before = s[mid], after = s.back() - s[mid];
    for (double g : {gap0, gap0 * 5.0 / 3.0, gap0 * 2.0 / 3.0}) {
      const glm::dvec2 seed = anchor[mid] + double(which) * g * n;
      if (!tracer.in_hair(seed)) continue;
      const imaging::OrientationSample sm = imaging::sample(f, glm::vec2(seed));
      if (sm.confidence < o.min_confidence) continue;
      std::vector<glm::dvec2> back, fwd;
      double conf = sm.confidence, len_b = 0, len_f = 0;
      int cn = 1;
      if (before > 0) tracer.trace(seed, -t, back, conf, cn, len_b, before);
      if (after > 0) tracer.trace(seed, t, fwd, conf, cn, len_f, after);
      Candidate c;
      c.points.assign(back.rbegin(), back.rend());
      c.points.push_back(seed);
      c.points.insert(c.points.end(), fwd.begin(), fwd.end());
      split_at_apex(c.points, back.size(), down);
      c.length = arc_lengths(c.points).back();
      if (c.length < 0.75 * (before + after)) continue;
      if (glm::distance(c.points.front(), c.points.back()) < kMinChordRatio * c.length) continue;
      if (side_by_side(anchor, c.points, 0.25 * g) != which) continue;
      if (distance_to_chosen(c.points) < 2 * step) continue;
      c.mean_confidence = conf / cn;
      c.score = c.length * c.mean_confidence;
      return c;
    }
    return std::nullopt;
  };
  auto add_stroke = [&](std::vector<glm::dvec2> trace, double length, double confidence,
                        double spacing_to_chosen) {
    for (std::size_t i = 1; i < trace.size(); ++i)
      cv::line(chosen, cv::Point(int(trace[i - 1].x), int(trace[i - 1].y)),
               cv::Point(int(trace[i].x), int(trace[i].y)), cv::Scalar(0));
    SuggestedStroke s;
    s.length_px = length;
    s.mean_confidence = confidence;
    s.spacing_px = spacing_to_chosen;
    const int n = std::clamp(int(std::lround(length / point_spacing)) + 1, o.min_points,
                             o.max_points);
    s.stroke.points = resample(trace, n);
    s.stroke.kind = project::SplineKind::Hermite;
    s.stroke.snap = true;
    s.trace = std::move(trace);
    result.strokes.push_back(std::move(s));
    return int(result.strokes.size()) - 1;
  };

  double min_spacing = std::max(o.min_spacing * R, 2 * step);
  while (int(result.strokes.size()) < o.count) {
    const int remaining = o.count - int(result.strokes.size());
    int best = -1;
    double best_utility = -1, best_d = 0;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      if (cands[i].taken) continue;
      const double d = distance_to_chosen(cands[i].points);
      if (d < min_spacing) continue;
      const double utility = cands[i].score * std::min(1.0, d / R);
      if (utility > best_utility) {
        best_utility = utility;
        best = int(i);
        best_d = d;
      }
    }
    if (best < 0) {
      // Nothing left at this spacing: relax it, so k is met where streamlines remain.
      if (min_spacing <= 2 * step) break;
      min_spacing = std::max(0.5 * min_spacing, 2 * step);
      continue;
    }
    Candidate& c = cands[std::size_t(best)];
    c.taken = true;
    std::vector<glm::dvec2> anchor = c.points;
    if (c.apex_root) {  // hair parts at the apex: it is the root
      if (glm::dot(anchor.back(), down) < glm::dot(anchor.front(), down))
        std::reverse(anchor.begin(), anchor.end());
    } else {
      orient_root_to_tip(anchor, down, in.scalp_px, o.vertical_cos);
    }
    if (remaining == 1) {  // k = 1: a lone stroke
      result.groups.push_back({add_stroke(anchor, c.length, c.mean_confidence, best_d)});
      result.min_spacing_px = min_spacing;
      break;
    }
    std::optional<Candidate> left = find_partner(anchor, +1);
    std::optional<Candidate> right;
    if (remaining == 3 || !left) right = find_partner(anchor, -1);
    if (remaining == 3 ? !(left && right) : !(left || right)) continue;  // passed over
    if (remaining != 3 && left) right.reset();
    // Across the group: the right-hand partner, the anchor, the left-hand one.
    std::vector<int> group;
    if (right) group.push_back(add_stroke(right->points, right->length, right->mean_confidence, best_d));
    group.push_back(add_stroke(anchor, c.length, c.mean_confidence, best_d));
    if (left) group.push_back(add_stroke(left->points, left->length, left->mean_confidence, best_d));
    result.groups.push_back(std::move(group));
    result.min_spacing_px = min_spacing;
    cv::distanceTransform(chosen, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  }
  return result;
}

}  // namespace coif::sketch
