#include "coif/imaging/synthetic_hair.h"

#include <cstdio>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

namespace coif::imaging {
namespace {

// (flow, harsh): harsh images have 3x the noise, stronger blur and JPEG quality 60.
class SyntheticHairAccuracy : public ::testing::TestWithParam<std::tuple<HairFlow, bool>> {};

// The paper's claim (section 3): the windowed structure tensor follows hair strands closely,
// while a plain Sobel operator "leads to large errors" on high-frequency strands. Every image
// is blurred, noisy and JPEG-compressed.
TEST_P(SyntheticHairAccuracy, StructureTensorWithin3DegreesAndSobelAtLeastTwiceWorse) {
  SyntheticHairParams sp;
  sp.flow = std::get<0>(GetParam());
  sp.seed = 7;
  const bool harsh = std::get<1>(GetParam());
  if (harsh) {
    sp.noise_sigma = 0.06f;
    sp.blur_sigma = 1.0f;
    sp.jpeg_quality = 60;
  }
  auto hair = generate_synthetic_hair(sp);
  ASSERT_TRUE(hair) << hair.error().message;

  const OrientationParams params;  // the defaults users get
  auto field = compute_orientation_field(hair->image, params);
  ASSERT_TRUE(field) << field.error().message;
  const OrientationField sobel = compute_sobel_orientation(hair->image);
  const int border = params.window_x;  // where windows reach past the image edge
  const AngularError tensor = angular_error(*field, hair->true_angle, hair->strand_mask, border);
  const AngularError plain = angular_error(sobel, hair->true_angle, hair->strand_mask, border);
  std::printf("%s%s: structure tensor mean %.2f median %.2f p90 %.2f deg; Sobel mean %.2f deg "
              "(%zu strand pixels)\n",
              std::string(to_string(sp.flow)).c_str(), harsh ? " (harsh)" : "", tensor.mean_deg, tensor.median_deg,
              tensor.p90_deg, plain.mean_deg, tensor.pixels);
  ASSERT_GT(tensor.pixels, 20000u);
  EXPECT_LE(tensor.mean_deg, 3.0);
  EXPECT_GE(plain.mean_deg, 2.0 * tensor.mean_deg);
}

INSTANTIATE_TEST_SUITE_P(
    Flows, SyntheticHairAccuracy,
    ::testing::Combine(::testing::Values(HairFlow::Straight, HairFlow::Wavy, HairFlow::Curly),
                       ::testing::Bool()),
    [](const auto& param_info) {
      return std::string(to_string(std::get<0>(param_info.param))) +
             (std::get<1>(param_info.param) ? "Harsh" : "Clean");
    });

TEST(SyntheticHairTest, DeterministicForASeed) {
  SyntheticHairParams sp;
  sp.width = 96;
  sp.height = 64;
  sp.flow = HairFlow::Wavy;
  auto a = generate_synthetic_hair(sp);
  auto b = generate_synthetic_hair(sp);
  sp.seed = 2;
  auto c = generate_synthetic_hair(sp);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->image.pixels, b->image.pixels);
  EXPECT_EQ(a->strand_mask, b->strand_mask);
  EXPECT_NE(a->image.pixels, c->image.pixels);
  EXPECT_EQ(a->true_angle, c->true_angle);  // the flow does not depend on the seed
}

TEST(SyntheticHairTest, TruthFollowsTheStrands) {
  // Straight flow at a known angle: the truth is that angle everywhere, and strand pixels are
  // brighter than the rest on average (before noise and JPEG).
  SyntheticHairParams sp;
  sp.width = 64;
  sp.height = 64;
  sp.angle = 0.4f;
  sp.noise_sigma = 0;
  sp.blur_sigma = 0;
  sp.jpeg_quality = 0;
  auto hair = generate_synthetic_hair(sp);
  ASSERT_TRUE(hair);
  double on = 0, off = 0;
  int n_on = 0, n_off = 0;
  for (std::size_t i = 0; i < hair->true_angle.size(); ++i) {
    ASSERT_NEAR(hair->true_angle[i], 0.4f, 1e-4);
    const float g = hair->image.pixels[3 * i];
    if (hair->strand_mask[i]) on += g, ++n_on; else off += g, ++n_off;
  }
  ASSERT_GT(n_on, 0);
  ASSERT_GT(n_off, 0);
  EXPECT_GT(on / n_on, off / n_off + 0.1);
}

TEST(SyntheticHairTest, RefusesBadParameters) {
  SyntheticHairParams sp;
  sp.width = 4;
  EXPECT_FALSE(generate_synthetic_hair(sp));
  sp = {};
  sp.max_strand_width = 0.5f;
  EXPECT_FALSE(generate_synthetic_hair(sp));
}

}  // namespace
}  // namespace coif::imaging
