#include "coif/imaging/orientation_field_io.h"

#include <cmath>
#include <numbers>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "temp_dir.h"

namespace coif::imaging {
namespace {

using test::TempDir;
constexpr float kPi = std::numbers::pi_v<float>;

OrientationField test_field(int w, int h) {
  OrientationField f;
  f.width = w;
  f.height = h;
  for (int i = 0; i < w * h; ++i) {
    f.angle.push_back(std::fmod(i * 0.37f, kPi));
    f.confidence.push_back(static_cast<float>(i % 11) / 10.0f);
  }
  return f;
}

TEST(OrientationFieldIoTest, ExrAndTiffRoundTripExactly) {
  TempDir dir;
  const OrientationField f = test_field(17, 9);
  for (const char* name : {"field.exr", "field.tif"}) {
    ASSERT_TRUE(write_orientation_field(f, dir / name)) << name;
    auto back = read_orientation_field(dir / name);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->width, 17);
    EXPECT_EQ(back->height, 9);
    EXPECT_EQ(back->angle, f.angle) << name;
    EXPECT_EQ(back->confidence, f.confidence) << name;
  }
}

TEST(OrientationFieldIoTest, ExrHasTwoNamedFloatChannels) {
  TempDir dir;
  ASSERT_TRUE(write_orientation_field(test_field(4, 4), dir / "f.exr"));
  auto in = OIIO::ImageInput::open((dir / "f.exr").string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.nchannels, 2);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(spec.channelnames.size(), 2u);
  EXPECT_EQ(spec.channelnames[0], "angle");
  EXPECT_EQ(spec.channelnames[1], "confidence");
}

TEST(OrientationFieldIoTest, RefusesWrongFiles) {
  TempDir dir;
  EXPECT_FALSE(write_orientation_field(test_field(4, 4), dir / "f.png"));
  EXPECT_FALSE(write_orientation_field(OrientationField{}, dir / "f.exr"));
  EXPECT_FALSE(read_orientation_field(dir / "photo.png"));

  Image rgb = make_image(4, 4, 3, ColorEncoding::Linear);
  ASSERT_TRUE(write_image(rgb, dir / "rgb.exr"));
  auto three = read_orientation_field(dir / "rgb.exr");
  ASSERT_FALSE(three);
  EXPECT_NE(three.error().message.find("3 channels"), std::string::npos) << three.error().message;

  Image bad = make_image(3, 2, 2, ColorEncoding::Linear);
  bad.at(2, 1, 0) = 4.0f;  // angle above pi
  ASSERT_TRUE(write_image(bad, dir / "bad.exr"));
  auto out_of_range = read_orientation_field(dir / "bad.exr");
  ASSERT_FALSE(out_of_range);
  EXPECT_NE(out_of_range.error().message.find("pixel (2, 1)"), std::string::npos)
      << out_of_range.error().message;

  auto missing = read_orientation_field(dir / "missing.exr");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::NotFound);
}

TEST(OrientationFieldIoTest, PreviewMapsAngleToHueAndConfidenceToBrightness) {
  OrientationField f;
  f.width = 4;
  f.height = 1;
  f.angle = {0.0f, kPi / 6, kPi / 2, kPi / 3};
  f.confidence = {1.0f, 1.0f, 1.0f, 0.0f};
  const Image p = orientation_preview(f);
  ASSERT_EQ(p.channels, 3);
  auto rgb = [&](int x) { return std::array<float, 3>{p.at(x, 0, 0), p.at(x, 0, 1), p.at(x, 0, 2)}; };
  EXPECT_EQ(rgb(0), (std::array<float, 3>{1, 0, 0}));  // horizontal: red
  EXPECT_NEAR(rgb(1)[0], 1.0f, 1e-5);                  // 30 degrees: yellow
  EXPECT_NEAR(rgb(1)[1], 1.0f, 1e-5);
  EXPECT_NEAR(rgb(1)[2], 0.0f, 1e-5);
  EXPECT_NEAR(rgb(2)[1], 1.0f, 1e-5);                  // 90 degrees: cyan
  EXPECT_NEAR(rgb(2)[2], 1.0f, 1e-5);
  EXPECT_NEAR(rgb(2)[0], 0.0f, 1e-5);
  EXPECT_EQ(rgb(3), (std::array<float, 3>{0, 0, 0}));  // no confidence: black

  TempDir dir;
  ASSERT_TRUE(write_orientation_preview(f, dir / "p.png"));
  auto back = load_image(dir / "p.png");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->channels, 3);
  EXPECT_NEAR(back->at(2, 0, 1), 1.0f, 1e-6);
  EXPECT_FALSE(write_orientation_preview(f, dir / "p.exr"));
}

TEST(OrientationFieldIoTest, OverwritesAtomicallyWithoutLeftovers) {
  TempDir dir;
  ASSERT_TRUE(write_orientation_field(test_field(8, 8), dir / "f.exr"));
  ASSERT_TRUE(write_orientation_field(test_field(5, 3), dir / "f.exr"));
  auto back = read_orientation_field(dir / "f.exr");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->width, 5);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace coif::imaging
