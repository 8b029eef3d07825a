// Ties (issue #18): the strands of a tie's region pass through its ring and grow on beyond it
// along the field; the others are untouched. The scene is the pipeline's, on the canonical head
// with the ponytail template, its ring held by the tie constraint, the field solved, strands
// grown, then routed.
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/field/field_solve.h"
#include "coif/growth/follicles.h"
#include "coif/growth/grow.h"
#include "coif/growth/tie_routing.h"
#include "coif/head/head_model.h"
#include "coif/surfaces/templates.h"
#include "coif/volume/constraints.h"
#include "coif/volume/head_body.h"
#include "coif/volume/tie_constraint.h"
#include "coif/volume/voxelize.h"
#include "support/canonical_head_cache.h"

namespace coif::growth {
namespace {

const head::HeadModel& head_model() { return coif::test::cached_canonical_head(); }

struct TiedScene {
  volume::TieRing ring;
  volume::Volume volume;
  field::OrientationField field;
  std::int64_t ring_cells = 0;
};

// The ponytail template's tube starts at (0, 6, -11.5) heading (0, -1, -3): the tie sits there.
const TiedScene& scene() {
  static const TiedScene s = [] {
    TiedScene r;
    auto ring = volume::make_tie_ring({0.0, 6.0, -11.5}, {0.0, -1.0, -3.0}, 1.5);
    EXPECT_TRUE(ring);
    r.ring = *ring;
    const head::HeadModel& h = head_model();
    auto def = surfaces::default_template_library().find("ponytail");
    EXPECT_TRUE(def) << def.error().message;
    auto tube = surfaces::generate_template(*def);
    EXPECT_TRUE(tube) << tube.error().message;
    std::vector<glm::dvec3> points = {h.bounds_min(), h.bounds_max()};
    points.insert(points.end(), tube->vertices.begin(), tube->vertices.end());
    auto spec = volume::auto_box(points, 3.0, 1.0);
    volume::HeadBody body(h);
    auto v = volume::make_volume(*spec, &body);
    EXPECT_TRUE(v);
    std::vector<volume::SurfaceView> views = {{tube->vertices, tube->triangles, tube->flow}};
    EXPECT_TRUE(volume::voxelize_surfaces(*v, views));
    EXPECT_TRUE(volume::apply_body_constraints(*v, body));
    auto tc = volume::apply_tie_constraints(*v, std::span<const volume::TieRing>(&r.ring, 1));
    EXPECT_TRUE(tc);
    r.ring_cells = tc->cells;
    auto f = field::solve_field(*v);
    EXPECT_TRUE(f) << f.error().message;
    r.volume = std::move(*v);
    r.field = std::move(*f);
    return r;
  }();
  return s;
}

Strands grow_some(const StrandGrower& grower) {
  auto dist = ScalpDistribution::build(head_model(), constant_map(1.0f), 128);
  FollicleOptions fo;
  fo.count = 800;
  fo.seed = 5;
  auto f = sample_follicles(head_model(), *dist, fo);
  EXPECT_TRUE(f);
  Strands s;
  for (std::size_t i = 0; i < f->size(); ++i)
    if (auto g = grower.grow((*f)[i], 30.0)) s.add_strand(g->points, g->radius);
  return s;
}

// Where the strand crosses the ring's plane nearest the centre: distance from the centre, or
// infinity when it never crosses.
double ring_crossing(const Strands& s, std::size_t i, const volume::TieRing& t) {
  const auto p = s.strand_positions(i);
  double best = INFINITY;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double a = glm::dot(glm::dvec3(p[k - 1]) - t.center, t.normal);
    const double b = glm::dot(glm::dvec3(p[k]) - t.center, t.normal);
    if ((a <= 0.0) == (b <= 0.0)) continue;
    const glm::dvec3 x = glm::mix(glm::dvec3(p[k - 1]), glm::dvec3(p[k]), a / (a - b));
    best = std::min(best, glm::length(x - t.center));
  }
  return best;
}

TEST(TieRouting, StrandsOfTheTiedRegionPassWithinTheRing) {
  const TiedScene& sc = scene();
  EXPECT_GE(sc.ring_cells, 5) << "the ring holds the field";
  GrowOptions go;
  go.points_per_strand = 48;
  auto grower = StrandGrower::create(head_model(), sc.volume, sc.field, go);
  ASSERT_TRUE(grower) << grower.error().message;
  const Strands before = grow_some(*grower);
  ASSERT_GT(before.strand_count(), 500u);
  // The region: roots on the subject's left half (x > 0).
  std::vector<std::uint8_t> left(before.strand_count());
  for (std::size_t i = 0; i < left.size(); ++i) left[i] = before.strand_positions(i)[0].x > 0.0f;
  Strands after = before;
  TieRoutingOptions ro;
  ro.seed = 11;
  auto stats = route_through_ties(after, head_model(), *grower, std::span<const volume::TieRing>(&sc.ring, 1),
                                  std::span<const std::vector<std::uint8_t>>(&left, 1), ro);
  ASSERT_TRUE(stats) << stats.error().message;
  ASSERT_TRUE(validate(after));
  ASSERT_EQ(after.strand_count(), before.strand_count());
  std::size_t tied = 0, passed = 0, long_beyond = 0, before_passed = 0;
  for (std::size_t i = 0; i < after.strand_count(); ++i) {
    EXPECT_EQ(after.strand_positions(i)[0], before.strand_positions(i)[0]) << "roots stay";
    if (!left[i]) {
      EXPECT_TRUE(std::equal(after.strand_positions(i).begin(), after.strand_positions(i).end(),
                             before.strand_positions(i).begin(), before.strand_positions(i).end()))
          << "strand " << i << " outside the region moved";
      continue;
    }
    ++tied;
    if (ring_crossing(before, i, sc.ring) <= sc.ring.radius) ++before_passed;
    if (ring_crossing(after, i, sc.ring) <= sc.ring.radius) ++passed;
    // Beyond the tie the strand goes on (30 cm of hair; the path to the tie is about 10-20).
    const auto p = after.strand_positions(i);
    if (glm::dot(glm::dvec3(p.back()) - sc.ring.center, sc.ring.normal) > 4.0) ++long_beyond;
    for (const glm::vec3& q : p) ASSERT_FALSE(head_model().inside(glm::dvec3(q))) << "strand " << i;
  }
  EXPECT_EQ(stats->routed + stats->ended + stats->too_short, std::int64_t(tied));
  // A strand too short for the tie lies combed toward it: within the offset of the head all
  // along (none stands off the scalp), and no longer than it was.
  for (std::size_t i = 0; i < after.strand_count(); ++i) {
    if (!left[i] || ring_crossing(after, i, sc.ring) <= sc.ring.radius) continue;
    double len = 0.0, before_len = 0.0;
    const auto p = after.strand_positions(i);
    const auto q = before.strand_positions(i);
    for (std::size_t k = 1; k < p.size(); ++k) len += glm::length(glm::dvec3(p[k] - p[k - 1]));
    for (std::size_t k = 1; k < q.size(); ++k) before_len += glm::length(glm::dvec3(q[k] - q[k - 1]));
    EXPECT_LE(len, before_len + 0.05) << "strand " << i;
    for (const glm::vec3& x : p) EXPECT_LT(head_model().closest(glm::dvec3(x)).distance, 2.5) << "strand " << i;
  }
  // Every strand long enough to reach the tie passes through the ring.
  EXPECT_GE(passed, std::size_t(stats->routed + stats->ended)) << "tied " << tied;
  EXPECT_GT(passed, tied * 9 / 10);
  EXPECT_LT(before_passed, tied / 4) << "without routing few would pass: the test can fail";
  EXPECT_GT(long_beyond, passed * 3 / 4) << "the hair goes on beyond the tie";
}

TEST(TieRouting, BadOptionsAndMemberListsAreRefused) {
  const TiedScene& sc = scene();
  auto grower = StrandGrower::create(head_model(), sc.volume, sc.field, GrowOptions{});
  ASSERT_TRUE(grower);
  Strands s;
  std::vector<glm::vec3> p = {{0, 10, 0}, {0, 9, 0}};
  std::vector<float> r = {0.01f, 0.01f};
  s.add_strand(p, r);
  std::vector<std::uint8_t> wrong(3, 1);
  auto res = route_through_ties(s, head_model(), *grower, std::span<const volume::TieRing>(&sc.ring, 1),
                                std::span<const std::vector<std::uint8_t>>(&wrong, 1));
  EXPECT_FALSE(res);
  TieRoutingOptions o;
  o.gather = 0.0;
  std::vector<std::uint8_t> one(1, 1);
  res = route_through_ties(s, head_model(), *grower, std::span<const volume::TieRing>(&sc.ring, 1),
                           std::span<const std::vector<std::uint8_t>>(&one, 1), o);
  ASSERT_FALSE(res);
  EXPECT_NE(res.error().message.find("gather"), std::string::npos);
  EXPECT_FALSE(volume::make_tie_ring({0, 0, 0}, {0, 0, 0}, 1.0));
  EXPECT_FALSE(volume::make_tie_ring({0, 0, 0}, {0, 0, 1}, 0.0));
}

}  // namespace
}  // namespace coif::growth
