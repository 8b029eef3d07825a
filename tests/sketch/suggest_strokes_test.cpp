// Suggested strokes (sketch/suggest_strokes.h, sketch/suggest_view.h): on analytic fields with
// known streamlines, and on a synthetic hair photo through a whole document.
#include "coif/sketch/suggest_strokes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "coif/imaging/image.h"
#include "coif/imaging/synthetic_hair.h"
#include "coif/project/commands.h"
#include "coif/project/history.h"
#include "coif/project/validate.h"
#include "coif/sketch/suggest_view.h"
#include "field_support.h"
#include "temp_dir.h"

namespace coif::sketch {
namespace {

using test::make_field;

constexpr int kW = 480, kH = 480;

// An elliptical hair region centred in the image.
std::vector<std::uint8_t> ellipse_mask(int w, int h, double rx, double ry) {
  std::vector<std::uint8_t> m(std::size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5 - 0.5 * w) / rx, v = (y + 0.5 - 0.5 * h) / ry;
      m[std::size_t(y) * w + x] = u * u + v * v <= 1.0 ? 1 : 0;
    }
  return m;
}

bool in_mask(const std::vector<std::uint8_t>& m, int w, int h, glm::dvec2 p) {
  if (!(p.x >= 0 && p.y >= 0 && p.x < w && p.y < h)) return false;
  return m[std::size_t(int(p.y)) * w + int(p.x)] != 0;
}

// Hair falling down and swaying sideways: angle measured from +x toward +y (down).
double falling_angle(double x, double) {
  return std::numbers::pi / 2 + 0.35 * std::sin(x / 70.0);
}

double polyline_distance(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b) {
  double d = std::numeric_limits<double>::infinity();
  for (const glm::dvec2& p : a)
    for (const glm::dvec2& q : b) d = std::min(d, glm::distance(p, q));
  return d;
}

// The mean angle, degrees, between a stroke's control polygon and the field at its segments'
// midpoints (sign-free).
double mean_angle_to_field(const project::Stroke& s, const imaging::OrientationField& f) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 1; i < s.points.size(); ++i) {
    const glm::dvec2 d = s.points[i] - s.points[i - 1];
    const glm::dvec2 mid = 0.5 * (s.points[i] + s.points[i - 1]);
    const float a = imaging::wrap_angle(float(std::atan2(d.y, d.x)));
    sum += imaging::angle_difference(a, imaging::sample(f, glm::vec2(mid)).angle);
    ++n;
  }
  return n ? sum / n * 180.0 / std::numbers::pi : 90.0;
}

struct Scene {
  imaging::OrientationField field = make_field(kW, kH, falling_angle);
  std::vector<std::uint8_t> mask = ellipse_mask(kW, kH, 170, 200);
  SuggestInput input() const {
    SuggestInput in;
    in.field = &field;
    in.mask = mask;
    in.down = {0, 1};
    in.scalp_px = glm::dvec2(0.5 * kW, 0.3 * kH);
    return in;
  }
};

TEST(SuggestStrokes, HonoursKStaysInTheMaskAndFollowsTheField) {
  Scene s;
  for (int k : {1, 2, 7, 20}) {
    SuggestOptions o;
    o.count = k;
    auto r = suggest_strokes(s.input(), o);
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(int(r->strokes.size()), k) << "k = " << k << ", candidates " << r->candidates;
    for (std::size_t i = 0; i < r->strokes.size(); ++i) {
      const SuggestedStroke& st = r->strokes[i];
      ASSERT_GE(st.stroke.points.size(), 3u);
      EXPECT_TRUE(st.stroke.snap);
      EXPECT_EQ(st.stroke.kind, project::SplineKind::Hermite);
      for (const glm::dvec2& p : st.trace)
        ASSERT_TRUE(in_mask(s.mask, kW, kH, p)) << "k " << k << " stroke " << i << " at " << p.x << ", " << p.y;
      for (const glm::dvec2& p : st.stroke.points) ASSERT_TRUE(in_mask(s.mask, kW, kH, p));
      const double err = mean_angle_to_field(st.stroke, s.field);
      EXPECT_LT(err, 4.0) << "k " << k << " stroke " << i;
      // Long: at least the default minimum (a sixth of the region's side).
      EXPECT_GE(st.length_px, std::sqrt(r->hair_area_px) / 6 - 1e-9);
    }
  }
}

TEST(SuggestStrokes, GroupsAreSideBySideAndGroupsAreSpread) {
  Scene s;
  SuggestOptions o;
  o.count = 20;
  auto r = suggest_strokes(s.input(), o);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->strokes.size(), 20u);
  ASSERT_EQ(r->groups.size(), 10u);
  std::vector<int> owner(r->strokes.size(), -1);
  for (std::size_t g = 0; g < r->groups.size(); ++g) {
    ASSERT_EQ(r->groups[g].size(), 2u);
    for (int i : r->groups[g]) owner[std::size_t(i)] = int(g);
    const auto& a = r->strokes[std::size_t(r->groups[g][0])].trace;
    const auto& b = r->strokes[std::size_t(r->groups[g][1])].trace;
    // Partners: beside each other at about the default gap (sqrt(area) / 16, tried at 2/3 to
    // 5/3 of it, beside the anchor's middle; streamlines may converge a little elsewhere).
    const double gap0 = std::sqrt(r->hair_area_px) / 16;
    const double gap = std::min(polyline_distance({a[a.size() / 2]}, b),
                                polyline_distance({b[b.size() / 2]}, a));
    EXPECT_GT(gap, 0.5 * gap0) << "group " << g;
    EXPECT_LT(gap, 2.0 * gap0) << "group " << g;
  }
  for (int o2 : owner) ASSERT_GE(o2, 0);
  // Strokes never touch, and strokes of different groups keep well apart: no two groups pile
  // up on one streamline.
  double closest_between_groups = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r->strokes.size(); ++i)
    for (std::size_t j = i + 1; j < r->strokes.size(); ++j) {
      const double d = polyline_distance(r->strokes[i].trace, r->strokes[j].trace);
      EXPECT_GT(d, 1.5) << i << " " << j;
      if (owner[i] != owner[j]) closest_between_groups = std::min(closest_between_groups, d);
    }
  EXPECT_GT(closest_between_groups, 2.0);
  // Coverage: most of the hair region lies within the tiling spacing R of a stroke, which a
  // choice crowded into one part of the region cannot achieve.
  std::vector<double> far;
  for (int y = 0; y < kH; y += 6)
    for (int x = 0; x < kW; x += 6) {
      if (!in_mask(s.mask, kW, kH, {x + 0.5, y + 0.5})) continue;
      double d = std::numeric_limits<double>::infinity();
      for (const SuggestedStroke& st : r->strokes)
        for (const glm::dvec2& p : st.trace) d = std::min(d, glm::distance(p, glm::dvec2(x + 0.5, y + 0.5)));
      far.push_back(d);
    }
  std::sort(far.begin(), far.end());
  const double p90 = far[far.size() * 9 / 10];
  EXPECT_LT(p90, r->spread_px) << "R " << r->spread_px;
}

TEST(SuggestStrokes, OddKEndsWithAGroupOfThree) {
  Scene s;
  SuggestOptions o;
  o.count = 7;
  auto r = suggest_strokes(s.input(), o);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->strokes.size(), 7u);
  ASSERT_EQ(r->groups.size(), 3u);
  EXPECT_EQ(r->groups.back().size(), 3u);
  // Across the group in order: the middle stroke lies between the other two at the root.
  const auto& g = r->groups.back();
  const glm::dvec2 a = r->strokes[std::size_t(g[0])].trace.front();
  const glm::dvec2 b = r->strokes[std::size_t(g[1])].trace.front();
  const glm::dvec2 c = r->strokes[std::size_t(g[2])].trace.front();
  EXPECT_LT(glm::distance(a, b), glm::distance(a, c));
  EXPECT_LT(glm::distance(c, b), glm::distance(a, c));
}

TEST(SuggestStrokes, RootsAreUpAndAwayFromTheScalp) {
  // Falling hair: every stroke starts above where it ends.
  Scene s;
  auto r = suggest_strokes(s.input(), {});
  ASSERT_TRUE(r);
  for (const SuggestedStroke& st : r->strokes)
    EXPECT_GT(st.stroke.points.back().y, st.stroke.points.front().y);
  // Level hair (a side view of hair swept back, or the crown from the front): gravity says
  // nothing, so strokes leave the scalp's centre.
  Scene level;
  level.field = make_field(kW, kH, [](double, double) { return 0.0; });
  SuggestInput in = level.input();
  in.scalp_px = glm::dvec2(0.5 * kW, 0.5 * kH);
  auto q = suggest_strokes(in, {});
  ASSERT_TRUE(q);
  ASSERT_FALSE(q->strokes.empty());
  for (const SuggestedStroke& st : q->strokes) {
    const glm::dvec2 mid = 0.5 * (st.trace.front() + st.trace.back());
    const glm::dvec2 chord = st.trace.back() - st.trace.front();
    if (std::abs(mid.x - 0.5 * kW) < 20) continue;  // centred: either way is away
    EXPECT_GT(chord.x * (mid.x - 0.5 * kW), 0) << "mid " << mid.x;
  }
  // A photo turned upside down (down = -y) turns the strokes with it.
  in = s.input();
  in.down = {0, -1};
  auto t = suggest_strokes(in, {});
  ASSERT_TRUE(t);
  for (const SuggestedStroke& st : t->strokes)
    EXPECT_LT(st.stroke.points.back().y, st.stroke.points.front().y);
}

TEST(SuggestStrokes, ArchesSplitAtTheirApex) {
  // Streamlines are circles about a point low in the image: over the top they form arches, the
  // way the flow runs over the crown seen from the back. Hair parts there; no stroke may rise
  // to an apex and fall again.
  const glm::dvec2 c(0.5 * kW, 0.8 * kH);
  Scene s;
  s.field = make_field(kW, kH, [&](double x, double y) {
    return std::atan2(y - c.y, x - c.x) + std::numbers::pi / 2;  // tangent of the circle
  });
  auto r = suggest_strokes(s.input(), {});
  ASSERT_TRUE(r);
  ASSERT_FALSE(r->strokes.empty());
  for (const SuggestedStroke& st : r->strokes) {
    double top = std::numeric_limits<double>::infinity();
    for (const glm::dvec2& p : st.trace) top = std::min(top, p.y);
    const double ends = std::min(st.trace.front().y, st.trace.back().y);
    EXPECT_LT(ends - top, 0.05 * st.length_px + 1.0);
    // The root is the upper end where the stroke is split at the apex or clearly vertical.
    const glm::dvec2 chord = st.trace.back() - st.trace.front();
    if (ends - top < 1e-9 || std::abs(chord.y) >= 0.5 * glm::length(chord))
      EXPECT_LE(st.trace.front().y, st.trace.back().y + 1e-9);
  }
}

TEST(SuggestStrokes, IsDeterministic) {
  Scene s;
  auto a = suggest_strokes(s.input(), {});
  auto b = suggest_strokes(s.input(), {});
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->strokes.size(), b->strokes.size());
  for (std::size_t i = 0; i < a->strokes.size(); ++i)
    EXPECT_EQ(a->strokes[i].stroke, b->strokes[i].stroke);
  EXPECT_EQ(a->groups, b->groups);
}

TEST(SuggestStrokes, UnconfidentHairOffersNothing) {
  Scene s;
  s.field.confidence.assign(s.field.confidence.size(), 0.1f);
  auto r = suggest_strokes(s.input(), {});
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->strokes.empty());
  EXPECT_EQ(r->hair_area_px, 0);
}

TEST(SuggestStrokes, BadInputIsNamed) {
  Scene s;
  SuggestInput in = s.input();
  std::vector<std::uint8_t> small(10, 1);
  in.mask = small;
  auto r = suggest_strokes(in, {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("hair mask has 10 pixels"), std::string::npos)
      << r.error().message;
  SuggestOptions o;
  o.count = 0;
  r = suggest_strokes(s.input(), o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("count"), std::string::npos) << r.error().message;
  o = {};
  o.max_turn_deg = 120;
  r = suggest_strokes(s.input(), o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("max_turn_deg"), std::string::npos);
}

TEST(SuggestStrokes, PhotoDownTurnsWithTheAlignment) {
  project::Alignment a;
  EXPECT_NEAR(photo_down(a).y, 1.0, 1e-12);
  a.rotation = 90;  // the photo turned: head-view up is the photo's +x or -x
  const glm::dvec2 d = photo_down(a);
  EXPECT_NEAR(std::abs(d.x), 1.0, 1e-9);
  EXPECT_NEAR(d.y, 0.0, 1e-9);
}

// A whole document: a synthetic hair photo (known strand angle), no alignment, so the texture
// region stands in for the hull's mask; the command adds strokes and surfaces in one undo step.
TEST(SuggestView, SuggestsOnAPhotoAndAddsThemAsOneStep) {
  test::TempDir dir;
  imaging::SyntheticHairParams sp;
  sp.width = sp.height = 384;
  sp.flow = imaging::HairFlow::Wavy;
  sp.angle = 1.35f;
  sp.seed = 7;
  auto hair = imaging::generate_synthetic_hair(sp);
  ASSERT_TRUE(hair) << hair.error().message;
  ASSERT_TRUE(imaging::write_image(hair->image, dir / "front.png"));

  project::Document doc;
  doc.base_dir = dir.path();
  project::View v;
  v.photo = "front.png";
  doc.views.push_back(v);
  SuggestOptions o;
  o.count = 8;
  auto s = suggest_view_strokes(doc, 0, nullptr, nullptr, nullptr, o);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->mask_source, "the photo's texture region");
  ASSERT_EQ(s->result.strokes.size(), 8u);
  // Against the generator's true angle, not the estimated field.
  for (const SuggestedStroke& st : s->result.strokes) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 1; i < st.trace.size(); ++i) {
      const glm::dvec2 d = st.trace[i] - st.trace[i - 1];
      const int x = int(st.trace[i].x), y = int(st.trace[i].y);
      const float truth = hair->true_angle[std::size_t(y) * sp.width + x];
      sum += imaging::angle_difference(imaging::wrap_angle(float(std::atan2(d.y, d.x))), truth);
      ++n;
    }
    EXPECT_LT(sum / n * 180 / std::numbers::pi, 8.0);
  }

  const project::AddStrokes cmd = suggestion_command(doc, *s);
  EXPECT_EQ(cmd.strokes.size(), 8u);
  EXPECT_EQ(cmd.surfaces.size(), 4u);
  project::History h;
  project::Stroke drawn;
  drawn.points = {{1, 1}, {2, 2}};
  doc.views[0].strokes.push_back(drawn);  // one drawn before
  const project::AddStrokes cmd2 = suggestion_command(doc, *s);
  ASSERT_TRUE(h.apply(doc, cmd2));
  EXPECT_EQ(doc.views[0].strokes.size(), 9u);
  ASSERT_EQ(doc.surfaces.size(), 4u);
  EXPECT_EQ(doc.surfaces[0].strokes[0].stroke, 1);  // after the drawn one
  const Status valid = project::validate(doc);
  EXPECT_TRUE(valid) << valid.error().message;
  EXPECT_EQ(h.undo_count(), 1u);
  h.undo(doc);
  EXPECT_EQ(doc.views[0].strokes.size(), 1u);
  EXPECT_TRUE(doc.surfaces.empty());

  auto missing = suggest_view_strokes(doc, 3, nullptr, nullptr, nullptr, o);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("view 3 does not exist"), std::string::npos);
}

}  // namespace
}  // namespace coif::sketch
