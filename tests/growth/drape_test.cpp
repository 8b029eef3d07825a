// Long hair on the body and around the face (issue #12 items 2, 3, 5), grown as the pipeline
// grows it: the canonical head, the long_straight template (a sheet over the sides and back
// falling to below the shoulder blades) voxelized into a 1 cm volume with the scalp, skin and
// face constraints, the field solved, then strands grown with the defaults. Checked on the raw
// growth polylines (every step), so each segment is the one the body test judged.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/field/field_solve.h"
#include "coif/growth/follicles.h"
#include "coif/growth/grow.h"
#include "coif/growth/resample.h"
#include "coif/head/head_model.h"
#include "support/canonical_head_cache.h"
#include "coif/surfaces/templates.h"
#include "coif/volume/constraints.h"
#include "coif/volume/head_body.h"
#include "coif/volume/voxelize.h"

namespace coif::growth {
namespace {

const head::HeadModel& head_model() {
  static const auto h = [] {
    auto m = coif::test::make_cached_canonical_head();
    EXPECT_TRUE(m) << m.error().message;
    return std::make_unique<head::HeadModel>(std::move(*m));
  }();
  return *h;
}

const std::vector<surfaces::GuideSurface>& templates(bool bangs) {
  static std::map<bool, std::vector<surfaces::GuideSurface>> cache;
  auto& slot = cache[bangs];
  if (!slot.empty()) return slot;
  const auto library = surfaces::default_template_library();
  std::vector<std::string> names = {"long_straight"};
  if (bangs) names.push_back("blunt_bang");
  for (const auto& name : names) {
    auto def = library.find(name);
    EXPECT_TRUE(def) << def.error().message;
    auto s = surfaces::generate_template(*def);
    EXPECT_TRUE(s) << s.error().message;
    slot.push_back(std::move(*s));
  }
  return slot;
}

struct Scene {
  volume::Volume volume;
  field::OrientationField field;
};

// The pipeline's volume stage on the templates: auto box (head and surfaces, 3 cm margin),
// body removed, `edit` (pruning), surfaces voxelized, body constraints, field solved.
template <class Edit>
Scene make_scene(bool bangs, const volume::BodyConstraintOptions& constraints, Edit edit) {
  const head::HeadModel& h = head_model();
  std::vector<glm::dvec3> points = {h.bounds_min(), h.bounds_max()};
  std::vector<volume::SurfaceView> views;
  for (const auto& s : templates(bangs)) {
    points.insert(points.end(), s.vertices.begin(), s.vertices.end());
    views.push_back({s.vertices, s.triangles, s.flow});
  }
  auto spec = volume::auto_box(points, 3.0, 1.0);
  EXPECT_TRUE(spec) << spec.error().message;
  volume::HeadBody body(h);
  auto v = volume::make_volume(*spec, &body);
  EXPECT_TRUE(v) << v.error().message;
  edit(*v);
  EXPECT_TRUE(volume::voxelize_surfaces(*v, views));
  auto c = volume::apply_body_constraints(*v, body, constraints);
  EXPECT_TRUE(c) << c.error().message;
  auto f = field::solve_field(*v);
  EXPECT_TRUE(f) << f.error().message;
  return Scene{std::move(*v), std::move(*f)};
}

const Scene& default_scene() {
  static const Scene s = make_scene(false, {}, [](volume::Volume&) {});
  return s;
}

const std::vector<Follicle>& follicles() {
  static const std::vector<Follicle> f = [] {
    auto dist = ScalpDistribution::build(head_model(), constant_map(1.0f), 128);
    EXPECT_TRUE(dist) << dist.error().message;
    FollicleOptions o;
    o.count = 2500;
    o.seed = 3;
    auto r = sample_follicles(head_model(), *dist, o);
    EXPECT_TRUE(r) << r.error().message;
    return *r;
  }();
  return f;
}

// The example's length (38 cm from the crown reaches the shoulder blades).
GrowOptions long_hair() {
  GrowOptions o;
  o.length = 38.0;
  o.points_per_strand = 0;
  return o;
}

struct Grown {
  std::vector<GrownStrand> strands;
  std::vector<double> target;
};

Grown grow_all(const Scene& sc, const GrowOptions& o) {
  auto grower = StrandGrower::create(head_model(), sc.volume, sc.field, o);
  EXPECT_TRUE(grower) << grower.error().message;
  Grown out;
  const auto& f = follicles();
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double target = o.length * length_jitter_factor(o, i);
    auto s = grower->grow(f[i], target);
    if (!s) continue;
    out.strands.push_back(std::move(*s));
    out.target.push_back(target);
  }
  EXPECT_GT(out.strands.size(), f.size() * 9 / 10);
  return out;
}

// Per strand, the length (cm) of its segments within 1 cm of the shoulders (torso part) that run
// more than 60 degrees from gravity: the longest such total of any strand, how many strands
// exceed 3 cm, and how many reached the shoulders at all.
struct ShoulderRun {
  double worst = 0;
  std::size_t worst_strand = 0;
  int touching = 0;
  int over3 = 0;
};

ShoulderRun level_on_shoulders(const Grown& g) {
  ShoulderRun r;
  const double cos60 = 0.5;
  for (std::size_t s = 0; s < g.strands.size(); ++s) {
    const auto& p = g.strands[s].points;
    double level = 0;
    bool touched = false;
    for (std::size_t k = 1; k < p.size(); ++k) {
      const glm::dvec3 a(p[k - 1]), b(p[k]);
      const head::SurfacePoint sp = head_model().closest(0.5 * (a + b));
      if (sp.part != head::BodyPart::Torso || sp.distance > 1.0) continue;
      touched = true;
      const glm::dvec3 d = b - a;
      const double len = glm::length(d);
      if (len > 0 && std::abs(d.y) / len < cos60) level += len;
    }
    r.touching += touched;
    r.over3 += level > 3.0;
    if (level > r.worst) {
      r.worst = level;
      r.worst_strand = s;
    }
  }
  return r;
}

TEST(Drape, NoStrandLiesLevelOnTheShoulders) {
  const Grown g = grow_all(default_scene(), long_hair());
  const ShoulderRun run = level_on_shoulders(g);
  EXPECT_GT(run.touching, 500) << "the scene should drop long hair onto the shoulders";
  // Strands that land on the crest of the trapezius or the shoulder (slopes of 18-23 degrees,
  // so their downhill runs 67-72 degrees from gravity) slide down it before they fall off in
  // front, behind or over the shoulder's end: rarely more than 3 cm (measured: 17-21 strands of
  // 1214-1631, 1.3%; the longest 5.0-8.5 cm as the scalp rule changed; the paper's level
  // tangent below: 345-700 strands, half of those that touch, up to 13-14 cm).
  EXPECT_LE(run.over3, run.touching / 30);
  EXPECT_LE(run.worst, 10.0) << "strand " << run.worst_strand << " runs " << run.worst
                             << " cm more level than 60 degrees within 1 cm of the shoulders";

  // The paper's level skin tangent g x n on the torso (and strands stopping at first contact,
  // so only the field lays them down): the same check finds hair lying across the shoulders.
  Scene level = default_scene();
  volume::HeadBody body(head_model());
  for (std::int64_t i = 0; i < level.volume.grid.count(); ++i) {
    if (level.volume.kind[i] != volume::CellKind::Skin) continue;
    const auto b = body.closest(level.volume.grid.center(level.volume.grid.coords(i)));
    if (b.part != volume::BodyPart::Torso) continue;
    const glm::dvec3 t = glm::cross(glm::dvec3(0, -1, 0), b.normal);
    if (glm::length(t) > 0.1) level.volume.direction[i] = glm::vec3(glm::normalize(t));
  }
  auto f = field::solve_field(level.volume);
  ASSERT_TRUE(f);
  level.field = std::move(*f);
  GrowOptions o = long_hair();
  o.deflect = false;
  const ShoulderRun paper = level_on_shoulders(grow_all(level, o));
  EXPECT_GT(paper.worst, 10.0);
  EXPECT_GT(paper.over3, 10 * std::max(1, run.over3));
  EXPECT_GT(paper.over3, paper.touching / 5);
}

TEST(Drape, NoPointOrSegmentEntersTheBody) {
  const Grown g = grow_all(default_scene(), long_hair());
  const head::HeadModel& h = head_model();
  for (std::size_t s = 0; s < g.strands.size(); ++s) {
    const auto& p = g.strands[s].points;
    ASSERT_FALSE(h.inside(glm::dvec3(p[0]))) << "strand " << s;
    for (std::size_t k = 1; k < p.size(); ++k) {
      ASSERT_FALSE(h.inside(glm::dvec3(p[k]))) << "strand " << s << " point " << k;
      ASSERT_FALSE(h.segment_hits(glm::dvec3(p[k - 1]), glm::dvec3(p[k])))
          << "strand " << s << " segment " << k;
    }
  }
}

TEST(Drape, StrandsThatReachTheShouldersCarryOn) {
  const Grown g = grow_all(default_scene(), long_hair());
  int reached = 0, cut = 0, slid = 0;
  for (std::size_t s = 0; s < g.strands.size(); ++s) {
    const GrownStrand& st = g.strands[s];
    // First contact: the first point within 0.5 cm of the torso.
    double at = 0;
    std::size_t first = 0;
    for (std::size_t k = 1; k < st.points.size() && first == 0; ++k) {
      at += glm::length(glm::dvec3(st.points[k] - st.points[k - 1]));
      const head::SurfacePoint sp = head_model().closest(glm::dvec3(st.points[k]));
      if (sp.part == head::BodyPart::Torso && sp.distance < 0.5) first = k;
    }
    if (first == 0 || g.target[s] - at < 5.0) continue;  // never there, or ends soon anyway
    ++reached;
    slid += st.slid_body;
    // Not cut at first contact: it grows on to its length (or the volume's edge).
    if (st.stop != GrowStop::Length && st.stop != GrowStop::Edge) ++cut;
    EXPECT_GT(st.length - at, 4.9) << "strand " << s << " ends " << st.length - at
                                   << " cm after reaching the shoulders";
  }
  EXPECT_GT(reached, 100);
  EXPECT_GT(slid, reached / 4);     // many touch the skin and slide on
  EXPECT_LE(cut, reached / 50) << cut << " of " << reached << " strands stuck on the shoulders";
}

// A block of deleted cells in the middle of the hair falling down the back.
constexpr glm::dvec3 kWallMin{-4.0, -17.0, -15.0}, kWallMax{4.0, -11.0, -10.0};

void delete_block(volume::Volume& v) {
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const glm::dvec3 c = v.grid.center(v.grid.coords(i));
    if (glm::all(glm::greaterThan(c, kWallMin)) && glm::all(glm::lessThan(c, kWallMax)))
      v.marks[i] |= volume::kDeleted;
  }
}

double stddev(const std::vector<double>& x) {
  double m = 0, m2 = 0;
  for (double v : x) m += v;
  m /= double(x.size());
  for (double v : x) m2 += (v - m) * (v - m);
  return std::sqrt(m2 / double(x.size()));
}

TEST(Drape, AWallOfDeletedCellsDeflectsStrands) {
  const Scene walled = make_scene(false, {}, delete_block);
  // The field solved around the wall (as the pipeline does) and the field solved without it
  // (growth alone must keep strands out).
  const Scene unaware = [&] {
    Scene s = default_scene();
    s.volume.marks = walled.volume.marks;
    return s;
  }();
  for (const Scene* sc : {&walled, &unaware}) {
    SCOPED_TRACE(sc == &walled ? "field solved with the wall" : "field solved without it");
    const Grown g = grow_all(*sc, long_hair());
    std::vector<double> slid_end_y;
    int slid = 0, below = 0, stuck = 0;
    for (const GrownStrand& st : g.strands) {
      for (const glm::vec3& p : st.points) {
        const std::int64_t c = sc->volume.grid.index(sc->volume.grid.cell_of(glm::dvec3(p)));
        ASSERT_FALSE(sc->volume.wall(c)) << "a strand point inside the wall";
      }
      if (!st.slid_wall) continue;
      ++slid;
      stuck += st.stop == GrowStop::Wall;
      slid_end_y.push_back(st.points.back().y);
      below += st.points.back().y < kWallMin.y;
    }
    if (sc == &unaware) EXPECT_GT(slid, 50) << "the strands should meet the wall";
    if (slid == 0) continue;
    // They pass beside it and carry on down: most end below it, at their own lengths, not on
    // its top face.
    EXPECT_LE(stuck, slid / 10);
    EXPECT_GT(below, slid / 2);
    EXPECT_GT(stddev(slid_end_y), 2.0);
  }
  // No segment clips a wall cell either: the resampled strands' points (on the segments) stay
  // out of it too.
  GrowOptions resampled = long_hair();
  resampled.points_per_strand = 64;
  for (const GrownStrand& st : grow_all(walled, resampled).strands)
    for (const glm::vec3& p : st.points)
      ASSERT_FALSE(walled.volume.wall(walled.volume.grid.index(walled.volume.grid.cell_of(glm::dvec3(p)))));
  // The paper's rule: the strands that meet the wall end on its top face, a plane.
  GrowOptions o = long_hair();
  o.deflect = false;
  o.length_jitter = 0;  // as growth was before (no jitter, so no feathering at the wall)
  const Grown g = grow_all(unaware, o);
  std::vector<double> end_y;
  for (const GrownStrand& st : g.strands)
    if (st.stop == GrowStop::Wall) end_y.push_back(st.points.back().y);
  ASSERT_GT(end_y.size(), 50u);
  int on_top = 0;
  for (double y : end_y) on_top += std::abs(y - kWallMax.y) < 1.0;
  EXPECT_GT(on_top, int(end_y.size()) / 2);
}

TEST(Drape, EndsAtAWallAreFeatheredNotAPlane) {
  // A floor of deleted cells across the whole volume at the chin's height: the template's
  // field runs straight down into it, so the strands meet it head-on and end there (the
  // Neumann walls of the solve keep the field pointing into it, as at the photo hull's bottom).
  constexpr double kFloor = -12.0;
  auto floor = [](volume::Volume& v) {
    for (std::int64_t i = 0; i < v.grid.count(); ++i)
      if (v.grid.center(v.grid.coords(i)).y < kFloor) v.marks[i] |= volume::kDeleted;
  };
  const Scene sc = make_scene(false, {}, floor);
  const double top = sc.volume.grid.origin.y +
                     std::ceil((kFloor - sc.volume.grid.origin.y) / sc.volume.grid.cell - 0.5) *
                         sc.volume.grid.cell;  // the floor's upper face
  double plane_sd = 0;
  for (double jitter : {0.0, 0.12}) {
    SCOPED_TRACE(jitter);
    GrowOptions o = long_hair();
    o.length_jitter = jitter;
    auto grower = StrandGrower::create(head_model(), sc.volume, sc.field, o);
    ASSERT_TRUE(grower);
    std::vector<double> height;  // of each wall-stopped end above the floor
    const auto& f = follicles();
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double full = o.length;
      auto st = grower->grow(f[i], full * length_jitter_factor(o, i),
                             full * wall_trim_fraction(o, i));
      if (!st || st->stop != GrowStop::Wall) continue;
      height.push_back(st->points.back().y - top);
      ASSERT_GE(st->points.back().y, top - 1e-4);
    }
    ASSERT_GT(height.size(), 300u) << "the floor should stop many strands";
    if (jitter == 0) {
      // All on the floor: within a step of its face.
      for (double h : height) ASSERT_LT(h, 0.5 + 1e-6);
      plane_sd = stddev(height);
    } else {
      // Cut back by up to 12% of 38 cm = 4.6 cm of strand, uniformly (U(0, 4.6) has a standard
      // deviation of 1.3 cm; less in height, since the last cm may run along the floor).
      // Measured: 0.86 cm, against 0.14 cm without the jitter.
      const double sd = stddev(height);
      EXPECT_GT(sd, 0.6);
      EXPECT_GT(sd, 3 * plane_sd);
      EXPECT_LT(*std::max_element(height.begin(), height.end()), 0.12 * 38.0 + 0.5 + 1e-6);
    }
  }
}

// Strand points in front of the eyes, nose and mouth: within 3 cm of the face part, in front
// of it, |x| < 3.5, between the brows and the chin.
int points_over_the_face(const Grown& g, int* r_strands = nullptr) {
  int n = 0, strands = 0;
  for (const GrownStrand& st : g.strands) {
    int here = 0;
    for (const glm::vec3& q : st.points) {
      const glm::dvec3 p(q);
      if (std::abs(p.x) > 3.5 || p.y > 2.5 || p.y < -11.0 || p.z < 4.0) continue;
      const head::SurfacePoint sp = head_model().closest(p);
      if (sp.part == head::BodyPart::Face && sp.distance < 3.0) ++here;
    }
    n += here;
    strands += here > 0;
  }
  if (r_strands) *r_strands = strands;
  return n;
}

// Points in front of the forehead (above the brows, below the front hairline).
int points_over_the_forehead(const Grown& g) {
  int n = 0;
  for (const GrownStrand& st : g.strands)
    for (const glm::vec3& q : st.points) {
      const glm::dvec3 p(q);
      if (std::abs(p.x) > 3.0 || p.y < 3.5 || p.y > 7.0 || p.z < 5.0) continue;
      const head::SurfacePoint sp = head_model().closest(p);
      n += sp.distance < 3.0 && sp.part == head::BodyPart::Face;
    }
  return n;
}

TEST(Drape, TheFaceStaysClearUnlessSurfacesPutHairThere) {
  const Grown g = grow_all(default_scene(), long_hair());
  int strands = 0;
  const int over = points_over_the_face(g, &strands);
  EXPECT_EQ(over, 0) << strands << " strands cross the front of the face";

  // Without the face rule, hair from the front hairline falls over the face as a veil.
  volume::BodyConstraintOptions off;
  off.face.enabled = false;
  const Grown veil = grow_all(make_scene(false, off, [](volume::Volume&) {}), long_hair());
  EXPECT_GT(points_over_the_face(veil), 100);

  // Bangs from a surface over the forehead still cover it.
  const Grown bangs = grow_all(make_scene(true, {}, [](volume::Volume&) {}), long_hair());
  EXPECT_GT(points_over_the_forehead(bangs), 3 * std::max(1, points_over_the_forehead(g)));
  EXPECT_GT(points_over_the_forehead(bangs), 200);
}

}  // namespace
}  // namespace coif::growth
