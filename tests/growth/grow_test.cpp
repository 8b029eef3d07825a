// Growing strands: start on the scalp along the normal, never inside the body, deflection by the
// body and by walls, stop conditions, maps, length jitter, resampling, taper, determinism.
// (drape_test.cpp: long hair on the body and around the face.)
#include "coif/growth/grow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <omp.h>

#include "coif/growth/resample.h"
#include "scene.h"

namespace coif::growth {
namespace {

const test::GrowthScene& scene() { return test::growth_scene(); }

std::vector<Follicle> follicles(int count, std::uint64_t seed = 1,
                                FollicleSampling mode = FollicleSampling::Jittered) {
  auto dist = ScalpDistribution::build(scene().head, constant_map(1.0f), 128);
  EXPECT_TRUE(dist) << dist.error().message;
  FollicleOptions o;
  o.count = count;
  o.seed = seed;
  o.sampling = mode;
  auto f = sample_follicles(scene().head, *dist, o);
  EXPECT_TRUE(f) << f.error().message;
  return *f;
}

Strands grow(std::span<const Follicle> f, const GrowOptions& o, GrowStats* st = nullptr,
             const ScalarMap& length = constant_map(1.0f),
             const volume::Volume* vol = nullptr, const field::OrientationField* fld = nullptr) {
  auto s = grow_strands(scene().head, vol ? *vol : scene().volume, fld ? *fld : scene().field, f,
                        length, o, st);
  EXPECT_TRUE(s) << s.error().message;
  EXPECT_TRUE(validate(*s));
  return s ? std::move(*s) : Strands{};
}

std::int64_t points_inside(const Strands& s) {
  std::int64_t inside = 0;
  for (const glm::vec3& p : s.positions) inside += scene().head.inside(glm::dvec3(p)) ? 1 : 0;
  return inside;
}

// A field swirling about the vertical axis through the head: strands circle the head, whose
// section is not round, so many run into the forehead, the back of the head or the ears.
field::OrientationField swirl_field() {
  field::OrientationField f = scene().field;
  const glm::dvec3 c = scene().head.scalp_center();
  for (std::int64_t i = 0; i < f.grid.count(); ++i) {
    const glm::dvec3 p = f.grid.center(f.grid.coords(i)) - c;
    const glm::dvec3 d(p.z, 0.0, -p.x);
    f.direction[i] = glm::length(d) > 1e-9 ? glm::vec3(glm::normalize(d)) : glm::vec3(1, 0, 0);
  }
  return f;
}

// A field pointing straight down everywhere.
field::OrientationField downward_field() {
  field::OrientationField f = scene().field;
  std::fill(f.direction.begin(), f.direction.end(), glm::vec3(0, -1, 0));
  return f;
}

// The scene's volume with the paper's scalp rule (scalp cells along the normal) and its field:
// hair stands out from the head, for tests of what meets it there and as the baseline.
struct PaperScene {
  volume::Volume volume;
  field::OrientationField field;
};
const PaperScene& paper_scene() {
  static const PaperScene made = [] {
    PaperScene ps{scene().volume, {}};
    volume::clear_constraints(ps.volume);
    volume::HeadBody body(scene().head);
    volume::BodyConstraintOptions paper;
    paper.scalp.paper_normal = true;
    EXPECT_TRUE(volume::apply_body_constraints(ps.volume, body, paper).has_value());
    auto fld = field::solve_field(ps.volume);
    EXPECT_TRUE(fld) << fld.error().message;
    if (fld) ps.field = std::move(*fld);
    return ps;
  }();
  return made;
}

TEST(GrowStrands, StartOnTheScalpAlongTheNormal) {
  // The paper's first step (first_step_normal); the default is below.
  const auto f = follicles(1500);
  GrowOptions o;
  o.first_step_normal = true;
  o.points_per_strand = 0;  // raw steps: the first segment is the first step
  o.length = 6.0;
  GrowStats st;
  const Strands s = grow(f, o, &st);
  ASSERT_EQ(st.dropped, 0);
  ASSERT_EQ(s.strand_count(), f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto pts = s.strand_positions(i);
    const glm::dvec3 root(pts[0]);
    const head::SurfacePoint sp = scene().head.closest(root);
    EXPECT_EQ(sp.part, head::BodyPart::Scalp);
    EXPECT_NEAR(sp.distance, o.root_offset, 1e-4);
    const glm::dvec3 first = glm::normalize(glm::dvec3(pts[1]) - root);
    EXPECT_GT(glm::dot(first, f[i].normal), 0.9999) << "strand " << i;
    EXPECT_NEAR(glm::length(glm::dvec3(pts[1]) - root), 0.5 * scene().volume.grid.cell, 1e-4);
  }
}

TEST(GrowStrands, FirstStepFollowsTheFieldWithTheLift) {
  // The first step is the field at the root made tangent, plus root_lift times the normal: it
  // rises exactly atan(lift) off the scalp's tangent plane (unless it slid on the body).
  const auto f = follicles(1500);
  for (double lift : {0.0, 0.3, 1.0}) {
    GrowOptions o;
    o.points_per_strand = 0;
    o.length = 2.0;
    o.root_lift = lift;
    auto grower = StrandGrower::create(scene().head, scene().volume, scene().field, o);
    ASSERT_TRUE(grower) << grower.error().message;
    int exact = 0;
    for (const Follicle& fo : f) {
      const auto g = grower->grow(fo, o.length);
      ASSERT_TRUE(g);
      const glm::dvec3 first = glm::normalize(glm::dvec3(g->points[1] - g->points[0]));
      if (std::abs(glm::dot(first, fo.normal) - lift / std::sqrt(1 + lift * lift)) < 1e-4)
        ++exact;
    }
    EXPECT_GT(exact, int(f.size()) * 95 / 100) << "lift " << lift;
  }
}

// Strands grown on the canonical head with no surfaces, from the follicles whose normal points
// backward or to the side (the back and the crown's rim): how far they stand off the scalp over
// their first `reach` cm, and how steeply they fall after it.
struct LieDown {
  double max_off = 0;         // the largest distance to the head over the first `reach` cm
  double mean_fall_deg = 0;   // mean angle to gravity of the segments from reach to 2 reach
  int strands = 0;
};
LieDown lie_down(const volume::Volume& vol, const field::OrientationField& fld,
                 const GrowOptions& o, double reach) {
  const auto f = follicles(1500);
  auto grower = StrandGrower::create(scene().head, vol, fld, o);
  EXPECT_TRUE(grower) << grower.error().message;
  LieDown r;
  double fall = 0;
  int falls = 0;
  for (const Follicle& fo : f) {
    if (fo.normal.y > 0.6) continue;   // the top: downhill is undefined there
    const auto g = grower->grow(fo, 2.5 * reach);
    if (!g) continue;
    ++r.strands;
    double at = 0;
    for (std::size_t k = 1; k < g->points.size(); ++k) {
      const glm::dvec3 a(g->points[k - 1]), b(g->points[k]);
      at += glm::length(b - a);
      if (at <= reach) r.max_off = std::max(r.max_off, scene().head.closest(b).distance);
      else if (at <= 2 * reach) {
        fall += std::acos(std::clamp(-glm::normalize(b - a).y, -1.0, 1.0)) * 180 / M_PI;
        ++falls;
      }
    }
  }
  r.mean_fall_deg = falls > 0 ? fall / falls : 180;
  return r;
}

TEST(GrowStrands, HairLiesDownOnTheScalpAndFalls) {
  GrowOptions o;
  o.points_per_strand = 0;
  const LieDown now = lie_down(scene().volume, scene().field, o, 5.0);
  ASSERT_GT(now.strands, 300);
  // Within a cell and a half of the scalp (2 cm cells) for the first 5 cm, then falling.
  EXPECT_LT(now.max_off, 3.5);
  EXPECT_LT(now.mean_fall_deg, 35.0);

  // The paper's rule (scalp cells along the normal, first step along it) stands out: the same
  // measures fail, so they can tell the two apart.
  GrowOptions po = o;
  po.first_step_normal = true;
  const LieDown before = lie_down(paper_scene().volume, paper_scene().field, po, 5.0);
  EXPECT_GT(before.max_off, 4.5);
  EXPECT_GT(before.mean_fall_deg, now.mean_fall_deg + 10);
  std::printf("lie down (no surfaces): max off the scalp over 5 cm %.2f cm (paper %.2f), mean "
              "angle to gravity 5-10 cm %.1f deg (paper %.1f)\n",
              now.max_off, before.max_off, now.mean_fall_deg, before.mean_fall_deg);
}

TEST(GrowStrands, NoPointInsideTheBody) {
  const auto f = follicles(3000);
  for (auto sampling : {FieldSampling::Neighbourhood, FieldSampling::Trilinear}) {
    GrowOptions o;
    o.sampling = sampling;
    o.length = 40.0;
    GrowStats st;
    const Strands s = grow(f, o, &st);
    EXPECT_EQ(points_inside(s), 0);
    o.points_per_strand = 0;
    EXPECT_EQ(points_inside(grow(f, o)), 0);
  }
  // A field that drives strands into the head: they slide along the surface, never through
  // it (every raw segment is tested), or with the paper's rule stop at it.
  const auto swirl = swirl_field();
  for (bool deflect : {true, false})
    for (int points : {0, 32}) {
      GrowOptions o;
      o.length = 60.0;
      o.points_per_strand = points;
      o.deflect = deflect;
      GrowStats st;
      const Strands s = grow(f, o, &st, constant_map(1.0f), nullptr, &swirl);
      if (deflect) {
        EXPECT_GT(st.slid_body, std::int64_t(f.size()) / 10);
        EXPECT_LT(st.stopped_body, st.slid_body / 4);
      } else {
        EXPECT_GT(st.stopped_body, std::int64_t(f.size()) / 10);
        EXPECT_EQ(st.slid_body, 0);
      }
      EXPECT_EQ(points_inside(s), 0);
      if (points == 0)
        for (std::size_t i = 0; i < s.strand_count(); ++i) {
          const auto p = s.strand_positions(i);
          for (std::size_t k = 1; k < p.size(); ++k)
            ASSERT_FALSE(scene().head.segment_hits(glm::dvec3(p[k - 1]), glm::dvec3(p[k])))
                << "strand " << i << " segment " << k << " crosses the body";
        }
    }
}

TEST(GrowStrands, StopsAtLength) {
  const auto f = follicles(1000);
  GrowOptions o;
  o.length = 5.0;
  o.length_jitter = 0;
  o.points_per_strand = 0;
  GrowStats st;
  const Strands s = grow(f, o, &st);
  EXPECT_GT(st.stopped_length, std::int64_t(f.size()) * 9 / 10);
  int exact = 0;
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    std::vector<glm::dvec3> p(s.strand_positions(i).begin(), s.strand_positions(i).end());
    const double len = polyline_length(p);
    EXPECT_LE(len, o.length + 1e-4);
    exact += std::abs(len - o.length) < 1e-4;
  }
  EXPECT_EQ(exact, st.stopped_length);
}

TEST(GrowStrands, StopsAtTheVolumeEdge) {
  const auto f = follicles(1000);
  GrowOptions o;
  o.length = 200.0;
  GrowStats st;
  const Strands s = grow(f, o, &st);
  EXPECT_GT(st.stopped_edge, 0);
  EXPECT_EQ(st.stopped_length, 0);
  const volume::Grid& g = scene().volume.grid;
  for (const glm::vec3& p : s.positions) ASSERT_TRUE(g.contains(g.cell_of(glm::dvec3(p))));
}

TEST(GrowStrands, SlideAlongWallCellsInsteadOfEnteringThem) {
  // Delete (or carve) every cell more than 3 cm above the head's top: a ceiling the field was
  // not solved for, so the strands growing up meet it head-on or at a slant. Hair that lies
  // down (the default scalp rule) never reaches it: this uses the paper's rule, whose hair
  // stands out along the normal.
  const double top = scene().head.bounds_max().y + 3.0;
  const auto f = follicles(1000);
  for (std::uint8_t mark : {std::uint8_t(volume::kDeleted), std::uint8_t(volume::kCarved)}) {
    volume::Volume vol = paper_scene().volume;
    for (std::int64_t i = 0; i < vol.grid.count(); ++i)
      if (vol.grid.center(vol.grid.coords(i)).y > top) vol.marks[i] |= mark;
    GrowOptions o;
    o.length = 30.0;
    o.points_per_strand = 0;
    o.first_step_normal = true;
    GrowStats st, paper;
    const Strands s = grow(f, o, &st, constant_map(1.0f), &vol, &paper_scene().field);
    o.deflect = false;
    const Strands stopped =
        grow(f, o, &paper, constant_map(1.0f), &vol, &paper_scene().field);
    // The paper's rule ends strands at the ceiling; deflected, most of those run on along it.
    ASSERT_GT(paper.stopped_wall, 20);
    EXPECT_GT(st.slid_wall, paper.stopped_wall / 2);
    EXPECT_LT(st.stopped_wall, paper.stopped_wall / 2);
    EXPECT_GT(st.mean_length, paper.mean_length);
    for (const glm::vec3& p : s.positions) {
      const std::int64_t c = vol.grid.index(vol.grid.cell_of(glm::dvec3(p)));
      ASSERT_FALSE(vol.wall(c));
    }
  }
}

TEST(GrowStrands, LengthMapHalvesLengthWhereDark) {
  // Front half of the scalp (u in [0.25, 0.75)) at 0.5, the back at 1.
  ScalarMap map;
  map.width = 16;
  map.height = 4;
  map.pixels.assign(64, 1.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 4; x < 12; ++x) map.pixels[y * 16 + x] = 0.5f;
  std::vector<Follicle> f;
  for (const auto& x : follicles(3000)) {
    const double u = x.uv.x;
    if (std::abs(u - 0.25) > 0.08 && std::abs(u - 0.75) > 0.08) f.push_back(x);
  }
  GrowOptions o;
  o.length = 6.0;
  o.length_jitter = 0;
  o.points_per_strand = 0;
  GrowStats st;
  const Strands s = grow(f, o, &st, map);
  ASSERT_EQ(s.strand_count(), f.size());
  int checked = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::vector<glm::dvec3> p(s.strand_positions(i).begin(), s.strand_positions(i).end());
    const double len = polyline_length(p);
    const bool dark = f[i].uv.x > 0.25 && f[i].uv.x < 0.75;
    EXPECT_LE(len, (dark ? 3.0 : 6.0) + 1e-4);
    if (std::abs(len - (dark ? 3.0 : 6.0)) < 1e-4) ++checked;
  }
  EXPECT_GT(checked, int(f.size()) * 9 / 10);
  // A map at 0 grows nothing there.
  GrowStats bald;
  auto none = grow_strands(scene().head, scene().volume, scene().field, f, constant_map(0.0f), o, &bald);
  ASSERT_FALSE(none);
}

TEST(GrowStrands, ResamplesToThePointCountAndTapers) {
  const auto f = follicles(800);
  for (int points : {2, 7, 32}) {
    GrowOptions o;
    o.points_per_strand = points;
    o.root_radius = 0.008;
    o.tip_radius = 0.001;
    const Strands s = grow(f, o);
    ASSERT_GT(s.strand_count(), 0u);
    for (std::size_t i = 0; i < s.strand_count(); ++i) {
      ASSERT_EQ(s.points_in(i), std::size_t(points));
      const auto r = s.strand_radius(i);
      EXPECT_FLOAT_EQ(r.front(), 0.008f);
      EXPECT_FLOAT_EQ(r.back(), 0.001f);
      for (std::size_t k = 1; k < r.size(); ++k) ASSERT_LE(r[k], r[k - 1]);
    }
  }
}

TEST(ResamplePolyline, EvenSpacingOnThePolyline) {
  const std::vector<glm::dvec3> line = {{0, 0, 0}, {1, 0, 0}, {1, 3, 0}, {1, 3, 0.5}};
  std::vector<glm::dvec3> out;
  resample_polyline(line, 10, out);
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(out.front(), line.front());
  EXPECT_EQ(out.back(), line.back());
  const double step = polyline_length(line) / 9;
  // Arc-length positions: project each point onto the polyline and check its arc length.
  auto arc = [&](const glm::dvec3& p) {
    double at = 0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const glm::dvec3 a = line[i], b = line[i + 1];
      const double len = glm::length(b - a);
      const double t = glm::dot(p - a, b - a) / (len * len);
      if (t >= -1e-9 && t <= 1 + 1e-9 && glm::length(a + t * (b - a) - p) < 1e-9) return at + t * len;
      at += len;
    }
    return -1.0;
  };
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(arc(out[k]), k * step, 1e-9) << k;
}

TEST(GrowStrands, DeterministicAndThreadIndependent) {
  GrowOptions o;
  const auto a = grow(follicles(2000, 5), o);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto b = grow(follicles(2000, 5), o);
  omp_set_num_threads(threads);
  const auto c = grow(follicles(2000, 6), o);
  ASSERT_EQ(a.offsets, b.offsets);
  ASSERT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)));
  ASSERT_EQ(0, std::memcmp(a.radius.data(), b.radius.data(), a.radius.size() * sizeof(float)));
  ASSERT_EQ(a.positions.size(), c.positions.size());
  EXPECT_NE(0, std::memcmp(a.positions.data(), c.positions.data(), a.positions.size() * sizeof(glm::vec3)));
}

TEST(GrowStrands, FollowsTheFieldWithContinuity) {
  // With the downward field, each step after the first goes straight down (never up, though
  // the sampled vector's sign is flipped to match the previous step), except where a strand
  // slid along the body (above the ears).
  const auto down = downward_field();
  const auto f = follicles(300);
  GrowOptions o;
  o.points_per_strand = 0;
  o.length = 8.0;
  // The first step along the normal, so those on the upper head leave it before falling (a
  // first step along the downward field's tangent would lay most of them on the scalp).
  o.first_step_normal = true;
  auto grower = StrandGrower::create(scene().head, scene().volume, down, o);
  ASSERT_TRUE(grower) << grower.error().message;
  int straight = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto grown = grower->grow(f[i], o.length);
    ASSERT_TRUE(grown);
    if (grown->slid_body || grown->slid_wall) continue;
    ++straight;
    const std::vector<glm::vec3>& p = grown->points;
    for (std::size_t k = 2; k < p.size(); ++k) {
      const glm::dvec3 d = glm::normalize(glm::dvec3(p[k] - p[k - 1]));
      const glm::dvec3 prev = glm::normalize(glm::dvec3(p[1] - p[0]));
      // After the normal step the strand goes down if the normal pointed down-ish, up if it
      // pointed up: |d.y| = 1, sign chosen by continuity with the first step.
      EXPECT_NEAR(std::abs(d.y), 1.0, 1e-5);
      EXPECT_GE(d.y * prev.y, -1e-9);
    }
  }
  EXPECT_GT(straight, int(f.size()) * 3 / 4);
}

TEST(GrowStrands, LengthJitterFeathersTheEndsDeterministically) {
  const auto f = follicles(2000);
  GrowOptions o;
  o.length = 4.0;   // short: the scene's field and head let nearly every strand reach it
  o.points_per_strand = 0;
  for (double jitter : {0.0, 0.15, 0.4}) {
    o.length_jitter = jitter;
    o.seed = 21;
    GrowStats st;
    const Strands s = grow(f, o, &st);
    ASSERT_EQ(s.strand_count(), f.size());
    std::vector<double> len;
    double sum = 0, sum2 = 0;
    for (std::size_t i = 0; i < s.strand_count(); ++i) {
      std::vector<glm::dvec3> p(s.strand_positions(i).begin(), s.strand_positions(i).end());
      const double l = polyline_length(p);
      // Each strand ends at its own target, the length times its per-follicle factor.
      const double factor = length_jitter_factor(o, i);
      ASSERT_GE(factor, 1.0 - jitter);
      ASSERT_LE(factor, 1.0);
      if (st.stopped_length == std::int64_t(f.size())) {
        ASSERT_NEAR(l, o.length * factor, 1e-4) << "strand " << i;
      }
      len.push_back(l);
      sum += l;
      sum2 += l * l;
    }
    ASSERT_EQ(st.stopped_length, std::int64_t(f.size()));
    const double n = double(len.size());
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    // Uniform over [L (1 - j), L]: mean L (1 - j/2), standard deviation L j / sqrt(12).
    EXPECT_NEAR(mean, o.length * (1 - jitter / 2), 0.02 * o.length * std::max(jitter, 0.01));
    EXPECT_NEAR(sd, o.length * jitter / std::sqrt(12.0), 0.05 * o.length * jitter + 1e-4);  // lengths of float points
    const auto [lo, hi] = std::minmax_element(len.begin(), len.end());
    EXPECT_NEAR(*hi - *lo, o.length * jitter, 0.02 * o.length * jitter + 1e-4);
    // Same seed, same lengths; another seed, other lengths (but the same spread).
    const Strands again = grow(f, o);
    EXPECT_EQ(again.positions, s.positions);
    o.seed = 22;
    const Strands other = grow(f, o);
    if (jitter > 0) {
      EXPECT_NE(other.positions, s.positions);
      GrowOptions first = o;
      first.seed = 21;
      int differ = 0;
      for (std::size_t i = 0; i < f.size(); ++i)
        differ += length_jitter_factor(o, i) != length_jitter_factor(first, i);
      EXPECT_EQ(differ, int(f.size()));
    } else {
      EXPECT_EQ(other.positions, s.positions);
    }
  }
  GrowOptions bad;
  bad.length_jitter = 1.0;
  auto r = grow_strands(scene().head, scene().volume, scene().field, f, constant_map(1.0f), bad);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("length jitter"), std::string::npos);
}

TEST(SampleDirection, MatchesTheFieldSamplers) {
  const field::OrientationField& f = scene().field;
  RandomStream rng(3, 0);
  const glm::dvec3 lo = f.grid.box_min() - 1.0, hi = f.grid.box_max() + 1.0;  // some outside
  for (int k = 0; k < 20000; ++k) {
    const glm::dvec3 p = lo + (hi - lo) * glm::dvec3(rng.uniform(), rng.uniform(), rng.uniform());
    const glm::dvec3 a = sample_direction(f, p, FieldSampling::Neighbourhood);
    const glm::dvec3 b = field::sample_neighbourhood(f, p);
    ASSERT_LT(glm::length(a - b), 1e-9) << p.x << " " << p.y << " " << p.z;
    ASSERT_EQ(sample_direction(f, p, FieldSampling::Trilinear), field::sample(f, p));
  }
}

TEST(GrowStrands, RefusesBadOptionsAndGrids) {
  const auto f = follicles(10);
  GrowOptions o;
  o.length = -1;
  auto r = grow_strands(scene().head, scene().volume, scene().field, f, constant_map(1.0f), o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  field::OrientationField other = scene().field;
  other.grid.dims.x -= 1;
  r = grow_strands(scene().head, scene().volume, other, f, constant_map(1.0f), GrowOptions{});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::Internal);
}

}  // namespace
}  // namespace coif::growth
