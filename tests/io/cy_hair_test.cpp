#include "coif/io/cy_hair.h"

#include <gtest/gtest.h>

#include <cstring>

#include "coif/core/log.h"
#include "sample_strands.h"

namespace coif::io {
namespace {

void put(std::vector<std::uint8_t>& b, std::size_t at, const void* v, std::size_t n) {
  if (b.size() < at + n) b.resize(at + n, 0);
  std::memcpy(b.data() + at, v, n);  // the test host is little-endian like the format
}
void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) { put(b, at, &v, 4); }
void put_f32(std::vector<std::uint8_t>& b, std::size_t at, float v) { put(b, at, &v, 4); }

Strands two_strands() {
  Strands s;
  const glm::vec3 a[] = {{1.0f, 2.0f, 3.0f}, {1.5f, 1.0f, 3.25f}, {2.0f, -0.5f, 3.5f}};
  const float ra[] = {0.004f, 0.003f, 0.002f};
  const glm::vec3 ca[] = {{0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}, {0.7f, 0.8f, 0.9f}};
  const glm::vec3 b[] = {{-4.0f, 8.0f, 0.5f}, {-4.5f, 6.0f, 0.25f}};
  const float rb[] = {0.005f, 0.001f};
  const glm::vec3 cb[] = {{1.0f, 0.0f, 0.5f}, {0.0f, 1.0f, 0.25f}};
  s.add_strand(a, ra, ca);
  s.add_strand(b, rb, cb);
  return s;
}

TEST(CyHair, TwoStrandFileMatchesThePublishedLayoutByteForByte) {
  const Strands s = two_strands();
  ExportOptions o;
  o.hair_file_info = "two strands";
  auto bytes = encode_cy_hair(s, o);
  ASSERT_TRUE(bytes) << bytes.error().message;

  // Hand-built from the layout on cemyuksel.com/research/hairmodels, field by field.
  std::vector<std::uint8_t> e(128, 0);
  std::memcpy(e.data(), "HAIR", 4);
  put_u32(e, 4, 2);                      // strands
  put_u32(e, 8, 5);                      // points
  put_u32(e, 12, 1u | 2u | 4u | 16u);    // segments, points, thickness, colour; no transparency
  put_u32(e, 16, 0);                     // default segments (unused: there is an array)
  put_f32(e, 20, 2.0f * 0.004f);         // default thickness = first point's diameter
  put_f32(e, 24, 0.0f);                  // default transparency
  put_f32(e, 28, 0.1f);                  // default colour = first point's colour
  put_f32(e, 32, 0.2f);
  put_f32(e, 36, 0.3f);
  std::memcpy(e.data() + 40, "two strands", 11);  // info, NUL-padded to byte 127
  const std::uint16_t seg[] = {2, 1};
  put(e, 128, seg, 4);
  std::size_t at = 132;
  for (const glm::vec3& p : s.positions)
    for (int c = 0; c < 3; ++c, at += 4) put_f32(e, at, p[c]);
  EXPECT_EQ(at, 132u + 60u);
  for (float r : s.radius) put_f32(e, at, 2.0f * r), at += 4;
  for (const glm::vec3& c : s.color)
    for (int k = 0; k < 3; ++k, at += 4) put_f32(e, at, c[k]);
  ASSERT_EQ(e.size(), 128u + 4u + 60u + 20u + 60u);
  ASSERT_EQ(bytes->size(), e.size());
  for (std::size_t i = 0; i < e.size(); ++i) ASSERT_EQ((*bytes)[i], e[i]) << "first difference at byte " << i;
}

TEST(CyHair, EqualLengthStrandsUseTheDefaultSegmentCountInsteadOfAnArray) {
  Strands s;
  const glm::vec3 p[] = {{0, 0, 0}, {0, -1, 0}, {0, -2, 0}, {0, -3, 0}};
  const float r[] = {0.01f, 0.01f, 0.01f, 0.01f};
  for (int i = 0; i < 3; ++i) s.add_strand(p, r);
  auto bytes = encode_cy_hair(s);
  ASSERT_TRUE(bytes);
  std::uint32_t flags, segs;
  std::memcpy(&flags, bytes->data() + 12, 4);
  std::memcpy(&segs, bytes->data() + 16, 4);
  EXPECT_EQ(flags, 2u | 4u);  // points + thickness only
  EXPECT_EQ(segs, 3u);
  EXPECT_EQ(bytes->size(), 128u + 12u * 12u + 4u * 12u);
  auto back = decode_cy_hair(*bytes, "uniform.hair");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->offsets, s.offsets);
}

TEST(CyHair, RoundTripIsExactInCoifsOwnFrame) {
  const Strands s = test::sample_strands(9, true);
  auto bytes = encode_cy_hair(s);
  ASSERT_TRUE(bytes);
  auto back = decode_cy_hair(*bytes, "sample.hair");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->offsets, s.offsets);
  EXPECT_EQ(back->positions, s.positions);
  EXPECT_EQ(back->radius, s.radius);
  EXPECT_EQ(back->color, s.color);
}

TEST(CyHair, ZUpMetreFrameMapsAxesAndScale) {
  Strands s;
  const glm::vec3 p[] = {{1.0f, 2.0f, 3.0f}, {4.0f, 5.0f, 6.0f}};
  const float r[] = {0.5f, 0.25f};
  s.add_strand(p, r);
  ExportOptions o;
  o.hair_frame = {100.0f, UpAxis::Z};
  auto bytes = encode_cy_hair(s, o);
  ASSERT_TRUE(bytes);
  float x, y, z, thickness;
  std::memcpy(&x, bytes->data() + 128, 4);
  std::memcpy(&y, bytes->data() + 132, 4);
  std::memcpy(&z, bytes->data() + 136, 4);
  std::memcpy(&thickness, bytes->data() + 128 + 24, 4);
  // Coif +y up (1,2,3) cm is file +z up (1, -3, 2) cm = (0.01, -0.03, 0.02) m.
  EXPECT_FLOAT_EQ(x, 0.01f);
  EXPECT_FLOAT_EQ(y, -0.03f);
  EXPECT_FLOAT_EQ(z, 0.02f);
  EXPECT_FLOAT_EQ(thickness, 0.01f);  // diameter 1 cm in metres
  ImportOptions io;
  io.hair_frame = o.hair_frame;
  auto back = decode_cy_hair(*bytes, "zup.hair", io);
  ASSERT_TRUE(back);
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back->positions[k][c], p[k][c], 1e-5f);
  EXPECT_NEAR(back->radius[0], 0.5f, 1e-6f);
}

TEST(CyHair, FileWithoutThicknessArrayUsesTheDefaultThickness) {
  std::vector<std::uint8_t> b(128, 0);
  std::memcpy(b.data(), "HAIR", 4);
  put_u32(b, 4, 1);
  put_u32(b, 8, 3);
  put_u32(b, 12, 2);  // points only
  put_u32(b, 16, 2);  // every strand has 2 segments
  put_f32(b, 20, 0.25f);
  for (int k = 0; k < 9; ++k) put_f32(b, 128 + 4 * k, static_cast<float>(k));
  auto s = decode_cy_hair(b, "minimal.hair");
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->strand_count(), 1u);
  EXPECT_EQ(s->positions[2], glm::vec3(6, 7, 8));
  EXPECT_FLOAT_EQ(s->radius[1], 0.125f);
  EXPECT_TRUE(s->color.empty());
}

TEST(CyHair, TruncatedFilesAreRefusedWithTheFileName) {
  auto bytes = encode_cy_hair(test::sample_strands());
  ASSERT_TRUE(bytes);
  for (std::size_t cut : {std::size_t{1}, std::size_t{50}, bytes->size() - 128}) {
    std::vector<std::uint8_t> b(bytes->begin(), bytes->end() - static_cast<std::ptrdiff_t>(cut));
    auto r = decode_cy_hair(b, "cut.hair");
    ASSERT_FALSE(r) << "cut " << cut;
    EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
    EXPECT_NE(r.error().message.find("cut.hair: declares 7 strands"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("truncated"), std::string::npos) << r.error().message;
  }
  std::vector<std::uint8_t> header_only(bytes->begin(), bytes->begin() + 100);
  auto r = decode_cy_hair(header_only, "short.hair");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("short.hair: the file is 100 bytes"), std::string::npos) << r.error().message;
}

TEST(CyHair, CountsLargerThanTheFileAreRefusedBeforeAllocating) {
  auto bytes = encode_cy_hair(test::sample_strands());
  ASSERT_TRUE(bytes);
  std::vector<std::uint8_t> b = *bytes;
  put_u32(b, 8, 4000000000u);  // points
  auto r = decode_cy_hair(b, "huge.hair");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("declares 7 strands and 4000000000 points"), std::string::npos)
      << r.error().message;

  // Without a segments array the strand count is bounded only by S * length == P.
  std::vector<std::uint8_t> c(128, 0);
  std::memcpy(c.data(), "HAIR", 4);
  put_u32(c, 4, 4000000000u);
  put_u32(c, 8, 0);
  put_u32(c, 12, 2);
  put_u32(c, 16, 1);
  auto rc = decode_cy_hair(c, "liar.hair");
  ASSERT_FALSE(rc);
  EXPECT_NE(rc.error().message.find("liar.hair: without a segments array"), std::string::npos)
      << rc.error().message;
}

TEST(CyHair, SegmentsThatDisagreeWithThePointCountAreRefused) {
  auto bytes = encode_cy_hair(test::sample_strands());
  ASSERT_TRUE(bytes);
  std::vector<std::uint8_t> b = *bytes;
  b[128] = static_cast<std::uint8_t>(b[128] + 1);  // first strand one segment longer
  auto r = decode_cy_hair(b, "bad.hair");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("segments array adds up to"), std::string::npos) << r.error().message;
}

TEST(CyHair, NotAHairFile) {
  std::vector<std::uint8_t> b(200, 'x');
  auto r = decode_cy_hair(b, "photo.jpg");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("photo.jpg: does not start with \"HAIR\""), std::string::npos);
}

TEST(CyHair, SinglePointStrandsAreDroppedWithAWarning) {
  std::vector<std::uint8_t> b(128, 0);
  std::memcpy(b.data(), "HAIR", 4);
  put_u32(b, 4, 2);
  put_u32(b, 8, 4);
  put_u32(b, 12, 1 | 2);
  put_f32(b, 20, 0.1f);
  const std::uint16_t seg[] = {0, 2};
  put(b, 128, seg, 4);
  for (int k = 0; k < 12; ++k) put_f32(b, 132 + 4 * k, static_cast<float>(k));
  log::ScopedCapture capture;
  auto s = decode_cy_hair(b, "bald.hair");
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->strand_count(), 1u);
  EXPECT_EQ(s->positions[0], glm::vec3(3, 4, 5));
  EXPECT_EQ(capture.count(log::Level::Warning), 1);
}

TEST(CyHair, StrandsLongerThanUint16SegmentsAreRefused) {
  Strands s;
  std::vector<glm::vec3> p(65537, glm::vec3(0.0f));
  for (std::size_t i = 0; i < p.size(); ++i) p[i].y = -0.001f * static_cast<float>(i);
  std::vector<float> r(p.size(), 0.01f);
  s.add_strand(p, r);
  auto bytes = encode_cy_hair(s);
  ASSERT_FALSE(bytes);
  EXPECT_NE(bytes.error().message.find("65537 points"), std::string::npos) << bytes.error().message;
}

}  // namespace
}  // namespace coif::io
