#include "coif/imaging/orientation_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "coif/imaging/synthetic_hair.h"

namespace coif::imaging {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Parallel stripes running along `angle` (from +x toward +y rows), period in pixels.
Image stripes(int w, int h, float angle, float period) {
  Image image = make_image(w, h, 1);
  const float nx = -std::sin(angle), ny = std::cos(angle);  // across the stripes
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float q = nx * (x + 0.5f) + ny * (y + 0.5f);
      image.at(x, y) = 0.5f + 0.4f * std::cos(2 * kPi * q / period);
    }
  }
  return image;
}

TEST(OrientationFieldTest, StrandsGoingDownRightAt30DegreesGivePiOver6) {
  // Stripes along (cos 30, sin 30): rightwards and DOWN the rows of the image.
  Image image = stripes(96, 96, kPi / 6, 6.0f);
  // Sanity of the test image itself: moving along (cos, sin) keeps the value.
  EXPECT_NEAR(image.at(20, 20), image.at(20 + 26, 20 + 15), 0.05);
  auto field = compute_orientation_field(image);
  ASSERT_TRUE(field) << field.error().message;
  const std::size_t c = field->index(48, 48);
  EXPECT_NEAR(field->angle[c], 0.5236, 0.005);
  EXPECT_GT(field->confidence[c], 0.95);
  const glm::vec2 d = sample_direction(*field, {48.5f, 48.5f});
  EXPECT_NEAR(std::fabs(d.x), std::cos(kPi / 6), 1e-3);
  EXPECT_NEAR(d.y / d.x, std::tan(kPi / 6), 1e-2);  // same sign: down-right or up-left
}

TEST(OrientationFieldTest, RecoversEveryAngleOfStraightStripes) {
  for (int deg = 0; deg < 180; deg += 15) {
    const float angle = deg * kPi / 180;
    auto field = compute_orientation_field(stripes(64, 64, angle, 5.0f));
    ASSERT_TRUE(field);
    float worst = 0;
    for (int y = 12; y < 52; ++y) {
      for (int x = 12; x < 52; ++x) {
        const std::size_t i = field->index(x, y);
        worst = std::max(worst, angle_difference(field->angle[i], angle));
        ASSERT_GE(field->angle[i], 0.0f);
        ASSERT_LT(field->angle[i], kPi);
      }
    }
    EXPECT_LT(worst * 180 / kPi, 0.5) << deg << " degrees";
  }
}

TEST(OrientationFieldTest, ScharrFilterAgreesOnStripes) {
  OrientationParams params;
  params.gradient_filter = GradientFilter::Scharr;
  auto field = compute_orientation_field(stripes(64, 64, 2.0f, 6.0f), params);
  ASSERT_TRUE(field);
  EXPECT_LT(angle_difference(field->angle[field->index(32, 32)], 2.0f), 0.01);
}

TEST(OrientationFieldTest, ConfidenceIsZeroOnFlatAndLowOnNoise) {
  Image flat = make_image(32, 32, 1);
  for (float& v : flat.pixels) v = 0.4f;
  auto f = compute_orientation_field(flat);
  ASSERT_TRUE(f);
  for (float c : f->confidence) ASSERT_EQ(c, 0.0f);

  Image noise = make_image(128, 128, 1);
  std::uint32_t s = 12345;
  for (float& v : noise.pixels) {
    s = s * 1664525u + 1013904223u;
    v = static_cast<float>(s >> 8) / 16777216.0f;
  }
  auto n = compute_orientation_field(noise);
  auto p = compute_orientation_field(stripes(128, 128, 1.0f, 6.0f));
  ASSERT_TRUE(n && p);
  double mean_noise = 0, mean_stripes = 0;
  for (std::size_t i = 0; i < n->confidence.size(); ++i) {
    ASSERT_GE(n->confidence[i], 0.0f);
    ASSERT_LE(n->confidence[i], 1.0f);
    mean_noise += n->confidence[i];
    mean_stripes += p->confidence[i];
  }
  mean_noise /= n->confidence.size();
  mean_stripes /= p->confidence.size();
  EXPECT_LT(mean_noise, 0.5);
  EXPECT_GT(mean_stripes, 0.9);
}

TEST(OrientationFieldTest, TransposingTheImageReflectsTheAngle) {
  // Swapping x and y maps the direction (cos t, sin t) to (sin t, cos t): t -> pi/2 - t.
  SyntheticHairParams sp;
  sp.width = 96;
  sp.height = 80;
  sp.flow = HairFlow::Wavy;
  sp.jpeg_quality = 0;
  auto hair = generate_synthetic_hair(sp);
  ASSERT_TRUE(hair) << hair.error().message;
  const Image gray = luminance(hair->image);
  Image t = make_image(gray.height, gray.width, 1);
  for (int y = 0; y < gray.height; ++y)
    for (int x = 0; x < gray.width; ++x) t.at(y, x) = gray.at(x, y);
  OrientationParams params;
  params.window_x = 9;
  params.window_y = 5;
  OrientationParams swapped = params;
  std::swap(swapped.window_x, swapped.window_y);
  auto a = compute_orientation_field(gray, params);
  auto b = compute_orientation_field(t, swapped);
  ASSERT_TRUE(a && b);
  for (int y = 0; y < gray.height; ++y) {
    for (int x = 0; x < gray.width; ++x) {
      const std::size_t i = a->index(x, y), j = b->index(y, x);
      ASSERT_NEAR(a->confidence[i], b->confidence[j], 1e-4);
      if (a->confidence[i] > 0.2f) {
        ASSERT_LT(angle_difference(b->angle[j], kPi / 2 - a->angle[i]), 1e-3) << x << "," << y;
      }
    }
  }
}

TEST(OrientationFieldTest, FlippingTheRowsNegatesTheAngle) {
  // Mirroring y maps (cos t, sin t) to (cos t, -sin t): t -> pi - t. The image is tall enough to
  // be processed in several strips of rows, whose boundaries fall on different content in the
  // two images, so a strip that lacked context rows would show here.
  SyntheticHairParams sp;
  sp.width = 70;
  sp.height = 300;
  sp.flow = HairFlow::Curly;
  sp.jpeg_quality = 0;
  auto hair = generate_synthetic_hair(sp);
  ASSERT_TRUE(hair);
  const Image gray = luminance(hair->image);
  Image flipped = make_image(gray.width, gray.height, 1);
  for (int y = 0; y < gray.height; ++y)
    for (int x = 0; x < gray.width; ++x) flipped.at(x, gray.height - 1 - y) = gray.at(x, y);
  OrientationParams params;
  params.scales = {1.0f, 2.5f};
  auto a = compute_orientation_field(gray, params);
  auto b = compute_orientation_field(flipped, params);
  ASSERT_TRUE(a && b);
  for (int y = 0; y < gray.height; ++y) {
    for (int x = 0; x < gray.width; ++x) {
      const std::size_t i = a->index(x, y), j = b->index(x, gray.height - 1 - y);
      ASSERT_NEAR(a->confidence[i], b->confidence[j], 1e-3) << x << "," << y;
      if (a->confidence[i] > 0.2f) {
        ASSERT_LT(angle_difference(b->angle[j], kPi - a->angle[i]), 1e-3) << x << "," << y;
      }
    }
  }
}

TEST(OrientationFieldTest, MultiScaleKeepsTheMostConfidentScale) {
  SyntheticHairParams sp;
  sp.width = 128;
  sp.height = 128;
  sp.flow = HairFlow::Curly;
  sp.jpeg_quality = 0;
  auto hair = generate_synthetic_hair(sp);
  ASSERT_TRUE(hair);
  OrientationParams p1, p2, multi;
  p2.scales = {2.0f};
  multi.scales = {1.0f, 2.0f};
  auto f1 = compute_orientation_field(hair->image, p1);
  auto f2 = compute_orientation_field(hair->image, p2);
  auto fm = compute_orientation_field(hair->image, multi);
  ASSERT_TRUE(f1 && f2 && fm);
  int from_second = 0;
  for (std::size_t i = 0; i < fm->confidence.size(); ++i) {
    ASSERT_FLOAT_EQ(fm->confidence[i], std::max(f1->confidence[i], f2->confidence[i]));
    const bool second = f2->confidence[i] > f1->confidence[i];
    ASSERT_FLOAT_EQ(fm->angle[i], second ? f2->angle[i] : f1->angle[i]);
    from_second += second;
  }
  // Both scales win somewhere, or the test would not exercise the choice.
  EXPECT_GT(from_second, 0);
  EXPECT_LT(from_second, static_cast<int>(fm->confidence.size()));
}

TEST(OrientationFieldTest, ValidateNamesTheBadField) {
  OrientationParams p;
  p.window_x = 6;
  auto s = validate(p);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("window 6 x 7"), std::string::npos) << s.error().message;
  p = {};
  p.gradient_sigma = 0;
  EXPECT_FALSE(validate(p));
  p.gradient_filter = GradientFilter::Scharr;
  EXPECT_TRUE(validate(p));
  p = {};
  p.scales = {};
  EXPECT_FALSE(validate(p));
  p.scales = {1.0f, -2.0f};
  EXPECT_FALSE(validate(p));
  EXPECT_FALSE(compute_orientation_field(Image{}));
}

TEST(OrientationFieldTest, SamplingInterpolatesOrientationsModuloPi) {
  OrientationField f;
  f.width = 2;
  f.height = 1;
  f.angle = {0.1f, kPi - 0.1f};  // 0.2 rad apart as orientations, not pi - 0.2
  f.confidence = {1.0f, 1.0f};
  auto centre0 = sample(f, {0.5f, 0.5f});
  EXPECT_NEAR(centre0.angle, 0.1f, 1e-5);
  EXPECT_NEAR(centre0.confidence, 1.0f, 1e-5);
  auto mid = sample(f, {1.0f, 0.5f});
  EXPECT_LT(angle_difference(mid.angle, 0.0f), 1e-4);  // halfway is horizontal, not vertical
  EXPECT_NEAR(mid.confidence, std::cos(0.2f), 1e-4);   // slight disagreement lowers it
  // Opposite orientations cancel.
  f.angle = {0.0f, kPi / 2};
  EXPECT_NEAR(sample(f, {1.0f, 0.5f}).confidence, 0.0f, 1e-5);
  // Clamped outside.
  f.angle = {0.3f, 0.3f};
  EXPECT_NEAR(sample(f, {-10.0f, 50.0f}).angle, 0.3f, 1e-5);
}

TEST(OrientationFieldTest, DirectionHelpers) {
  const glm::vec2 d = direction(kPi / 6);
  EXPECT_NEAR(d.x, std::sqrt(3.0f) / 2, 1e-6);
  EXPECT_NEAR(d.y, 0.5f, 1e-6);
  EXPECT_EQ(align_with(d, {-1.0f, 0.0f}), -d);
  EXPECT_EQ(align_with(d, {1.0f, 0.0f}), d);
  EXPECT_EQ(align_with(d, {0.0f, 0.0f}), d);
  EXPECT_NEAR(wrap_angle(-0.1f), kPi - 0.1f, 1e-6);
  EXPECT_NEAR(wrap_angle(3 * kPi + 0.2f), 0.2f, 1e-5);
  EXPECT_NEAR(angle_difference(0.05f, kPi - 0.05f), 0.1f, 1e-5);
}

// A photo up to the analysis size is analysed as it is; a larger one at the analysis size, its
// field resampled to the photo's pixels: a sharper photo of the same hair gives the same field.
TEST(OrientationFieldTest, LargePhotosAreAnalysedAtTheAnalysisSize) {
  SyntheticHairParams hp;
  hp.width = hp.height = kAnalysisSize;
  hp.flow = HairFlow::Wavy;
  auto hair = generate_synthetic_hair(hp);
  ASSERT_TRUE(hair) << hair.error().message;
  OrientationParams params;
  params.scales = {1.0f, 2.0f};
  auto direct = compute_orientation_field(hair->image, params);
  auto photo = compute_photo_orientation_field(hair->image, params);
  ASSERT_TRUE(direct && photo);
  EXPECT_EQ(photo->angle, direct->angle) << "at the analysis size nothing changes";
  EXPECT_EQ(analysis_scale(kAnalysisSize, 10), 1.0);
  EXPECT_EQ(analysis_scale(10, 3 * kAnalysisSize), 3.0);

  const Image sharp = resize_image(hair->image, 2 * kAnalysisSize, 2 * kAnalysisSize);
  ASSERT_EQ(sharp.width, 2 * kAnalysisSize);
  auto large = compute_photo_orientation_field(sharp, params);
  ASSERT_TRUE(large) << large.error().message;
  ASSERT_EQ(large->width, sharp.width);
  ASSERT_EQ(large->height, sharp.height);
  // Mean angle difference from the base photo's field over its confident pixels, sampling `f`
  // at the same places of the sharp photo.
  int n = 0;
  auto mean_difference = [&](const OrientationField& f) {
    double sum = 0;
    n = 0;
    for (int y = 8; y < kAnalysisSize - 8; y += 7)
      for (int x = 8; x < kAnalysisSize - 8; x += 7) {
        if (direct->confidence[direct->index(x, y)] < 0.5f) continue;
        const OrientationSample s = sample(f, {2.0f * (x + 0.5f), 2.0f * (y + 0.5f)});
        sum += angle_difference(s.angle, direct->angle[direct->index(x, y)]);
        ++n;
      }
    return sum / std::max(n, 1);
  };
  const double diff = mean_difference(*large);
  ASSERT_GT(n, 1000);
  EXPECT_LT(diff, 0.02) << "mean difference " << diff << " rad over " << n << " pixels";
  // Without the analysis size the 7 px window would see a quarter of the hair it sees here.
  auto unscaled = compute_orientation_field(sharp, params);
  ASSERT_TRUE(unscaled);
  EXPECT_LT(diff, mean_difference(*unscaled));
}

TEST(OrientationFieldTest, ResamplingKeepsAUniformFieldAndTheSize) {
  OrientationField f;
  f.width = 4;
  f.height = 3;
  f.angle.assign(12, 0.4f);
  f.confidence.assign(12, 0.8f);
  const OrientationField r = resample_orientation_field(f, 9, 7);
  ASSERT_EQ(r.width, 9);
  ASSERT_EQ(r.height, 7);
  for (std::size_t i = 0; i < r.angle.size(); ++i) {
    EXPECT_NEAR(r.angle[i], 0.4f, 1e-5f);
    EXPECT_NEAR(r.confidence[i], 0.8f, 1e-5f);
  }
  EXPECT_TRUE(resample_orientation_field(OrientationField{}, 5, 5).empty());
}

}  // namespace
}  // namespace coif::imaging
