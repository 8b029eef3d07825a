#include "coif/volume/volume.h"

#include <gtest/gtest.h>

#include <cmath>

#include "volume/analytic_body.h"

namespace coif::volume {
namespace {

TEST(Volume, GridCoversTheBoxWithWholeCellsCentredOnIt) {
  VolumeSpec spec{{-10, -5, 0}, {10.5, 5, 3}, 1.0};
  auto g = make_grid(spec);
  ASSERT_TRUE(g.has_value()) << g.error().message;
  EXPECT_EQ(g->dims, glm::ivec3(21, 10, 3));
  EXPECT_NEAR(g->box_min().x, -10.25, 1e-12);
  EXPECT_NEAR(g->box_max().x, 10.75, 1e-12);
  EXPECT_NEAR(g->box_min().y, -5, 1e-12);
  // index / coords round trip, centre / cell_of agree.
  for (std::int64_t i : {std::int64_t(0), std::int64_t(17), g->count() - 1}) {
    const glm::ivec3 c = g->coords(i);
    EXPECT_EQ(g->index(c), i);
    EXPECT_EQ(g->cell_of(g->center(c)), c);
  }
}

TEST(Volume, RefusesBadCellSizesAndBoxes) {
  for (double h : {0.0, -1.0, double(NAN), double(INFINITY)}) {
    auto g = make_grid({{0, 0, 0}, {1, 1, 1}, h});
    ASSERT_FALSE(g.has_value()) << h;
    EXPECT_EQ(g.error().kind, ErrorKind::BadInput);
    EXPECT_NE(g.error().message.find("cell size"), std::string::npos) << g.error().message;
  }
  auto empty = make_grid({{0, 0, 0}, {1, 0, 1}, 0.5});
  ASSERT_FALSE(empty.has_value());
  EXPECT_NE(empty.error().message.find("empty"), std::string::npos) << empty.error().message;
  auto inverted = make_grid({{0, 0, 0}, {-1, 1, 1}, 0.5});
  EXPECT_FALSE(inverted.has_value());
  auto nan_box = make_grid({{0, NAN, 0}, {1, 1, 1}, 0.5});
  EXPECT_FALSE(nan_box.has_value());
}

TEST(Volume, RefusesResolutionsBeyondMemorySayingHowMuch) {
  // 0.01 cm over 60 cm: 6000^3 cells, far beyond any machine and the hard cap.
  auto g = make_grid({{-30, -30, -30}, {30, 30, 30}, 0.01});
  ASSERT_FALSE(g.has_value());
  const std::string& m = g.error().message;
  EXPECT_NE(m.find("0.01 cm cell over 60x60x60 cm needs 27.6 TB"), std::string::npos) << m;
  EXPECT_NE(m.find("this machine has"), std::string::npos) << m;
  EXPECT_NE(m.find("use a larger cell size"), std::string::npos) << m;
  // The suggested size really fits (at half the limit).
  const double have = std::min(double(physical_memory_bytes()), double(kVolumeMemoryCap));
  const auto pos = m.find("at least ");
  ASSERT_NE(pos, std::string::npos);
  const double suggested = std::stod(m.substr(pos + 9));
  EXPECT_LE(double(volume_memory_bytes(std::int64_t(std::pow(60.0 / suggested, 3)))), have);
  // A sane resolution passes.
  EXPECT_TRUE(make_grid({{-30, -30, -30}, {30, 30, 30}, 1.0}).has_value());
  EXPECT_EQ(format_bytes(2.6e12), "2.6 TB");
  EXPECT_EQ(format_bytes(512e6), "512 MB");
}

TEST(Volume, AutoBoxWrapsThePointsWithTheMargin) {
  const std::vector<glm::dvec3> pts = {{1, 2, 3}, {-1, 5, 0}};
  auto spec = auto_box(pts, 2.0, 0.5);
  ASSERT_TRUE(spec.has_value());
  EXPECT_EQ(spec->box_min, glm::dvec3(-3, 0, -2));
  EXPECT_EQ(spec->box_max, glm::dvec3(3, 7, 5));
  EXPECT_FALSE(auto_box({}, 2.0, 0.5).has_value());
  EXPECT_FALSE(auto_box(pts, -1.0, 0.5).has_value());
  const std::vector<glm::dvec3> bad = {{0, NAN, 0}};
  EXPECT_FALSE(auto_box(bad, 1.0, 0.5).has_value());
}

TEST(Volume, CellsWithCentresInsideTheBodyAreRemoved) {
  test::AnalyticBody body;
  body.head_radius = 5.0;
  auto v = make_volume({{-8, -8, -8}, {8, 8, 8}, 1.0}, &body);
  ASSERT_TRUE(v.has_value());
  const Grid& g = v->grid;
  std::int64_t removed = 0;
  for (std::int64_t i = 0; i < g.count(); ++i) {
    const bool inside = glm::length(g.center(g.coords(i))) <= 5.0;
    EXPECT_EQ(v->kind[i] == CellKind::Body, inside);
    EXPECT_EQ(v->removed(i), inside);
    removed += inside;
  }
  EXPECT_EQ(count_cells(*v).body, removed);
  // About the ball's volume in 1 cm^3 cells.
  EXPECT_NEAR(double(removed), 4.0 / 3.0 * M_PI * 125.0, 40.0);
}

}  // namespace
}  // namespace coif::volume
