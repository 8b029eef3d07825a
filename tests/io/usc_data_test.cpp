#include "coif/io/usc_data.h"

#include <gtest/gtest.h>

#include <cstring>

#include "coif/core/log.h"
#include "sample_strands.h"

namespace coif::io {
namespace {

template <class T>
void append(std::vector<std::uint8_t>& b, T v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);  // little-endian host, like the format
  b.insert(b.end(), p, p + sizeof(T));
}

TEST(UscData, LayoutIsCountThenCountAndPointsPerStrand) {
  Strands s;
  const glm::vec3 a[] = {{10.0f, 20.0f, 30.0f}, {11.0f, 19.0f, 30.0f}, {12.0f, 18.0f, 31.0f}};
  const glm::vec3 b[] = {{-5.0f, 15.0f, 2.0f}, {-5.0f, 12.0f, 2.5f}};
  const float r[] = {0.01f, 0.01f, 0.01f};
  s.add_strand(a, r);
  s.add_strand(b, std::span<const float>(r, 2));
  auto bytes = encode_usc_data(s);  // default frame: metres, +y up
  ASSERT_TRUE(bytes);
  std::vector<std::uint8_t> e;
  append<std::int32_t>(e, 2);
  append<std::int32_t>(e, 3);
  for (const glm::vec3& p : a) append(e, p.x / 100.0f), append(e, p.y / 100.0f), append(e, p.z / 100.0f);
  append<std::int32_t>(e, 2);
  for (const glm::vec3& p : b) append(e, p.x / 100.0f), append(e, p.y / 100.0f), append(e, p.z / 100.0f);
  EXPECT_EQ(*bytes, e);
}

TEST(UscData, RoundTripExactInCmFrameAndCloseInMetres) {
  const Strands s = test::sample_strands(11, true);
  ExportOptions eo;
  eo.data_frame = {1.0f, UpAxis::Y};
  ImportOptions io;
  io.data_frame = eo.data_frame;
  io.default_radius_cm = 0.002f;
  auto bytes = encode_usc_data(s, eo);
  ASSERT_TRUE(bytes);
  auto back = decode_usc_data(*bytes, "cm.data", io);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->offsets, s.offsets);
  EXPECT_EQ(back->positions, s.positions);
  EXPECT_TRUE(back->color.empty());
  for (float r : back->radius) EXPECT_EQ(r, 0.002f);

  auto metres = encode_usc_data(s);
  ASSERT_TRUE(metres);
  auto back_m = decode_usc_data(*metres, "m.data");
  ASSERT_TRUE(back_m);
  ASSERT_EQ(back_m->point_count(), s.point_count());
  for (std::size_t p = 0; p < s.point_count(); ++p)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back_m->positions[p][c], s.positions[p][c], 2e-6f * 15.0f);
}

TEST(UscData, TruncatedStrandListNamesTheFileAndWhereItEnds) {
  std::vector<std::uint8_t> b;
  append<std::int32_t>(b, 100000);
  for (int i = 0; i < 2; ++i) {
    append<std::int32_t>(b, 2);
    for (int k = 0; k < 6; ++k) append(b, 0.1f * static_cast<float>(k + i));
  }
  auto r = decode_usc_data(b, "hair.data");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_EQ(r.error().message,
            "hair.data: declares 100000 strands but the file ends after 2 (byte 60 of 60): the file is truncated");
}

TEST(UscData, PointCountLargerThanTheRestOfTheFileIsRefused) {
  std::vector<std::uint8_t> b;
  append<std::int32_t>(b, 1);
  append<std::int32_t>(b, 2000000000);
  for (int k = 0; k < 6; ++k) append(b, 1.0f);
  auto r = decode_usc_data(b, "big.data");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("big.data: strand 0 of 1 declares 2000000000 points"), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("truncated"), std::string::npos);

  std::vector<std::uint8_t> neg;
  append<std::int32_t>(neg, -3);
  auto rn = decode_usc_data(neg, "neg.data");
  ASSERT_FALSE(rn);
  EXPECT_NE(rn.error().message.find("neg.data: declares -3 strands"), std::string::npos);

  auto re = decode_usc_data(std::vector<std::uint8_t>{1, 2}, "tiny.data");
  ASSERT_FALSE(re);
  EXPECT_NE(re.error().message.find("tiny.data: the file is 2 bytes"), std::string::npos);
}

TEST(UscData, BaldSamplesAreDroppedWithOneWarning) {
  std::vector<std::uint8_t> b;
  append<std::int32_t>(b, 4);
  append<std::int32_t>(b, 1);
  for (int k = 0; k < 3; ++k) append(b, 9.0f);
  append<std::int32_t>(b, 0);
  append<std::int32_t>(b, 3);
  for (int k = 0; k < 9; ++k) append(b, 0.01f * static_cast<float>(k));
  append<std::int32_t>(b, 1);
  for (int k = 0; k < 3; ++k) append(b, 9.0f);
  log::ScopedCapture capture;
  auto s = decode_usc_data(b, "salon.data");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->strand_count(), 1u);
  EXPECT_EQ(s->point_count(), 3u);
  EXPECT_NEAR(s->positions[2].z, 8.0f, 1e-5f);  // 0.08 m
  EXPECT_EQ(capture.count(log::Level::Warning), 1);
  EXPECT_NE(capture.text().find("dropped 3 of 4 strands"), std::string::npos) << capture.text();
}

TEST(UscData, EmptyFileWithZeroStrandsIsValid) {
  std::vector<std::uint8_t> b;
  append<std::int32_t>(b, 0);
  auto s = decode_usc_data(b, "none.data");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->strand_count(), 0u);
}

}  // namespace
}  // namespace coif::io
