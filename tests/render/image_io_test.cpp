// The PNG and EXR writers: what is read back equals what was written, channel names and
// conventions hold, and failures leave no partial or temporary file behind.
#include <filesystem>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "coif/render/image_io.h"

namespace coif::render {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() {
  fs::path d = fs::path(::testing::TempDir()) /
               ("coif-image-io-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Image gradient(std::uint32_t w, std::uint32_t h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(std::size_t(w) * h * 4);
  img.orientation.resize(std::size_t(w) * h * 2);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      img.rgba[i * 4 + 0] = static_cast<std::uint8_t>(x * 7);
      img.rgba[i * 4 + 1] = static_cast<std::uint8_t>(y * 11);
      img.rgba[i * 4 + 2] = static_cast<std::uint8_t>((x + y) * 3);
      img.rgba[i * 4 + 3] = 255;  // opaque: PNG stores unassociated alpha, OIIO premultiplies
      img.orientation[i * 2 + 0] = 0.01f * float(x);
      img.orientation[i * 2 + 1] = 0.02f * float(y);
    }
  return img;
}

TEST(ImageIo, PngRoundTripsExactlyAndLeavesNoTemporaryFile) {
  const fs::path dir = scratch_dir();
  const Image img = gradient(19, 7);
  ASSERT_TRUE(write_png(img, dir / "a.png"));
  auto in = OIIO::ImageInput::open((dir / "a.png").string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, 19);
  EXPECT_EQ(spec.height, 7);
  ASSERT_EQ(spec.nchannels, 4);
  std::vector<std::uint8_t> back(img.rgba.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, back.data()));
  EXPECT_EQ(back, img.rgba);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(ImageIo, ExrHasAngleAndCoverageChannels) {
  const fs::path dir = scratch_dir();
  const Image img = gradient(5, 4);
  ASSERT_TRUE(write_orientation_exr(img, dir / "o.exr"));
  auto in = OIIO::ImageInput::open((dir / "o.exr").string());
  ASSERT_TRUE(in);
  ASSERT_EQ(in->spec().nchannels, 2);
  EXPECT_EQ(in->spec().channelnames[0], "angle");
  EXPECT_EQ(in->spec().channelnames[1], "coverage");
  std::vector<float> back(img.orientation.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 2, OIIO::TypeDesc::FLOAT, back.data()));
  EXPECT_EQ(back, img.orientation);
}

TEST(ImageIo, FailuresNameThePathAndKeepTheOldFile) {
  const fs::path dir = scratch_dir();
  const Image img = gradient(4, 4);
  auto s = write_png(img, dir / "missing" / "a.png");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("missing"), std::string::npos) << s.error().message;

  Image no_aov = img;
  no_aov.orientation.clear();
  s = write_orientation_exr(no_aov, dir / "o.exr");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("orientation_aov"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "o.exr"));

  // Overwriting replaces the file whole.
  ASSERT_TRUE(write_png(img, dir / "b.png"));
  ASSERT_TRUE(write_png(gradient(8, 3), dir / "b.png"));
  auto in = OIIO::ImageInput::open((dir / "b.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 8);
}

}  // namespace
}  // namespace coif::render
