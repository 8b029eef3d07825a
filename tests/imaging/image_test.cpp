#include "coif/imaging/image.h"

#include <chrono>
#include <cstdint>
#include <fstream>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "temp_dir.h"

namespace coif::imaging {
namespace {

using test::TempDir;

// Writes pixels with OpenImageIO directly, so the loader is tested against files made by an
// independent writer path.
void write_with_oiio(const std::filesystem::path& path, int w, int h, int nch, OIIO::TypeDesc type,
                     const std::vector<float>& pixels, int orientation = 1) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(w, h, nch, type);
  if (orientation != 1) spec.attribute("Orientation", orientation);
  spec.attribute("Compression", "jpeg:98");
  ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

std::vector<float> ramp(int w, int h, int nch, int levels) {
  std::vector<float> px(static_cast<std::size_t>(w) * h * nch);
  for (std::size_t i = 0; i < px.size(); ++i) {
    px[i] = static_cast<float>((i * 37) % (levels + 1)) / static_cast<float>(levels);
  }
  return px;
}

void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(ImageTest, DetectsFormatsFromMagicBytes) {
  auto detect = [](std::vector<std::uint8_t> b) { return detect_image_format(b); };
  EXPECT_EQ(detect({0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0}), ImageFormat::Png);
  EXPECT_EQ(detect({0xFF, 0xD8, 0xFF, 0xE0}), ImageFormat::Jpeg);
  EXPECT_EQ(detect({'I', 'I', 0x2A, 0}), ImageFormat::Tiff);
  EXPECT_EQ(detect({'M', 'M', 0, 0x2A}), ImageFormat::Tiff);
  EXPECT_EQ(detect({0x76, 0x2F, 0x31, 0x01}), ImageFormat::OpenExr);
  EXPECT_EQ(detect({'G', 'I', 'F', '8', '9', 'a'}), ImageFormat::Gif);
  EXPECT_EQ(detect({'B', 'M', 0, 0}), ImageFormat::Bmp);
  EXPECT_EQ(detect({'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'E', 'B', 'P'}), ImageFormat::Webp);
  EXPECT_EQ(detect({0x89, 'P', 'N'}), ImageFormat::Unknown);  // too short for the signature
  EXPECT_EQ(detect({}), ImageFormat::Unknown);
}

TEST(ImageTest, Loads8BitPngExactly) {
  TempDir dir;
  const auto px = ramp(13, 7, 3, 255);
  write_with_oiio(dir / "a.png", 13, 7, 3, OIIO::TypeDesc::UINT8, px);
  auto image = load_image(dir / "a.png");
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->width, 13);
  EXPECT_EQ(image->height, 7);
  EXPECT_EQ(image->channels, 3);
  EXPECT_EQ(image->encoding, ColorEncoding::AsStored);
  ASSERT_EQ(image->pixels.size(), px.size());
  for (std::size_t i = 0; i < px.size(); ++i) ASSERT_NEAR(image->pixels[i], px[i], 1e-6) << i;
}

TEST(ImageTest, Loads16BitPngAndTiffWithFullPrecision) {
  TempDir dir;
  // 16-bit levels that 8 bits cannot hold: an 8-bit path would round them by up to 1/510.
  const auto px = ramp(9, 5, 1, 65535);
  const auto rgb = ramp(9, 5, 3, 65535);
  write_with_oiio(dir / "g16.png", 9, 5, 1, OIIO::TypeDesc::UINT16, px);
  write_with_oiio(dir / "c16.tif", 9, 5, 3, OIIO::TypeDesc::UINT16, rgb);
  auto png = load_image(dir / "g16.png");
  auto tif = load_image(dir / "c16.tif");
  ASSERT_TRUE(png) << png.error().message;
  ASSERT_TRUE(tif) << tif.error().message;
  EXPECT_EQ(png->channels, 1);
  EXPECT_EQ(tif->channels, 3);
  for (std::size_t i = 0; i < px.size(); ++i) ASSERT_NEAR(png->pixels[i], px[i], 1e-6) << i;
  for (std::size_t i = 0; i < rgb.size(); ++i) ASSERT_NEAR(tif->pixels[i], rgb[i], 1e-6) << i;
}

TEST(ImageTest, LoadsFloatExrAsLinearWithoutClamping) {
  TempDir dir;
  std::vector<float> px = {-0.5f, 0.0f, 1.0f, 0.25f, 7.5f, 1e-3f, 3.0f, 1.0f};
  write_with_oiio(dir / "f.exr", 2, 1, 4, OIIO::TypeDesc::FLOAT, px);
  auto image = load_image(dir / "f.exr");
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->channels, 4);
  EXPECT_EQ(image->encoding, ColorEncoding::Linear);
  for (std::size_t i = 0; i < px.size(); ++i) EXPECT_FLOAT_EQ(image->pixels[i], px[i]);
}

TEST(ImageTest, JpegExifOrientationIsApplied) {
  TempDir dir;
  // 64 x 32, quadrants: top-left red, top-right green, bottom-left blue, bottom-right white.
  const int w = 64, h = 32;
  std::vector<float> px(w * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool right = x >= w / 2, bottom = y >= h / 2;
      float r = 0, g = 0, b = 0;
      if (!right && !bottom) r = 1;
      if (right && !bottom) g = 1;
      if (!right && bottom) b = 1;
      if (right && bottom) r = g = b = 1;
      px[(y * w + x) * 3 + 0] = r;
      px[(y * w + x) * 3 + 1] = g;
      px[(y * w + x) * 3 + 2] = b;
    }
  }
  // EXIF orientation 6: the stored image must be turned 90 degrees clockwise to be upright.
  write_with_oiio(dir / "rot.jpg", w, h, 3, OIIO::TypeDesc::UINT8, px, 6);

  LoadImageOptions raw;
  raw.apply_orientation = false;
  auto stored = load_image(dir / "rot.jpg", raw);
  ASSERT_TRUE(stored) << stored.error().message;
  EXPECT_EQ(stored->width, w);  // proves the tag, not the pixels, carries the rotation

  auto image = load_image(dir / "rot.jpg");
  ASSERT_TRUE(image) << image.error().message;
  ASSERT_EQ(image->width, h);
  ASSERT_EQ(image->height, w);
  // Turning clockwise: stored bottom-left -> top-left, top-left -> top-right,
  // bottom-right -> bottom-left, top-right -> bottom-right.
  auto expect_color = [&](int x, int y, float r, float g, float b, const char* what) {
    EXPECT_NEAR(image->at(x, y, 0), r, 0.1) << what;
    EXPECT_NEAR(image->at(x, y, 1), g, 0.1) << what;
    EXPECT_NEAR(image->at(x, y, 2), b, 0.1) << what;
  };
  expect_color(8, 16, 0, 0, 1, "top-left is blue");
  expect_color(24, 16, 1, 0, 0, "top-right is red");
  expect_color(8, 48, 1, 1, 1, "bottom-left is white");
  expect_color(24, 48, 0, 1, 0, "bottom-right is green");
}

TEST(ImageTest, TruncatedFilesAreClearErrors) {
  TempDir dir;
  const auto px = ramp(64, 64, 3, 255);
  write_with_oiio(dir / "t.png", 64, 64, 3, OIIO::TypeDesc::UINT8, px);
  write_with_oiio(dir / "t.jpg", 64, 64, 3, OIIO::TypeDesc::UINT8, px);
  write_with_oiio(dir / "t.exr", 64, 64, 3, OIIO::TypeDesc::FLOAT, px);
  write_with_oiio(dir / "t.tif", 64, 64, 3, OIIO::TypeDesc::UINT8, px);
  for (const char* name : {"t.png", "t.jpg", "t.exr", "t.tif"}) {
    auto bytes = read_bytes(dir / name);
    bytes.resize(bytes.size() / 2);
    write_bytes(dir / name, bytes);
    auto image = load_image(dir / name);
    ASSERT_FALSE(image) << name << " loaded although truncated";
    EXPECT_EQ(image.error().kind, ErrorKind::BadInput) << name;
    EXPECT_NE(image.error().message.find(name), std::string::npos) << image.error().message;
    EXPECT_NE(image.error().message.find("truncated or corrupt"), std::string::npos)
        << image.error().message;
  }
}

TEST(ImageTest, GarbageWithPngExtensionIsRefused) {
  TempDir dir;
  std::vector<std::uint8_t> garbage(4096);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 131 + 7);
  write_bytes(dir / "garbage.png", garbage);
  auto image = load_image(dir / "garbage.png");
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().kind, ErrorKind::BadInput);
  EXPECT_NE(image.error().message.find("garbage.png"), std::string::npos);
  EXPECT_NE(image.error().message.find("not a valid PNG"), std::string::npos) << image.error().message;
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= data[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

void put_be32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(v >> s));
}

void put_chunk(std::vector<std::uint8_t>& b, const char* type, const std::vector<std::uint8_t>& data) {
  put_be32(b, static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  b.insert(b.end(), body.begin(), body.end());
  put_be32(b, crc32(body.data(), body.size()));
}

TEST(ImageTest, HugeDeclaredSizeIsRefusedBeforeDecoding) {
  TempDir dir;
  // A valid PNG header (correct CRC) claiming 100000 x 100000 RGB pixels, followed by a few
  // bytes of data: decoding it would need 30 GB.
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  std::vector<std::uint8_t> ihdr;
  put_be32(ihdr, 100000);
  put_be32(ihdr, 100000);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  put_chunk(png, "IHDR", ihdr);
  put_chunk(png, "IDAT", {0x78, 0x9C, 0x63, 0x00, 0x00, 0x00, 0x01, 0x00, 0x01});
  put_chunk(png, "IEND", {});
  write_bytes(dir / "huge.png", png);

  const auto start = std::chrono::steady_clock::now();
  auto image = load_image(dir / "huge.png");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().kind, ErrorKind::BadInput);
  EXPECT_NE(image.error().message.find("huge.png"), std::string::npos);
  EXPECT_NE(image.error().message.find("100000 x 100000"), std::string::npos) << image.error().message;
  EXPECT_NE(image.error().message.find("megapixels"), std::string::npos) << image.error().message;
  EXPECT_LT(seconds, 1.0);  // refused from the header, nothing decoded or allocated
}

TEST(ImageTest, TooManyChannelsIsRefused) {
  TempDir dir;
  write_with_oiio(dir / "six.exr", 4, 4, 6, OIIO::TypeDesc::FLOAT, std::vector<float>(96, 0.5f));
  auto image = load_image(dir / "six.exr");
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().message.find("6 channels"), std::string::npos) << image.error().message;
}

TEST(ImageTest, MissingFileIsNotFound) {
  auto image = load_image("/nonexistent/coif/photo.jpg");
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().kind, ErrorKind::NotFound);
  EXPECT_NE(image.error().message.find("/nonexistent/coif/photo.jpg"), std::string::npos);
}

TEST(ImageTest, UnsupportedFormatsAreRefusedByName) {
  TempDir dir;
  write_with_oiio(dir / "real.bmp", 8, 8, 3, OIIO::TypeDesc::UINT8, ramp(8, 8, 3, 255));
  write_bytes(dir / "anim.gif", {'G', 'I', 'F', '8', '9', 'a', 8, 0, 8, 0, 0, 0, 0, ';'});
  write_bytes(dir / "notes.txt", {'h', 'e', 'l', 'l', 'o', '\n'});
  struct Case { const char* file; const char* says; };
  for (Case c : {Case{"real.bmp", "BMP image"}, Case{"anim.gif", "GIF image"},
                 Case{"notes.txt", "not a PNG, JPEG, TIFF or OpenEXR"}}) {
    auto image = load_image(dir / c.file);
    ASSERT_FALSE(image) << c.file;
    EXPECT_EQ(image.error().kind, ErrorKind::BadInput);
    EXPECT_NE(image.error().message.find(c.file), std::string::npos) << image.error().message;
    EXPECT_NE(image.error().message.find(c.says), std::string::npos) << image.error().message;
  }
}

TEST(ImageTest, ContentDecidesOverExtension) {
  TempDir dir;
  const auto px = ramp(5, 4, 3, 255);
  write_with_oiio(dir / "real.png", 5, 4, 3, OIIO::TypeDesc::UINT8, px);
  std::filesystem::rename(dir / "real.png", dir / "misnamed.jpg");
  auto image = load_image(dir / "misnamed.jpg");
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_NEAR(image->at(4, 3, 2), px.back(), 1e-6);
}

TEST(ImageTest, LuminanceUsesRec709Weights) {
  Image rgb = make_image(2, 1, 4);
  rgb.pixels = {1, 0, 0, 0.3f, 0, 0, 1, 1};
  Image gray = luminance(rgb);
  ASSERT_EQ(gray.channels, 1);
  EXPECT_FLOAT_EQ(gray.pixels[0], 0.2126f);
  EXPECT_FLOAT_EQ(gray.pixels[1], 0.0722f);
  Image ga = make_image(1, 1, 2);
  ga.pixels = {0.4f, 0.9f};
  EXPECT_FLOAT_EQ(luminance(ga).pixels[0], 0.4f);  // alpha ignored
}

TEST(ImageTest, WriteImageRoundTripsAndLeavesNoTemporaryFiles) {
  TempDir dir;
  Image image = make_image(6, 3, 3);
  image.pixels = ramp(6, 3, 3, 255);
  for (const char* name : {"w.png", "w.tif", "w.exr"}) {
    ASSERT_TRUE(write_image(image, dir / name)) << name;
    auto back = load_image(dir / name);
    ASSERT_TRUE(back) << back.error().message;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      ASSERT_NEAR(back->pixels[i], image.pixels[i], 1e-6) << name << " " << i;
    }
  }
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);
  }
  EXPECT_EQ(files, 3);
  EXPECT_FALSE(write_image(image, dir / "w.bmp"));
  auto missing = write_image(image, dir / "no-such-folder" / "w.png");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("does not exist"), std::string::npos);
}

TEST(ImageTest, ResizeAveragesAndKeepsChannels) {
  Image img = make_image(8, 6, 3);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = (x % 2 == 0 ? 0.2f : 0.6f) + 0.1f * c;
  const Image half = resize_image(img, 4, 3);
  ASSERT_EQ(half.width, 4);
  ASSERT_EQ(half.height, 3);
  ASSERT_EQ(half.channels, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(half.at(x, y, c), 0.4f + 0.1f * c, 1e-5f);
  const Image twice = resize_image(half, 8, 6);
  EXPECT_EQ(twice.width, 8);
  EXPECT_NEAR(twice.at(5, 4, 2), 0.6f, 1e-5f);
  EXPECT_TRUE(resize_image(img, 0, 3).empty());
}

}  // namespace
}  // namespace coif::imaging
