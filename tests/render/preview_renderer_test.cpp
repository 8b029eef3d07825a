// Properties of the preview pass (render/preview_renderer.h) on lavapipe with the validation
// layer (and synchronization validation) on: known scenes drawn through an orthographic camera,
// whose footprint the test computes itself. Hair is pure red and the head pure green with no
// specular lobes and a black background, so every pixel says what it shows.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "coif/render/image_io.h"
#include "coif/render/preview_renderer.h"
#include "hair_test_scenes.h"
#include "vulkan_test_env.h"

namespace coif::render {
namespace {

using testing::describe;
using testing::validated_lavapipe_options;

constexpr std::uint32_t kW = 160, kH = 120;
constexpr float kHalfHeight = 12.0f;  // cm: the image spans 32 x 24 cm

Camera front_camera() {
  Camera c;
  c.projection = Projection::Orthographic;
  c.eye = {0.0f, 0.0f, 60.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  c.ortho_half_height = kHalfHeight;
  return c;
}

// Pixel coordinates (centres at +0.5, rows down) of a point seen by front_camera().
glm::vec2 to_pixel(glm::vec3 p) {
  const float half_w = kHalfHeight * float(kW) / float(kH);
  return {(p.x / half_w * 0.5f + 0.5f) * float(kW), (-p.y / kHalfHeight * 0.5f + 0.5f) * float(kH)};
}

RenderSettings test_settings() {
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  s.background = {0.0f, 0.0f, 0.0f, 1.0f};
  s.hair.base_color = {0.8f, 0.0f, 0.0f};
  s.hair.primary_specular = glm::vec3(0.0f);
  s.hair.secondary_specular = glm::vec3(0.0f);
  s.hair.color_variation = 0.0f;
  s.skin_color = {0.0f, 0.6f, 0.0f};
  s.ambient = {0.05f, 0.05f, 0.05f};
  return s;
}

enum class Px { Empty, Hair, Head, Other };
Px classify(const Image& img, int x, int y) {
  const std::uint8_t* p = &img.rgba[(std::size_t(y) * img.width + std::size_t(x)) * 4];
  if (p[0] == 0 && p[1] == 0 && p[2] == 0) return Px::Empty;
  if (p[0] > 0 && p[1] == 0 && p[2] == 0) return Px::Hair;
  if (p[0] == 0 && p[1] > 0 && p[2] == 0) return Px::Head;
  return Px::Other;
}

Strands polyline_strands(const std::vector<std::vector<glm::vec3>>& lines) {
  Strands s;
  for (const auto& l : lines) s.add_strand(l, std::vector<float>(l.size(), 0.02f));
  return s;
}

float distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float t = std::clamp(glm::dot(p - a, d) / std::max(glm::dot(d, d), 1e-12f), 0.0f, 1.0f);
  return glm::length(p - (a + t * d));
}

class PreviewRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_ = std::make_shared<ValidationLog>();
    auto ctx = create_vulkan_context(validated_lavapipe_options(log_));
    ASSERT_TRUE(ctx) << ctx.error().message;
    ctx_ = new VulkanContext(std::move(*ctx));
    auto r = PreviewRenderer::create(*ctx_);
    ASSERT_TRUE(r) << r.error().message;
    preview_ = new PreviewRenderer(std::move(*r));
  }
  static void TearDownTestSuite() {
    delete preview_;
    delete ctx_;
    preview_ = nullptr;
    ctx_ = nullptr;
    EXPECT_EQ(log_->count(), 0) << describe(*log_);
  }
  void TearDown() override { EXPECT_EQ(log_->count(), 0) << describe(*log_); }

  static Image render(const Scene& scene, const Camera& camera, const RenderSettings& s,
                      const PreviewSettings& ps = {}) {
    auto set = preview_->set_scene(scene, ps);
    EXPECT_TRUE(set) << set.error().message;
    auto img = preview_->render(camera, s, ps);
    EXPECT_TRUE(img) << img.error().message;
    if (!img) return {};
    if (const char* dump = std::getenv("COIF_RENDER_TEST_DUMP")) {
      const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
      (void)write_png(*img, std::filesystem::path(dump) /
                                (std::string("preview-") + info->name() + "-" +
                                 std::to_string(dump_serial_++) + ".png"));
    }
    return std::move(*img);
  }

  static inline std::shared_ptr<ValidationLog> log_;
  static inline VulkanContext* ctx_ = nullptr;
  static inline PreviewRenderer* preview_ = nullptr;
  static inline int dump_serial_ = 0;
};

// Three polylines (one horizontal, one vertical, one bent diagonal): every point along them is
// drawn (the exact pixel for the axis-aligned ones, within one pixel across for the diagonal,
// since a 1-pixel line steps along its major axis), and no hair pixel is farther than a pixel
// and a half from the projected segments.
TEST_F(PreviewRendererTest, StrandsCoverTheirFootprintAndNothingElse) {
  const std::vector<std::vector<glm::vec3>> lines = {
      {{-10.0f, 5.03f, 0.0f}, {-2.0f, 5.03f, 0.0f}, {6.0f, 5.03f, 0.0f}},
      {{8.03f, 8.0f, 1.0f}, {8.03f, -2.0f, 1.0f}, {8.03f, -9.0f, 1.0f}},
      {{-12.0f, -9.0f, -2.0f}, {-6.0f, -2.0f, -1.0f}, {1.0f, -6.5f, 0.0f}, {4.0f, -1.0f, 2.0f}},
  };
  const Strands strands = polyline_strands(lines);
  Scene scene;
  scene.strands = &strands;
  const Image img = render(scene, front_camera(), test_settings());
  ASSERT_EQ(img.rgba.size(), std::size_t(kW) * kH * 4);

  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t s = 0; s + 1 < lines[l].size(); ++s)
      for (int k = 0; k <= 100; ++k) {
        const glm::vec2 p = to_pixel(glm::mix(lines[l][s], lines[l][s + 1], float(k) / 100.0f));
        const int x = std::clamp(int(std::floor(p.x)), 0, int(kW) - 1);
        const int y = std::clamp(int(std::floor(p.y)), 0, int(kH) - 1);
        if (l < 2) {
          EXPECT_EQ(classify(img, x, y), Px::Hair) << "line " << l << " at pixel " << x << "," << y;
        } else {
          bool near = false;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              near |= classify(img, std::clamp(x + dx, 0, int(kW) - 1),
                               std::clamp(y + dy, 0, int(kH) - 1)) == Px::Hair;
          EXPECT_TRUE(near) << "no hair within a pixel of " << x << "," << y;
        }
      }
  int hair = 0;
  for (int y = 0; y < int(kH); ++y)
    for (int x = 0; x < int(kW); ++x) {
      const Px c = classify(img, x, y);
      ASSERT_NE(c, Px::Other) << "pixel " << x << "," << y << " is neither hair nor background";
      if (c != Px::Hair) continue;
      ++hair;
      float best = 1e9f;
      const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
      for (const auto& l : lines)
        for (std::size_t s = 0; s + 1 < l.size(); ++s)
          best = std::min(best, distance_to_segment(centre, to_pixel(l[s]), to_pixel(l[s + 1])));
      EXPECT_LE(best, 1.5f) << "hair pixel " << x << "," << y << " is " << best << " px off the strands";
    }
  // A 1-pixel line: about one pixel per pixel of length, not a wide band.
  EXPECT_GT(hair, 150);
  EXPECT_LT(hair, 400);
  EXPECT_EQ(preview_->stats().point_stride, 1u);
}

// A sphere head between two strands: the one behind is hidden where the sphere covers it (and
// seen without the head), the one in front is drawn over it; the sphere's disc is skin.
TEST_F(PreviewRendererTest, TheHeadOccludesHairBehindIt) {
  const testing::SphereMesh head = testing::make_sphere({0.0f, 0.0f, 0.0f}, 6.0f);
  const Strands strands = polyline_strands({
      {{-11.0f, 1.0f, -8.0f}, {11.0f, 1.0f, -8.0f}},  // behind the head
      {{-11.0f, -2.0f, 8.0f}, {11.0f, -2.0f, 8.0f}},  // in front of it
  });
  const Scene with_head = testing::make_scene(&strands, &head);
  const Image img = render(with_head, front_camera(), test_settings());
  const glm::vec2 centre = to_pixel({0, 0, 0});
  const float disc_px = 6.0f / (2.0f * kHalfHeight) * float(kH);
  auto row_of = [](float y_cm) { return int(std::floor(to_pixel({0.0f, y_cm, 0.0f}).y)); };
  const int behind_row = row_of(1.0f), front_row = row_of(-2.0f);
  int hidden = 0, shown_outside = 0;
  for (int x = 0; x < int(kW); ++x) {
    const float dx = float(x) + 0.5f - centre.x;
    const bool inside = std::abs(dx) < disc_px - 2.0f, outside = std::abs(dx) > disc_px + 2.0f;
    const glm::vec2 a = to_pixel({-11, 0, 0}), b = to_pixel({11, 0, 0});
    if (float(x) < a.x + 1 || float(x) > b.x - 1) continue;
    if (inside) {
      EXPECT_EQ(classify(img, x, behind_row), Px::Head) << "hair behind the head shows at x " << x;
      EXPECT_EQ(classify(img, x, front_row), Px::Hair) << "hair in front of the head is hidden at x " << x;
      ++hidden;
    }
    if (outside) {
      EXPECT_EQ(classify(img, x, behind_row), Px::Hair) << "x " << x;
      ++shown_outside;
    }
  }
  EXPECT_GT(hidden, 20);
  EXPECT_GT(shown_outside, 20);
  // The disc is skin (away from the strands' rows).
  for (int y = 0; y < int(kH); ++y)
    for (int x = 0; x < int(kW); ++x) {
      const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
      if (std::abs(y - behind_row) <= 1 || std::abs(y - front_row) <= 1) continue;
      const float r = glm::length(c - centre);
      if (r < disc_px - 1.5f) {
        EXPECT_EQ(classify(img, x, y), Px::Head) << x << "," << y;
      } else if (r > disc_px + 1.5f) {
        EXPECT_EQ(classify(img, x, y), Px::Empty) << x << "," << y;
      }
    }
  // Without the head the strand behind shows across the middle.
  Scene no_head;
  no_head.strands = &strands;
  const Image bare = render(no_head, front_camera(), test_settings());
  EXPECT_EQ(classify(bare, int(centre.x), behind_row), Px::Hair);
}

// The same scene gives the same bytes: after re-rendering, after uploading it again, and for a
// dense groom whose strands overlap in most pixels (ties broken by id, not by thread timing).
TEST_F(PreviewRendererTest, ImagesAreDeterministic) {
  const testing::SphereMesh head = testing::make_sphere({0.0f, 0.0f, 0.0f}, 9.0f);
  const Strands hair = testing::make_hair(testing::HairStyle::Wavy, 3000, 9.0f, 7);
  const Scene scene = testing::make_scene(&hair, &head);
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& p : hair.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  RenderSettings s;  // the default look: specular lobes, variation, shadows
  s.width = 320, s.height = 240;
  const Camera cam = frame_bounds(ViewPreset::ThreeQuarter, lo, hi, 320.0f / 240.0f);
  const Image a = render(scene, cam, s);
  auto again = preview_->render(cam, s);
  ASSERT_TRUE(again) << again.error().message;
  const Image c = render(scene, cam, s);
  ASSERT_FALSE(a.rgba.empty());
  EXPECT_TRUE(a.rgba == again->rgba);
  EXPECT_TRUE(a.rgba == c.rgba);
  // And it is mostly hair where the groom is: a picture, not a few stray pixels.
  std::size_t lit = 0;
  const std::uint8_t bg = a.rgba[0];
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) lit += a.rgba[i] != bg;
  EXPECT_GT(lit, a.rgba.size() / 4 / 5);
}

// The key light's visibility is kept between frames (it does not depend on the camera) and
// recomputed when the light moves: a frame after a light move equals a frame of a fresh upload
// with that light, and differs from the frame before the move.
TEST_F(PreviewRendererTest, MovingTheLightRecomputesTheShadows) {
  const testing::SphereMesh head = testing::make_sphere({0.0f, 0.0f, 0.0f}, 9.0f);
  const Strands hair = testing::make_hair(testing::HairStyle::Straight, 1500, 9.0f, 3);
  const Scene scene = testing::make_scene(&hair, &head);
  RenderSettings s;
  s.width = 200, s.height = 150;
  Camera cam = frame_bounds(ViewPreset::Front, glm::vec3(-16, -30, -16), glm::vec3(16, 14, 16), 200.0f / 150.0f);
  const Image before = render(scene, cam, s);
  s.key.position = {-40.0f, 30.0f, -30.0f};
  auto moved = preview_->render(cam, s);
  ASSERT_TRUE(moved) << moved.error().message;
  EXPECT_TRUE(preview_->stats().shadows_recomputed);
  const Image fresh = render(scene, cam, s);
  EXPECT_TRUE(moved->rgba == fresh.rgba);
  EXPECT_FALSE(moved->rgba == before.rgba);
  // A camera move alone reuses them and changes the image.
  cam.eye.x += 5.0f;
  auto turned = preview_->render(cam, s);
  ASSERT_TRUE(turned);
  EXPECT_FALSE(preview_->stats().shadows_recomputed);
  EXPECT_FALSE(turned->rgba == fresh.rgba);
}

// A sheet of strands between the key light and a second sheet darkens it; alone, the second
// sheet is lit as brightly as the first.
TEST_F(PreviewRendererTest, HairInFrontOfTheLightShadowsHairBehindIt) {
  auto sheet = [](float z, float y0) {
    std::vector<std::vector<glm::vec3>> lines;
    // Closer than a shadow texel (about 0.04 cm here), so the sheet has no gaps for the light.
    for (int i = 0; i < 120; ++i) {
      const float x = -2.0f + 0.03f * float(i);
      lines.push_back({{x, y0, z}, {x, y0 - 4.0f, z}, {x, y0 - 8.0f, z}});
    }
    return lines;
  };
  RenderSettings s = test_settings();
  s.key.position = {0.0f, 0.0f, 80.0f};  // straight down the view axis: the sheets overlap for it
  s.fill.intensity = 0.0f;
  auto back = sheet(-1.0f, 4.0f), front = sheet(1.0f, 4.0f);
  // Seen from the front the front sheet would hide the back one: look from behind.
  Camera from_behind = front_camera();
  from_behind.eye = {0.0f, 0.0f, -60.0f};
  auto both_lines = back;
  both_lines.insert(both_lines.end(), front.begin(), front.end());
  const Strands alone = polyline_strands(back), both = polyline_strands(both_lines);
  Scene a, b;
  a.strands = &alone;
  b.strands = &both;
  const Image lit = render(a, from_behind, s), shadowed = render(b, from_behind, s);
  // From behind the back sheet (z = -1) is the nearer one; compare its pixels.
  double sum_lit = 0, sum_shadowed = 0;
  int n = 0;
  for (int y = 0; y < int(kH); ++y)
    for (int x = 0; x < int(kW); ++x) {
      const std::size_t i = (std::size_t(y) * kW + x) * 4;
      if (classify(lit, x, y) != Px::Hair || classify(shadowed, x, y) != Px::Hair) continue;
      sum_lit += lit.rgba[i];
      sum_shadowed += shadowed.rgba[i];
      ++n;
    }
  ASSERT_GT(n, 500);
  EXPECT_LT(sum_shadowed / n, 0.6 * sum_lit / n) << "lit " << sum_lit / n << ", shadowed " << sum_shadowed / n;
  // With shadows off both are as bright.
  s.shadow.enabled = false;
  const Image off = render(b, from_behind, s);
  double sum_off = 0;
  for (int y = 0; y < int(kH); ++y)
    for (int x = 0; x < int(kW); ++x)
      if (classify(lit, x, y) == Px::Hair && classify(off, x, y) == Px::Hair)
        sum_off += off.rgba[(std::size_t(y) * kW + x) * 4];
  EXPECT_NEAR(sum_off / n, sum_lit / n, 0.05 * sum_lit / n);
}

// Too many points for the id budget: strands are drawn through every k-th point and their
// tips, and still cover their footprint.
TEST_F(PreviewRendererTest, AStrideKeepsLargeGroomsWithinTheIdBudget) {
  std::vector<std::vector<glm::vec3>> lines;
  for (int i = 0; i < 40; ++i) {
    std::vector<glm::vec3> l;
    for (int k = 0; k <= 60; ++k) l.push_back({-10.0f + 20.0f * float(k) / 60.0f, -9.0f + 0.45f * float(i), 0.0f});
    lines.push_back(l);
  }
  const Strands strands = polyline_strands(lines);  // 2440 points
  Scene scene;
  scene.strands = &strands;
  PreviewSettings ps;
  ps.max_ids = 1024;
  const Image img = render(scene, front_camera(), test_settings(), ps);
  EXPECT_GE(preview_->stats().point_stride, 3u);
  EXPECT_LT(preview_->stats().points, 1024u);
  EXPECT_GE(preview_->stats().depth_bits, 22u);
  const int row = int(std::floor(to_pixel({0.0f, -9.0f + 0.45f * 20.0f, 0.0f}).y));
  for (float x_cm = -9.5f; x_cm <= 9.5f; x_cm += 0.25f)
    EXPECT_EQ(classify(img, int(std::floor(to_pixel({x_cm, 0, 0}).x)), row), Px::Hair) << x_cm;
}

TEST_F(PreviewRendererTest, BadInputNamesTheField) {
  const Strands strands = polyline_strands({{{0, 0, 0}, {1, 1, 1}}});
  Scene scene;
  scene.strands = &strands;
  const std::uint32_t bad_subset[] = {3};
  scene.strand_subset = bad_subset;
  auto set = preview_->set_scene(scene);
  ASSERT_FALSE(set);
  EXPECT_NE(set.error().message.find("strand_subset"), std::string::npos) << set.error().message;
  scene.strand_subset = {};
  ASSERT_TRUE(preview_->set_scene(scene));
  RenderSettings s = test_settings();
  s.width = 0;
  auto img = preview_->render(front_camera(), s);
  ASSERT_FALSE(img);
  EXPECT_NE(img.error().message.find("settings.width"), std::string::npos) << img.error().message;
  PreviewSettings ps;
  ps.shadow_map_size = 4;
  img = preview_->render(front_camera(), test_settings(), ps);
  ASSERT_FALSE(img);
  EXPECT_NE(img.error().message.find("shadow_map_size"), std::string::npos);
  // A failed call leaves the renderer usable.
  EXPECT_TRUE(preview_->render(front_camera(), test_settings()));
}

}  // namespace
}  // namespace coif::render
