// The suite's ground-truth grooms (include/coif/fidelity/groom.h): deterministic, on the scalp,
// outside the body, lengths plausible for each style, the face clear, and clearly different
// from one another.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "coif/fidelity/groom.h"
#include "coif/fidelity/metrics.h"
#include "coif/head/head_model.h"
#include "head/test_support.h"

namespace coif::fidelity {
namespace {

// One canonical head per test program (the head tests' fixture).
const head::HeadModel& canonical_head() { return head::testing::canonical_model(); }

constexpr int kStrands = 600;

// Generated once per groom for the whole test program.
const Strands& groom_strands(std::string_view name) {
  static std::map<std::string, Strands, std::less<>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  auto g = find_groom(name);
  EXPECT_TRUE(g) << g.error().message;
  auto s = generate_groom(**g, canonical_head(), GroomOptions{kStrands, 7});
  EXPECT_TRUE(s) << s.error().message;
  return cache.emplace(std::string(name), std::move(*s)).first->second;
}

double strand_length(const Strands& s, std::size_t i) {
  const auto p = s.strand_positions(i);
  double l = 0;
  for (std::size_t k = 1; k < p.size(); ++k) l += glm::distance(p[k - 1], p[k]);
  return l;
}

class EveryGroom : public ::testing::TestWithParam<std::string> {};

TEST(GroomRegistry, HasSixOrMoreDistinctNamedStyles) {
  EXPECT_GE(grooms().size(), 6u);
  for (const GroomInfo& g : grooms()) {
    auto found = find_groom(g.name);
    ASSERT_TRUE(found);
    EXPECT_EQ((*found)->name, g.name);
    EXPECT_FALSE(g.description.empty());
  }
  auto missing = find_groom("mohawk");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("chin_bob"), std::string::npos) << missing.error().message;
}

TEST(GroomRegistry, RefusesStrandCountsOutOfRange) {
  auto g = find_groom("chin_bob");
  ASSERT_TRUE(g);
  auto few = generate_groom(**g, canonical_head(), GroomOptions{10, 1});
  ASSERT_FALSE(few);
  EXPECT_NE(few.error().message.find("100..200000"), std::string::npos) << few.error().message;
}

TEST_P(EveryGroom, SameSeedSameStrandsOtherSeedOther) {
  auto g = find_groom(GetParam());
  ASSERT_TRUE(g);
  auto a = generate_groom(**g, canonical_head(), GroomOptions{300, 3});
  auto b = generate_groom(**g, canonical_head(), GroomOptions{300, 3});
  auto c = generate_groom(**g, canonical_head(), GroomOptions{300, 4});
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->offsets, b->offsets);
  ASSERT_EQ(a->positions.size(), b->positions.size());
  for (std::size_t i = 0; i < a->positions.size(); ++i)
    ASSERT_EQ(a->positions[i], b->positions[i]) << "point " << i;
  EXPECT_NE(a->positions, c->positions);
}

TEST_P(EveryGroom, HasTheRequestedStrandsEachValid) {
  const Strands& s = groom_strands(GetParam());
  EXPECT_TRUE(validate(s, GetParam()));
  EXPECT_EQ(s.strand_count(), static_cast<std::size_t>(kStrands));
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    ASSERT_GE(s.points_in(i), 24u);
    ASSERT_LE(s.points_in(i), 64u);
  }
}

TEST_P(EveryGroom, RootsOnTheScalpNoPointInsideTheBody) {
  const Strands& s = groom_strands(GetParam());
  const head::HeadModel& head = canonical_head();
  std::size_t inside = 0, first_inside = 0;
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    const glm::dvec3 root(s.strand_positions(i)[0]);
    const head::SurfacePoint near = head.closest(root);
    ASSERT_LT(near.distance, 0.2) << "strand " << i << " root is " << near.distance << " cm off the skin";
    ASSERT_TRUE(head.is_scalp_face(near.face)) << "strand " << i << " is not rooted on the scalp";
    for (const glm::vec3& p : s.strand_positions(i))
      if (head.inside(glm::dvec3(p)) && inside++ == 0) first_inside = i;
  }
  EXPECT_EQ(inside, 0u) << "points inside the body, first on strand " << first_inside;
}

// Per style: [shortest, longest] plausible median strand length, cm.
TEST_P(EveryGroom, LengthsArePlausibleForTheStyleAndVary) {
  static const std::map<std::string, std::pair<double, double>> range = {
      {"chin_bob", {12, 28}},   {"long_layered", {25, 60}}, {"ponytail", {28, 65}},
      {"shoulder_curly", {30, 80}}, {"short_crop", {2, 8}}, {"side_swept", {20, 50}},
      {"bun", {20, 55}}};
  const Strands& s = groom_strands(GetParam());
  std::vector<double> lengths;
  for (std::size_t i = 0; i < s.strand_count(); ++i) lengths.push_back(strand_length(s, i));
  std::sort(lengths.begin(), lengths.end());
  const double median = lengths[lengths.size() / 2];
  const auto it = range.find(GetParam());
  ASSERT_NE(it, range.end()) << "add the new groom's length range here";
  EXPECT_GE(median, it->second.first);
  EXPECT_LE(median, it->second.second);
  // Natural variation: not one length for every strand.
  EXPECT_GT(lengths[lengths.size() * 9 / 10] - lengths[lengths.size() / 10], 0.5);
}

TEST_P(EveryGroom, NoSegmentJumps) {
  const Strands& s = groom_strands(GetParam());
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    const auto p = s.strand_positions(i);
    for (std::size_t k = 1; k < p.size(); ++k)
      ASSERT_LT(glm::distance(p[k - 1], p[k]), 5.0) << "strand " << i << " point " << k << " from "
          << p[k - 1].x << " " << p[k - 1].y << " " << p[k - 1].z << " to " << p[k].x << " "
          << p[k].y << " " << p[k].z;
  }
}

// Hair parts around the face: nothing in front of the eyes, nose and mouth (the side-swept
// fringe may cover the forehead, above y = 3).
TEST_P(EveryGroom, TheFaceStaysClear) {
  const Strands& s = groom_strands(GetParam());
  std::size_t over_face = 0;
  for (const glm::vec3& p : s.positions)
    if (p.z > 4.0f && std::abs(p.x) < 4.0f && p.y > -10.0f && p.y < 2.5f) ++over_face;
  EXPECT_EQ(over_face, 0u);
}

INSTANTIATE_TEST_SUITE_P(Suite, EveryGroom, ::testing::Values(
    "chin_bob", "long_layered", "ponytail", "shoulder_curly", "short_crop", "side_swept", "bun"));

// The styles are clearly different: no two grooms share most of their occupied cells.
TEST(GroomRegistry, StylesOccupyClearlyDifferentVolumes) {
  for (std::size_t a = 0; a < grooms().size(); ++a)
    for (std::size_t b = a + 1; b < grooms().size(); ++b) {
      auto m = compare_strands(groom_strands(grooms()[a].name), groom_strands(grooms()[b].name));
      ASSERT_TRUE(m) << m.error().message;
      EXPECT_LT(m->occupancy_iou, 0.75) << grooms()[a].name << " vs " << grooms()[b].name;
    }
}

}  // namespace
}  // namespace coif::fidelity
