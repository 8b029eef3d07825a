// Properties of the hair renderer on lavapipe with the validation layer on: every test checks
// that not one validation message was counted.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "coif/core/log.h"
#include "coif/render/hair_renderer.h"
#include "coif/render/image_io.h"
#include "hair_test_scenes.h"
#include "vulkan_test_env.h"

namespace coif::render {
namespace {

using testing::describe;
using testing::HairStyle;
using testing::make_hair;
using testing::make_scene;
using testing::make_sphere;
using testing::SphereMesh;
using testing::validated_lavapipe_options;

// One renderer (and one validated lavapipe context) for the whole suite: creating pipelines
// under the validation layer is the slow part.
class HairRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_ = std::make_shared<ValidationLog>();
    auto r = HairRenderer::create(validated_lavapipe_options(log_));
    ASSERT_TRUE(r) << r.error().message;
    renderer_ = new HairRenderer(std::move(*r));
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
    EXPECT_EQ(log_->count(), 0) << describe(*log_);
  }
  void TearDown() override { EXPECT_EQ(log_->count(), 0) << describe(*log_); }

  static Image render(const Scene& scene, const Camera& camera, const RenderSettings& s) {
    auto img = renderer_->render(scene, camera, s);
    EXPECT_TRUE(img) << img.error().message;
    if (!img) return {};
    // Where COIF_RENDER_TEST_DUMP names a folder, keep every image for a look.
    if (const char* dump = std::getenv("COIF_RENDER_TEST_DUMP")) {
      const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
      const std::string name = std::string(info->name()) + "-" + std::to_string(dump_serial_++);
      (void)write_png(*img, std::filesystem::path(dump) / (name + ".png"));
    }
    return std::move(*img);
  }

  static inline std::shared_ptr<ValidationLog> log_;
  static inline HairRenderer* renderer_ = nullptr;
  static inline int dump_serial_ = 0;
};

RenderSettings small_settings(std::uint32_t w = 128, std::uint32_t h = 128) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.shadow.map_size = 256;
  s.orientation_aov = true;
  return s;
}

// One straight strand along `dir` through the origin, seen by an orthographic front camera of
// half-height 10 cm (so 1 pixel = 20/h cm).
Strands line_strand(glm::vec3 dir, float radius, glm::vec3 offset = {0, 0, 0}) {
  Strands s;
  std::vector<glm::vec3> pts;
  std::vector<float> radii;
  for (int i = 0; i <= 20; ++i) {
    pts.push_back(offset + dir * (-8.0f + 16.0f * float(i) / 20.0f));
    radii.push_back(radius);
  }
  s.add_strand(pts, radii);
  return s;
}

Camera ortho_front(float half_height = 10.0f) {
  Camera c;
  c.eye = {0, 0, 30};
  c.target = {0, 0, 0};
  c.projection = Projection::Orthographic;
  c.ortho_half_height = half_height;
  return c;
}

TEST_F(HairRendererTest, RibbonCoverageMatchesTheFibreWidthAndEdgesArePartial) {
  RenderSettings s = small_settings();
  s.hair.opacity = 1.0f;
  s.shadow.enabled = false;
  const float px_cm = 20.0f / 128.0f;
  // A horizontal fibre 3.3 px wide, centred off the pixel grid, and one of 0.4 px.
  for (const float width_px : {3.3f, 0.4f}) {
    Strands strand = line_strand({1, 0, 0}, 0.5f * width_px * px_cm, {0, 0.37f * px_cm, 0});
    Image img = render(make_scene(&strand, nullptr), ortho_front(), s);
    ASSERT_EQ(img.orientation.size(), 128u * 128u * 2);
    for (int x : {30, 64, 97}) {
      double sum = 0.0;
      int partial = 0;
      for (int y = 0; y < 128; ++y) {
        const float c = img.orientation[(std::size_t(y) * 128 + x) * 2 + 1];
        sum += c;
        if (c > 0.02f && c < 0.98f) ++partial;
      }
      // The coverage of one column integrates to the fibre's width in pixels.
      EXPECT_NEAR(sum, width_px, 0.08 * width_px + 0.02) << "width " << width_px << " column " << x;
      EXPECT_GE(partial, 1) << "no partially covered pixel at the ribbon edge, column " << x;
    }
  }
}

TEST_F(HairRendererTest, OrientationAovFollowsTheProjectedStrand) {
  RenderSettings s = small_settings();
  s.shadow.enabled = false;
  const float pi = 3.14159265f;
  struct Case {
    glm::vec3 dir;
    float angle;  // in image coordinates: x right, y down the rows
  } cases[] = {{{1, 0, 0}, 0.0f}, {{0, 1, 0}, 0.5f * pi}, {{1, 1, 0}, 0.75f * pi}, {{1, -1, 0}, 0.25f * pi}};
  for (const Case& c : cases) {
    Strands strand = line_strand(glm::normalize(c.dir), 0.1f);
    Image img = render(make_scene(&strand, nullptr), ortho_front(), s);
    int checked = 0;
    for (std::size_t i = 0; i < 128u * 128u; ++i) {
      if (img.orientation[i * 2 + 1] < 0.3f) continue;
      const float a = img.orientation[i * 2];
      ASSERT_GE(a, 0.0f);
      ASSERT_LT(a, pi);
      // Angles are defined modulo pi: compare on the circle of doubled angles.
      const float diff = std::abs(std::remainder(2.0f * (a - c.angle), 2.0f * pi)) * 0.5f;
      EXPECT_LT(diff, 0.01f) << "direction " << c.dir.x << "," << c.dir.y << " angle " << a;
      ++checked;
    }
    EXPECT_GT(checked, 50);
  }
}

double mean_hair_luminance(const Image& img) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < std::size_t(img.width) * img.height; ++i) {
    if (img.orientation[i * 2 + 1] < 0.6f) continue;
    const float* c = &img.linear[i * 4];
    sum += 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    ++n;
  }
  return n ? sum / n : 0.0;
}

TEST_F(HairRendererTest, AnOccluderInFrontOfTheKeyLightDarkensTheHair) {
  const auto head = make_sphere({0, 0, 0}, 8.0f, 16, 24);
  const Strands hair = make_hair(HairStyle::Straight, 600, 8.0f, 7);
  RenderSettings s = small_settings();
  s.key.position = {60.0f, 8.0f, 8.0f};
  const Camera cam = frame_bounds(ViewPreset::Front, {-10, -14, -10}, {10, 10, 10}, 1.0f);
  const Image lit = render(make_scene(&hair, &head), cam, s);

  // A square plate halfway to the light (on +x), facing it, out of the camera's view.
  SphereMesh with_plate = head;
  const glm::vec3 c{35.0f, 4.0f, 4.0f};
  const std::uint32_t b = static_cast<std::uint32_t>(with_plate.positions.size());
  for (glm::vec3 corner : {glm::vec3(0, -25, -25), glm::vec3(0, 25, -25), glm::vec3(0, 25, 25),
                           glm::vec3(0, -25, 25)}) {
    with_plate.positions.push_back(c + corner);
    with_plate.normals.push_back({1, 0, 0});
  }
  with_plate.indices.insert(with_plate.indices.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
  const Image shadowed = render(make_scene(&hair, &with_plate), cam, s);

  const double l_lit = mean_hair_luminance(lit), l_shadow = mean_hair_luminance(shadowed);
  EXPECT_GT(l_lit, 0.0);
  EXPECT_LT(l_shadow, 0.6 * l_lit) << "lit " << l_lit << " shadowed " << l_shadow;

  // Self-shadowing alone (no plate) darkens the hair too, against shadows switched off.
  RenderSettings off = s;
  off.shadow.enabled = false;
  const Image unshadowed = render(make_scene(&hair, &head), cam, off);
  EXPECT_LT(l_lit, mean_hair_luminance(unshadowed));
}

// The deep opacity map counts the fibres really between a point and the key light: under a slab
// of N layers of touching fibres (each layer covers the light's view once), the light reaching a
// floor falls as exp(-N * absorption), however far apart the layers are. The hair is made too
// faint for the camera (its fragments fall under the renderer's 1/1024 alpha floor) but still
// casts its shadow, so the floor's brightness against the bare floor is the visibility.
TEST_F(HairRendererTest, LightThroughASlabOfFibreLayersFallsWithTheirNumberWhateverTheSpacing) {
  SphereMesh floor;
  for (glm::vec3 corner : {glm::vec3(-8, 0, -8), glm::vec3(8, 0, -8), glm::vec3(8, 0, 8), glm::vec3(-8, 0, 8)}) {
    floor.positions.push_back(corner);
    floor.normals.push_back({0, 1, 0});
  }
  floor.indices = {0, 1, 2, 0, 2, 3};
  const float radius = 0.05f, gap = 0.3f;
  // Layers of fibres along x, side by side in z, `spacing` cm apart in height above the floor.
  auto slab = [&](int layers, float spacing) {
    Strands s;
    for (int l = 0; l < layers; ++l)
      for (int f = 0; f < 70; ++f) {
        const float y = gap + spacing * float(l), z = -3.5f + 2.0f * radius * (float(f) + 0.5f);
        std::vector<glm::vec3> pts;
        for (int i = 0; i <= 12; ++i) pts.push_back({-4.0f + 8.0f * float(i) / 12.0f, y, z});
        s.add_strand(pts, std::vector<float>(pts.size(), radius));
      }
    return s;
  };
  Camera cam;
  cam.projection = Projection::Orthographic;
  cam.eye = {0, 30, 0.01f};
  cam.target = {0, 0, 0};
  cam.up = {0, 0, -1};
  cam.ortho_half_height = 8.0f;
  RenderSettings s = small_settings(96, 96);
  s.ambient = glm::vec3(0.0f);
  s.fill.intensity = 0.0f;
  s.key.position = {0, 40, 0};
  s.hair.opacity = 0.0005f;  // invisible to the camera, opaque to the light's count
  // The floor's mean linear brightness over the slab's middle (1.5 cm inside its edges).
  auto floor_light = [&](const Image& img) {
    double sum = 0.0;
    int n = 0;
    for (std::uint32_t y = 0; y < img.height; ++y)
      for (std::uint32_t x = 0; x < img.width; ++x) {
        const float wx = (float(x) + 0.5f) / float(img.width) * 16.0f - 8.0f;
        const float wz = (float(y) + 0.5f) / float(img.height) * 16.0f - 8.0f;
        if (std::abs(wx) > 2.5f || std::abs(wz) > 2.0f) continue;
        sum += img.linear[(std::size_t(y) * img.width + x) * 4 + 1];
        ++n;
      }
    return n ? sum / n : 0.0;
  };
  for (const RasterMode mode : {RasterMode::Compute, RasterMode::LinkedList}) {
    s.raster = mode;
    // The bare floor, framed and lit as with the slab (the scene's bounds set the light's box).
    const Strands far_away = [&] {
      Strands one;
      const std::vector<glm::vec3> pts{{-4, gap, 7.5f}, {4, gap, 7.5f}};
      one.add_strand(pts, std::vector<float>{radius, radius});
      return one;
    }();
    const double bare = floor_light(render(make_scene(&far_away, &floor), cam, s));
    ASSERT_GT(bare, 0.0);
    for (const float spacing : {0.1f, 0.4f, 1.5f})
      for (int layers = 1; layers <= 4; ++layers) {
        const Strands hair = slab(layers, spacing);
        const double lit = floor_light(render(make_scene(&hair, &floor), cam, s));
        const double expected = std::exp(-double(layers) * s.shadow.absorption);
        EXPECT_NEAR(lit / bare, expected, 0.1 * expected)
            << layers << " layers " << spacing << " cm apart, " << to_string(mode) << ": visibility "
            << lit / bare << ", exp(-N absorption) = " << expected;
      }
  }
}

// A holdout head (hair over a photo in the app) hides the hair behind it and leaves its own
// pixels transparent; the hair in front is drawn as with a visible head.
TEST_F(HairRendererTest, AHoldoutHeadHidesHairBehindItAndStaysTransparent) {
  const auto head = make_sphere({0, 0, 0}, 8.0f, 16, 24);
  const Strands hair = make_hair(HairStyle::Straight, 600, 8.0f, 7);
  RenderSettings s = small_settings();
  s.background = {0.0f, 0.0f, 0.0f, 0.0f};
  const Camera cam = frame_bounds(ViewPreset::Front, {-10, -14, -10}, {10, 10, 10}, 1.0f);
  const Image shown = render(make_scene(&hair, &head), cam, s);
  RenderSettings h = s;
  h.head_holdout = true;
  const Image holdout = render(make_scene(&hair, &head), cam, h);
  const Image head_only = render(make_scene(nullptr, &head), cam, s);
  const Image hair_only = render(make_scene(&hair, nullptr), cam, s);
  std::size_t head_px = 0, hidden = 0, same_front = 0, front_px = 0;
  for (std::size_t i = 0; i < std::size_t(s.width) * s.height; ++i) {
    const float a_head = head_only.linear[i * 4 + 3], a_hold = holdout.linear[i * 4 + 3];
    const float a_hair = hair_only.linear[i * 4 + 3], a_shown = shown.linear[i * 4 + 3];
    ASSERT_TRUE(std::isfinite(a_hold));
    if (a_head > 0.99f) {
      ++head_px;
      // Over the head, the holdout image's alpha is the hair in front only: never more than
      // where the head is drawn, and no more than all the hair.
      EXPECT_LE(a_hold, a_shown + 1e-4f);
      EXPECT_LE(a_hold, a_hair + 1e-4f);
      if (a_hair > 0.2f && a_hold < 0.5f * a_hair) ++hidden;  // hair behind the head, hidden
    } else if (a_hair > 0.05f) {
      ++front_px;
      if (std::fabs(a_hold - a_hair) < 0.02f) ++same_front;  // beside the head: as without it
    }
  }
  ASSERT_GT(head_px, 100u);
  EXPECT_GT(hidden, head_px / 20) << "hair behind the holdout head must not show";
  ASSERT_GT(front_px, 50u);
  EXPECT_GT(same_front, front_px * 9 / 10);
  EXPECT_EQ(log_->count(), 0);
}

// Both paths: the linked list appends and the compute rasteriser's tile lists fill in whatever
// order the atomics give, but the K nearest are ordered by (depth, segment id) and the tail sums
// are integer.
TEST_F(HairRendererTest, TwoRendersAreBitIdenticalAndFinite) {
  const auto head = make_sphere({0, 0, 0}, 8.0f, 16, 24);
  const Strands hair = make_hair(HairStyle::Wavy, 800, 8.0f, 11);
  const Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -14, -10}, {10, 10, 10}, 1.0f);
  for (const RasterMode mode : {RasterMode::LinkedList, RasterMode::Compute}) {
    RenderSettings s = small_settings();
    s.raster = mode;
    const Image a = render(make_scene(&hair, &head), cam, s);
    const Image b = render(make_scene(&hair, &head), cam, s);
    EXPECT_EQ(a.rgba, b.rgba) << to_string(mode);
    EXPECT_TRUE(a.linear == b.linear) << to_string(mode);
    EXPECT_TRUE(a.orientation == b.orientation) << to_string(mode);
    EXPECT_GT(mode == RasterMode::Compute ? a.stats.view_pairs : a.stats.fragments, 1000u);
    EXPECT_EQ(a.stats.dropped_fragments, 0u);
    for (float v : a.linear) ASSERT_TRUE(std::isfinite(v));
    for (float v : a.orientation) ASSERT_TRUE(std::isfinite(v));
  }
}

TEST_F(HairRendererTest, ATinyNodePoolGrowsAndGivesTheSameImage) {
  const auto head = make_sphere({0, 0, 0}, 8.0f, 16, 24);
  const Strands hair = make_hair(HairStyle::Curly, 300, 8.0f, 5);
  RenderSettings s = small_settings();
  const Camera cam = frame_bounds(ViewPreset::Back, {-10, -14, -10}, {10, 10, 10}, 1.0f);
  const Image big = render(make_scene(&hair, &head), cam, s);
  ASSERT_EQ(big.stats.attempts, 1u);

  auto fresh = HairRenderer::create(validated_lavapipe_options(log_));
  ASSERT_TRUE(fresh) << fresh.error().message;
  s.initial_node_capacity = 64;
  auto small = fresh->render(make_scene(&hair, &head), cam, s);
  ASSERT_TRUE(small) << small.error().message;
  EXPECT_GT(small->stats.attempts, 1u);
  EXPECT_GE(small->stats.node_capacity, small->stats.fragments);
  EXPECT_EQ(small->stats.dropped_fragments, 0u);
  EXPECT_EQ(small->stats.fragments, big.stats.fragments);
  EXPECT_EQ(small->rgba, big.rgba);
}

TEST_F(HairRendererTest, APoolCappedBelowTheFrameDrawsBandsAndGivesTheSameImage) {
  const auto head = make_sphere({0, 0, 0}, 8.0f, 16, 24);
  const Strands hair = make_hair(HairStyle::Wavy, 600, 8.0f, 3);
  RenderSettings s = small_settings(96, 80);
  const Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -14, -10}, {10, 10, 10}, 96.0f / 80.0f);
  const Image whole = render(make_scene(&hair, &head), cam, s);
  ASSERT_EQ(whole.stats.bands, 1u);
  ASSERT_EQ(whole.stats.dropped_fragments, 0u);
  ASSERT_GT(whole.stats.fragments, 2000u);

  // A pool of a sixth of the frame's fragments: at least 6 bands, nothing dropped, and the
  // same pixels, since every pixel's list is the same whichever band it is resolved in.
  auto fresh = HairRenderer::create(validated_lavapipe_options(log_));
  ASSERT_TRUE(fresh) << fresh.error().message;
  s.max_node_bytes = 20ull * (whole.stats.fragments / 6);
  coif::log::ScopedCapture capture;
  auto banded = fresh->render(make_scene(&hair, &head), cam, s);
  ASSERT_TRUE(banded) << banded.error().message;
  EXPECT_GE(banded->stats.bands, 6u);
  EXPECT_EQ(banded->stats.dropped_fragments, 0u);
  EXPECT_EQ(banded->stats.fragments, whole.stats.fragments);
  EXPECT_EQ(banded->stats.node_capacity, whole.stats.fragments / 6);
  EXPECT_EQ(capture.count(coif::log::Level::Warning), 0) << capture.text();
  EXPECT_EQ(banded->rgba, whole.rgba);
  EXPECT_TRUE(banded->linear == whole.linear);
  EXPECT_TRUE(banded->orientation == whole.orientation);

  // The next frame of that size starts in bands (no whole-frame attempt to count fragments).
  auto again = fresh->render(make_scene(&hair, &head), cam, s);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_LT(again->stats.attempts, banded->stats.attempts);
  EXPECT_EQ(again->stats.fragments, whole.stats.fragments);
  EXPECT_EQ(again->rgba, whole.rgba);
  EXPECT_GT(again->stats.shadow_ms + again->stats.head_ms, 0.0);
}

TEST_F(HairRendererTest, APoolSmallerThanOneRowReportsDroppedFragments) {
  const Strands hair = make_hair(HairStyle::Straight, 200, 8.0f, 3);
  RenderSettings s = small_settings(64, 64);
  s.max_node_bytes = 20 * 3;  // 3 nodes: some single rows hold more fragments
  const Camera cam = frame_bounds(ViewPreset::Front, {-10, -14, -10}, {10, 10, 10}, 1.0f);
  coif::log::ScopedCapture capture;
  const Image img = render(make_scene(&hair, nullptr), cam, s);
  EXPECT_EQ(img.stats.node_capacity, 3u);
  EXPECT_GT(img.stats.dropped_fragments, 0u);
  EXPECT_LT(img.stats.dropped_fragments, img.stats.fragments);
  EXPECT_EQ(capture.count(coif::log::Level::Warning), 1) << capture.text();
}

TEST_F(HairRendererTest, MarschnerShadingDiffersFromKajiyaKayAndStaysFinite) {
  const auto head = make_sphere({0, 0, 0}, 8.0f, 16, 24);
  const Strands hair = make_hair(HairStyle::Wavy, 800, 8.0f, 11);
  RenderSettings s = small_settings();
  const Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -14, -10}, {10, 10, 10}, 1.0f);
  const Image kk = render(make_scene(&hair, &head), cam, s);
  s.shading_model = ShadingModel::Marschner;
  const Image m = render(make_scene(&hair, &head), cam, s);
  for (float v : m.linear) ASSERT_TRUE(std::isfinite(v));
  double diff = 0.0;
  std::size_t hair_px = 0;
  for (std::size_t i = 0; i < std::size_t(m.width) * m.height; ++i) {
    if (m.orientation[i * 2 + 1] < 0.5f) continue;
    ++hair_px;
    for (int c = 0; c < 3; ++c) diff += std::abs(m.linear[i * 4 + c] - kk.linear[i * 4 + c]);
  }
  ASSERT_GT(hair_px, 500u);
  const double l_m = mean_hair_luminance(m), l_kk = mean_hair_luminance(kk);
  EXPECT_GT(diff / (3.0 * hair_px), 0.02 * l_kk) << "Marschner looks the same as Kajiya-Kay";
  // Same colour family: neither black nor blown out next to the cheap model.
  EXPECT_GT(l_m, 0.25 * l_kk);
  EXPECT_LT(l_m, 4.0 * l_kk);
  // The model is as shadowed as the other.
  s.shadow.enabled = false;
  EXPECT_LT(l_m, mean_hair_luminance(render(make_scene(&hair, &head), cam, s)));
  // Only the coverage of a pixel, not its shading, is in the AOV.
  EXPECT_TRUE(m.orientation == kk.orientation);
}

TEST_F(HairRendererTest, PerPointShadingIsCloseToPerFragmentShading) {
  const auto head = make_sphere({0, 0, 0}, 8.0f, 16, 24);
  const Strands hair = make_hair(HairStyle::Wavy, 800, 8.0f, 11);
  RenderSettings s = small_settings();
  const Camera cam = frame_bounds(ViewPreset::ThreeQuarter, {-10, -14, -10}, {10, 10, 10}, 1.0f);
  const Image exact = render(make_scene(&hair, &head), cam, s);
  s.per_point_shading = true;
  const Image fast = render(make_scene(&hair, &head), cam, s);
  double diff = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < exact.linear.size(); ++i) {
    diff += std::abs(fast.linear[i] - exact.linear[i]);
    sum += exact.linear[i];
  }
  EXPECT_GT(diff, 0.0) << "the flag changed nothing";
  EXPECT_LT(diff, 0.03 * sum) << "per-point shading is far from per-fragment shading";
  EXPECT_NEAR(mean_hair_luminance(fast), mean_hair_luminance(exact), 0.03 * mean_hair_luminance(exact));
}

TEST_F(HairRendererTest, APointStrideKeepsAStraightStrandsCoverage) {
  // 21 collinear points: every 3rd (and the tip) draw the same line with 7 segments, not 20.
  const Strands strand = line_strand(glm::normalize(glm::vec3(1, 0.3f, 0)), 0.1f);
  RenderSettings s = small_settings();
  s.shadow.enabled = false;
  const Image all = render(make_scene(&strand, nullptr), ortho_front(), s);
  s.point_stride = 3;
  const Image strided = render(make_scene(&strand, nullptr), ortho_front(), s);
  double c_all = 0.0, c_strided = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < 128u * 128u; ++i) {
    c_all += all.orientation[i * 2 + 1];
    c_strided += strided.orientation[i * 2 + 1];
    diff += std::abs(all.orientation[i * 2 + 1] - strided.orientation[i * 2 + 1]);
  }
  EXPECT_GT(c_all, 80.0);  // 16 cm at 6.4 px/cm, 1.3 px wide
  EXPECT_NEAR(c_strided, c_all, 0.02 * c_all);
  EXPECT_LT(diff, 0.05 * c_all);
}

TEST_F(HairRendererTest, AStrandSubsetDrawsOnlyThoseStrands) {
  Strands two = line_strand({1, 0, 0}, 0.2f, {0, 3, 0});
  const Strands lower = line_strand({1, 0, 0}, 0.2f, {0, -3, 0});
  two.add_strand(lower.positions, lower.radius);
  RenderSettings s = small_settings();
  s.shadow.enabled = false;
  const std::vector<std::uint32_t> only_lower{1};
  Scene scene = make_scene(&two, nullptr);
  scene.strand_subset = only_lower;
  const Image img = render(scene, ortho_front(), s);
  // Rows: y = +3 cm is row 64 - 3/20*128 ~ 45, y = -3 cm row ~ 83.
  auto row_coverage = [&](int y) {
    double c = 0.0;
    for (int x = 0; x < 128; ++x) c += img.orientation[(std::size_t(y) * 128 + x) * 2 + 1];
    return c;
  };
  EXPECT_LT(row_coverage(45), 0.01);
  EXPECT_GT(row_coverage(83), 20.0);

  const std::vector<std::uint32_t> out_of_range{2};
  scene.strand_subset = out_of_range;
  auto r = renderer_->render(scene, ortho_front(), s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("strand_subset"), std::string::npos) << r.error().message;
}

TEST_F(HairRendererTest, MoreNearestFragmentsChangeOnlyThickOverlaps) {
  // K=1 vs K=16 on a single thin strand: with at most a couple of fragments per pixel the
  // tail approximation is close to the exact blend.
  Strands strand = line_strand({1, 0.2f, 0}, 0.05f);
  RenderSettings s = small_settings();
  s.shadow.enabled = false;
  s.k_nearest = 16;
  const Image exact = render(make_scene(&strand, nullptr), ortho_front(), s);
  s.k_nearest = 1;
  const Image approx = render(make_scene(&strand, nullptr), ortho_front(), s);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < exact.linear.size(); ++i)
    max_diff = std::max<double>(max_diff, std::abs(exact.linear[i] - approx.linear[i]));
  EXPECT_LT(max_diff, 0.05);
}

TEST_F(HairRendererTest, BadInputIsRejectedWithTheFieldNamed) {
  RenderSettings s = small_settings();
  s.k_nearest = 0;
  auto r = renderer_->render({}, ortho_front(), s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("k_nearest"), std::string::npos);
  s = small_settings();
  s.strand_density = 0.5f;
  r = renderer_->render({}, ortho_front(), s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("strand_density"), std::string::npos);

  const std::vector<glm::vec3> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::uint32_t> bad{0, 1, 3};
  Scene scene;
  scene.head_positions = tri;
  scene.head_indices = bad;
  r = renderer_->render(scene, ortho_front(), small_settings());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("index 3"), std::string::npos) << r.error().message;

  Camera cam = ortho_front();
  cam.target = cam.eye;
  r = renderer_->render({}, cam, small_settings());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("eye and target"), std::string::npos);

  // An image larger than one colour buffer can hold (float RGBA in one storage buffer) is bad
  // input that says how large an image can be; the renderer renders the next frame as before.
  const auto limit = renderer_->context().properties.limits.maxStorageBufferRange;
  const auto side = static_cast<std::uint32_t>(std::sqrt(double(limit) / 16.0)) + 1;
  if (side <= renderer_->context().properties.limits.maxImageDimension2D) {
    r = renderer_->render({}, ortho_front(), small_settings(side, side));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
    EXPECT_NE(r.error().message.find("colour buffer"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("lower the width and height"), std::string::npos);
  }
  const Strands strand = line_strand({0, 1, 0}, 0.2f);
  Scene ok;
  ok.strands = &strand;
  EXPECT_TRUE(renderer_->render(ok, ortho_front(), small_settings()));
}

}  // namespace
}  // namespace coif::render

namespace coif::render {
namespace {

TEST(RenderToFiles, WritesThePngAndTheOrientationExr) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "coif-render-to-files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto head = make_sphere({0, 0, 0}, 8.0f, 12, 16);
  const Strands hair = make_hair(HairStyle::Straight, 100, 8.0f, 1);
  RenderSettings s = small_settings(64, 48);
  const Camera cam = frame_bounds(ViewPreset::Left, {-10, -14, -10}, {10, 10, 10}, 64.0f / 48.0f);
  auto log = std::make_shared<ValidationLog>();
  auto stats = render_to_files(make_scene(&hair, &head), cam, s, dir / "r.png", dir / "r.exr",
                               validated_lavapipe_options(log));
  ASSERT_TRUE(stats) << stats.error().message;
  EXPECT_GT(stats->fragments, 0u);
  EXPECT_TRUE(fs::exists(dir / "r.png"));
  EXPECT_TRUE(fs::exists(dir / "r.exr"));
  EXPECT_EQ(log->count(), 0) << describe(*log);
  // A folder that does not exist is reported, naming the path.
  auto bad = render_to_files(make_scene(&hair, &head), cam, s, dir / "nope" / "r.png", {},
                             validated_lavapipe_options(log));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("nope"), std::string::npos);
}

}  // namespace
}  // namespace coif::render
