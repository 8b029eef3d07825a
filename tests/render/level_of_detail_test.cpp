// Level of detail: the strand order's prefixes are deterministic, nested and spatially uniform;
// the reduced frame of the sphere head looks like the full one (on lavapipe, validation layer on).
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <gtest/gtest.h>

#include "coif/render/hair_renderer.h"
#include "coif/render/level_of_detail.h"
#include "hair_test_scenes.h"
#include "vulkan_test_env.h"

namespace coif::render {
namespace {

using testing::HairStyle;
using testing::make_hair;

TEST(LodOrder, IsAPermutationAndTheSameOnEveryRun) {
  const Strands hair = make_hair(HairStyle::Wavy, 3001, 8.0f, 9);
  const LodOrder a = lod_order(hair), b = lod_order(hair);
  ASSERT_EQ(a.rank.size(), 3001u);
  EXPECT_EQ(a.rank, b.rank);
  std::vector<std::uint32_t> sorted = a.rank;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
  EXPECT_TRUE(lod_order(Strands{}).rank.empty());
  EXPECT_TRUE(lod_subset(LodOrder{}, 0.5f).empty());
}

TEST(LodSubset, HasTheAskedSizeAndGrowsByAddingStrands) {
  const Strands hair = make_hair(HairStyle::Straight, 5000, 8.0f, 4);
  const LodOrder order = lod_order(hair);
  std::vector<std::uint32_t> previous;
  for (float f : {0.0f, 0.01f, 0.05f, 0.1f, 0.33f, 0.5f, 0.9f, 1.0f, 2.0f}) {
    const std::vector<std::uint32_t> s = lod_subset(order, f);
    const std::size_t expect =
        std::clamp<std::size_t>(std::size_t(std::llround(std::clamp(f, 0.0f, 1.0f) * 5000.0)), 1, 5000);
    EXPECT_EQ(s.size(), expect) << "fraction " << f;
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    // Nested: every strand of a smaller fraction stays (no popping while the LOD adapts).
    EXPECT_TRUE(std::includes(s.begin(), s.end(), previous.begin(), previous.end())) << f;
    previous = s;
  }
}

// Roots binned by direction from the head centre (8 azimuth x 4 elevation cells): each cell
// keeps its share of the strands, within 12% (+2 strands), and the squared errors over the
// cells are less than half those of a subset drawn by hashing the strand index (what "every
// strand with a random number below f" would give).
TEST(LodSubset, KeepsEveryScalpRegionsShare) {
  const Strands hair = make_hair(HairStyle::Wavy, 20000, 8.0f, 21);
  const LodOrder order = lod_order(hair);
  auto cell = [&](std::uint32_t strand) {
    const glm::vec3 r = hair.positions[hair.offsets[strand]];
    const float az = std::atan2(r.z, r.x) + 3.14159265f;
    const float el = std::asin(std::clamp(r.y / std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), -1.0f, 1.0f));
    const int a = std::min(7, int(az / (2.0f * 3.14159265f) * 8.0f));
    const int e = std::clamp(int((el + 1.5707964f) / 3.14159265f * 4.0f), 0, 3);
    return a * 4 + e;
  };
  auto hash01 = [](std::uint32_t x) {  // lowbias32
    x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
    return double(x) / 4294967296.0;
  };
  std::map<int, int> all;
  for (std::uint32_t i = 0; i < hair.strand_count(); ++i) ++all[cell(i)];
  for (const float f : {0.05f, 0.1f, 0.25f}) {
    std::map<int, int> kept, hashed;
    for (const std::uint32_t i : lod_subset(order, f)) ++kept[cell(i)];
    for (std::uint32_t i = 0; i < hair.strand_count(); ++i)
      if (hash01(i) < f) ++hashed[cell(i)];
    int cells = 0;
    double err_lod = 0.0, err_hash = 0.0;
    for (const auto& [c, n] : all) {
      if (n < 400) continue;
      ++cells;
      const double expect = f * n;
      EXPECT_LE(std::abs(kept[c] - expect), 2.0 + 0.12 * expect)
          << "cell " << c << " fraction " << f << ": " << kept[c] << " of " << n;
      err_lod += (kept[c] - expect) * (kept[c] - expect);
      err_hash += (hashed[c] - expect) * (hashed[c] - expect);
    }
    EXPECT_GE(cells, 8);
    EXPECT_LT(err_lod, 0.5 * err_hash) << "fraction " << f;
  }
}

TEST(InteractiveSettings, ScalesTheFrameAndCompensatesTheMissingStrands) {
  RenderSettings full;
  full.width = 1280;
  full.height = 720;
  full.shading_model = ShadingModel::Marschner;
  full.orientation_aov = true;
  const RenderSettings s = interactive_settings(full, {0.25f, 0.5f});
  EXPECT_EQ(s.width, 640u);
  EXPECT_EQ(s.height, 360u);
  EXPECT_FLOAT_EQ(s.strand_density, 4.0f);
  EXPECT_EQ(s.point_stride, 2u);
  EXPECT_TRUE(s.per_point_shading);
  EXPECT_EQ(interactive_settings(full, {1.0f, 0.25f}).point_stride, 4u);
  EXPECT_EQ(interactive_settings(full, {1.0f, 0.1f}).point_stride, 4u);
  EXPECT_LE(s.k_nearest, 4u);
  EXPECT_LE(s.shadow.map_size, 256u);
  EXPECT_EQ(s.shading_model, ShadingModel::KajiyaKay);
  EXPECT_FALSE(s.orientation_aov);
  EXPECT_TRUE(validate(s));
  const RenderSettings same = interactive_settings(full, LodState{});
  EXPECT_EQ(same.width, 1280u);
  EXPECT_FLOAT_EQ(same.strand_density, 1.0f);
}

TEST(Upscale, KeepsFlatImagesAndInterpolatesRamps) {
  Image small;
  small.width = 4;
  small.height = 2;
  for (std::uint32_t y = 0; y < 2; ++y)
    for (std::uint32_t x = 0; x < 4; ++x) {
      for (int c = 0; c < 3; ++c) small.rgba.push_back(std::uint8_t(x * 60));
      small.rgba.push_back(255);
      for (int c = 0; c < 3; ++c) small.linear.push_back(float(x));
      small.linear.push_back(1.0f);
    }
  const Image big = upscale(small, 8, 4);
  ASSERT_EQ(big.rgba.size(), 8u * 4u * 4u);
  ASSERT_EQ(big.linear.size(), 8u * 4u * 4u);
  for (std::uint32_t y = 0; y < 4; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) {
      const float expect = std::clamp((x + 0.5f) * 0.5f - 0.5f, 0.0f, 3.0f);
      EXPECT_NEAR(big.linear[(y * 8 + x) * 4], expect, 1e-5f) << x << "," << y;
      EXPECT_EQ(big.rgba[(y * 8 + x) * 4 + 3], 255);
    }
}

// ---- On lavapipe ----

double mean_channel(const Image& img, int c) {
  double sum = 0.0;
  for (std::size_t i = 0; i < std::size_t(img.width) * img.height; ++i) sum += img.linear[i * 4 + c];
  return sum / double(std::size_t(img.width) * img.height);
}

TEST(LodRender, AnInteractiveFrameLooksLikeTheFullOne) {
  auto log = std::make_shared<ValidationLog>();
  auto renderer = HairRenderer::create(testing::validated_lavapipe_options(log));
  ASSERT_TRUE(renderer) << renderer.error().message;
  const auto head = testing::make_sphere({0, 0, 0}, 8.0f, 24, 32);
  const Strands hair = make_hair(HairStyle::Wavy, 6000, 8.0f, 17, 0.02f);
  RenderSettings full;
  full.width = 256;
  full.height = 256;
  full.shadow.map_size = 512;
  full.background.a = 0.0f;  // so alpha is the coverage of hair and head
  const Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -15, -10}, {10, 9.5f, 10}, 1.0f);
  const Scene scene = testing::make_scene(&hair, &head);
  auto ref = renderer->render(scene, cam, full);
  ASSERT_TRUE(ref) << ref.error().message;

  const LodOrder order = lod_order(hair);
  const LodState st{0.2f, 0.5f};
  const std::vector<std::uint32_t> subset = lod_subset(order, st.strand_fraction);
  Scene thin = scene;
  thin.strand_subset = subset;
  auto lod = renderer->render(thin, cam, interactive_settings(full, st));
  ASSERT_TRUE(lod) << lod.error().message;
  EXPECT_EQ(lod->width, 128u);
  EXPECT_LT(lod->stats.fragments, ref->stats.fragments / 4);
  const Image shown = upscale(*lod, full.width, full.height);

  // The same without alpha compensation: visibly thinner hair.
  RenderSettings uncompensated = interactive_settings(full, st);
  uncompensated.strand_density = 1.0f;
  auto thin_look = renderer->render(thin, cam, uncompensated);
  ASSERT_TRUE(thin_look) << thin_look.error().message;
  const Image thin_shown = upscale(*thin_look, full.width, full.height);

  // Mean colour within 5% (shadows included: the thinned fibres are drawn wider in the light's
  // depth map, or light would leak through the gaps).
  for (int c = 0; c < 3; ++c) {
    const double m_ref = mean_channel(*ref, c), m_lod = mean_channel(shown, c);
    EXPECT_NEAR(m_lod, m_ref, 0.05 * m_ref) << "channel " << c;
  }
  // Coverage (alpha over the transparent background) within 3%, and the alpha compensation is
  // what keeps it: without it the thinned hair lets through much more of the background.
  const double cov_ref = mean_channel(*ref, 3), cov_lod = mean_channel(shown, 3),
               cov_thin = mean_channel(thin_shown, 3);
  EXPECT_NEAR(cov_lod, cov_ref, 0.03 * cov_ref);
  EXPECT_LT(cov_thin, cov_ref - 0.1 * cov_ref) << "the test scene does not need compensation";
  EXPECT_EQ(log->count(), 0) << testing::describe(*log);
}

}  // namespace
}  // namespace coif::render
