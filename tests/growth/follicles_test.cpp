// Follicle sampling: density per AREA of scalp (not per uv), maps honoured, determinism.
#include "coif/growth/follicles.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include <glm/geometric.hpp>
#include <unistd.h>

#include <gtest/gtest.h>

#include "coif/imaging/image.h"
#include "scene.h"

namespace coif::growth {
namespace {

const head::HeadModel& head() { return test::growth_scene().head; }

// Scalp area of the uv patch [u0,u1) x [v0,v1) by midpoint integration of the head's own area
// element on a fine grid: independent of ScalpDistribution's table.
double patch_area(double u0, double u1, double v0, double v1, int n = 48) {
  double sum = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      sum += head().scalp_area_density({u0 + (i + 0.5) / n * (u1 - u0), v0 + (j + 0.5) / n * (v1 - v0)});
  return sum * (u1 - u0) * (v1 - v0) / (double(n) * n);
}

std::vector<Follicle> sample(FollicleSampling mode, int count, std::uint64_t seed,
                             const ScalarMap& density = constant_map(1.0f),
                             FollicleStats* stats = nullptr) {
  auto dist = ScalpDistribution::build(head(), density);
  EXPECT_TRUE(dist) << dist.error().message;
  FollicleOptions o;
  o.sampling = mode;
  o.count = count;
  o.seed = seed;
  auto f = sample_follicles(head(), *dist, o, stats);
  EXPECT_TRUE(f) << f.error().message;
  return f ? *f : std::vector<Follicle>{};
}

TEST(ScalpDistribution, AreaMatchesTheScalpMesh) {
  auto dist = ScalpDistribution::build(head(), constant_map(1.0f));
  ASSERT_TRUE(dist) << dist.error().message;
  EXPECT_NEAR(dist->area(), head().scalp_area(), 0.02 * head().scalp_area());
  EXPECT_DOUBLE_EQ(dist->weighted_area(), dist->area());
  EXPECT_GT(dist->meridian_length(), 5.0);
}

// Strands per patch of scalp follow the patch's AREA. A 4 x 4 uv grid of patches differs in
// area by a large factor (the crown row is tiny), so sampling by uv would fail this badly.
void expect_uniform_per_area(FollicleSampling mode, double sigmas) {
  const int n = 20000;
  FollicleStats stats;
  const auto f = sample(mode, n, 7, constant_map(1.0f), &stats);
  ASSERT_EQ(std::int64_t(f.size()), n) << "missed " << stats.missed;
  const int k = 4;
  int counts[k][k] = {};
  for (const auto& x : f) counts[std::min(int(x.uv.y * k), k - 1)][std::min(int(x.uv.x * k), k - 1)]++;
  double total_area = 0, areas[k][k];
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) total_area += areas[j][i] = patch_area(double(i) / k, double(i + 1) / k, double(j) / k, double(j + 1) / k);
  double min_ratio = 1e9, max_ratio = 0;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const double expected = n * areas[j][i] / total_area;
      // Poisson noise for Random; stratified sampling is much tighter than that.
      const double tol = sigmas * std::sqrt(expected) + 0.01 * expected;
      EXPECT_NEAR(counts[j][i], expected, tol) << "patch u " << i << " v " << j;
      min_ratio = std::min(min_ratio, areas[j][i] / total_area * k * k);
      max_ratio = std::max(max_ratio, areas[j][i] / total_area * k * k);
    }
  // The test has teeth only if patches differ in area (uv sampling would give 1250 each).
  EXPECT_LT(min_ratio, 0.6);
  EXPECT_GT(max_ratio, 1.2);
}

TEST(SampleFollicles, JitteredIsUniformPerArea) { expect_uniform_per_area(FollicleSampling::Jittered, 1.0); }
TEST(SampleFollicles, UniformGridIsUniformPerArea) { expect_uniform_per_area(FollicleSampling::Uniform, 1.0); }
TEST(SampleFollicles, RandomIsUniformPerArea) { expect_uniform_per_area(FollicleSampling::Random, 4.5); }

TEST(SampleFollicles, PointsLieOnTheScalpWithOutwardNormals) {
  const auto f = sample(FollicleSampling::Jittered, 2000, 3);
  for (const auto& x : f) {
    const head::SurfacePoint s = head().closest(x.point);
    ASSERT_LT(s.distance, 1e-6);
    EXPECT_EQ(s.part, head::BodyPart::Scalp);
    EXPECT_NEAR(glm::length(x.normal), 1.0, 1e-9);
    // Outward: a point a little along the normal is outside.
    EXPECT_FALSE(head().inside(x.point + 0.05 * x.normal));
  }
}

// Jittered strata keep neighbours apart: the smallest distance between follicles is far
// larger than for independent random samples (no clumps).
TEST(SampleFollicles, JitteredHasFewerClumpsThanRandom) {
  auto close_pairs = [](const std::vector<Follicle>& f, double r) {
    int pairs = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t j = i + 1; j < f.size(); ++j)
        if (glm::length(f[i].point - f[j].point) < r) ++pairs;
    return pairs;
  };
  const auto jit = sample(FollicleSampling::Jittered, 1500, 5);
  const auto rnd = sample(FollicleSampling::Random, 1500, 5);
  EXPECT_LT(close_pairs(jit, 0.15) * 2, close_pairs(rnd, 0.15));
}

TEST(SampleFollicles, DensityMapScalesTheLocalDensity) {
  ScalarMap map;
  map.width = 64;
  map.height = 8;
  map.pixels.assign(64 * 8, 1.0f);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x) map.pixels[y * 64 + x] = 0.25f;  // u < 0.5 (subject's right)
  const int n = 20000;
  const auto f = sample(FollicleSampling::Jittered, n, 9, map);
  // Count well inside each half (bilinear blending spreads over a pixel at u = 0, 0.5).
  int dark = 0, bright = 0;
  for (const auto& x : f) {
    if (x.uv.x > 0.05 && x.uv.x < 0.45) ++dark;
    if (x.uv.x > 0.55 && x.uv.x < 0.95) ++bright;
  }
  const double a_dark = patch_area(0.05, 0.45, 0, 1), a_bright = patch_area(0.55, 0.95, 0, 1);
  const double ratio = (dark / a_dark) / (bright / a_bright);
  EXPECT_NEAR(ratio, 0.25, 0.02);
}

TEST(SampleFollicles, DensityMapLoadsFromAnImage) {
  const auto dir = std::filesystem::temp_directory_path() / ("coif_growth_map_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  imaging::Image img = imaging::make_image(32, 16, 1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) img.at(x, y) = y < 8 ? 0.0f : 1.0f;  // nothing near the crown
  ASSERT_TRUE(imaging::write_image(img, dir / "density.png"));
  auto map = load_scalar_map(dir / "density.png", "parameters.growth.density_map");
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->width, 32);
  EXPECT_FLOAT_EQ(map->sample({0.3, 0.1}), 0.0f);
  EXPECT_FLOAT_EQ(map->sample({0.3, 0.9}), 1.0f);
  const auto f = sample(FollicleSampling::Jittered, 3000, 1, *map);
  for (const auto& x : f) EXPECT_GT(x.uv.y, 0.45) << "follicle in the black half";
  std::filesystem::remove_all(dir);

  auto missing = load_scalar_map(dir / "nope.png", "parameters.growth.density_map");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::NotFound);
  EXPECT_NE(missing.error().message.find("parameters.growth.density_map"), std::string::npos);
}

TEST(SampleFollicles, DensityGivesStrandsPerSquareCentimetre) {
  auto dist = ScalpDistribution::build(head(), constant_map(1.0f));
  ASSERT_TRUE(dist);
  FollicleOptions o;
  o.density = 20.0;
  FollicleStats st;
  auto f = sample_follicles(head(), *dist, o, &st);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_NEAR(double(st.requested), 20.0 * head().scalp_area(), 0.02 * 20.0 * head().scalp_area());
  EXPECT_EQ(std::int64_t(f->size()), st.requested - 0);
}

TEST(SampleFollicles, RefusesBadCountsAndBlackMaps) {
  auto dist = ScalpDistribution::build(head(), constant_map(1.0f));
  ASSERT_TRUE(dist);
  FollicleOptions o;
  o.count = 0;
  auto r = sample_follicles(head(), *dist, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  auto black = ScalpDistribution::build(head(), constant_map(0.0f));
  ASSERT_FALSE(black);
  EXPECT_NE(black.error().message.find("density_map"), std::string::npos);
}

TEST(SampleFollicles, DeterministicForASeed) {
  for (auto mode : {FollicleSampling::Jittered, FollicleSampling::Random}) {
    const auto a = sample(mode, 3000, 11), b = sample(mode, 3000, 11), c = sample(mode, 3000, 12);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(Follicle)));
    ASSERT_EQ(a.size(), c.size());
    EXPECT_NE(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(Follicle)));
  }
}

}  // namespace
}  // namespace coif::growth
