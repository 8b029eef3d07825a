#include "coif/io/strands_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "coif/io/cy_hair.h"
#include "coif/io/gltf.h"
#include "coif/io/usc_data.h"

#include "coif/io/atomic_file.h"
#include "sample_strands.h"

namespace coif::io {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(StrandsIo, EveryReadableFormatRoundTripsThroughTheEntryPoints) {
  const auto dir = test::scratch_dir("entry");
  const Strands s = test::sample_strands(8, true);
  for (std::string_view ext : readable_strand_extensions()) {
    const fs::path p = dir / ("hair" + std::string(ext));
    Status w = write_strands(s, p);
    ASSERT_TRUE(w) << ext << ": " << w.error().message;
    auto r = read_strands(p);
    ASSERT_TRUE(r) << ext << ": " << r.error().message;
    EXPECT_TRUE(validate(*r, p.string()));
    EXPECT_EQ(r->offsets, s.offsets) << ext;
    for (std::size_t i = 0; i < s.point_count(); ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(r->positions[i][c], s.positions[i][c], 1e-5f) << ext << " point " << i;
    const bool keeps_width = ext != ".data";
    const bool keeps_color = ext != ".data";
    if (keeps_width) {
      EXPECT_NEAR(r->radius[3], s.radius[3], 1e-8f) << ext;
    }
    EXPECT_EQ(r->color.empty(), !keeps_color) << ext;
  }
  ASSERT_TRUE(write_strands(s, dir / "hair.usda"));
  EXPECT_TRUE(fs::exists(dir / "hair.usda"));
  // Only the outputs remain: no temporary files are left behind.
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"hair.bin", "hair.data", "hair.glb", "hair.gltf",
                                                     "hair.hair", "hair.usda"}));
  fs::remove_all(dir);
}

TEST(StrandsIo, ExtensionsAreCaseInsensitive) {
  const auto dir = test::scratch_dir("case");
  ASSERT_TRUE(write_strands(test::sample_strands(2), dir / "HAIR.GLB"));
  auto r = read_strands(dir / "HAIR.GLB");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->strand_count(), 2u);
  fs::remove_all(dir);
}

TEST(StrandsIo, UnsupportedExtensionsListTheSupportedOnes) {
  const auto dir = test::scratch_dir("ext");
  Status w = write_strands(test::sample_strands(2), dir / "hair.obj");
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error().kind, ErrorKind::BadInput);
  EXPECT_NE(w.error().message.find("\".obj\"; the supported formats are .gltf, .glb, .hair, .data, .usda"),
            std::string::npos)
      << w.error().message;
  auto r = read_strands(dir / "hair");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("a file without an extension; the supported formats are .gltf, .glb, .hair, .data"),
            std::string::npos)
      << r.error().message;
  auto u = read_strands(dir / "hair.usda");
  ASSERT_FALSE(u);
  EXPECT_NE(u.error().message.find("does not read it"), std::string::npos);
  EXPECT_TRUE(files_in(dir).empty());
  fs::remove_all(dir);
}

TEST(StrandsIo, EmptyAndInvalidStrandsAreRefusedInEveryFormat) {
  const auto dir = test::scratch_dir("refuse");
  Strands nan = test::sample_strands(2);
  nan.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  for (std::string_view ext : writable_strand_extensions()) {
    const fs::path p = dir / ("hair" + std::string(ext));
    Status e = write_strands(Strands{}, p);
    ASSERT_FALSE(e) << ext;
    EXPECT_NE(e.error().message.find("no strands to export"), std::string::npos) << e.error().message;
    Status n = write_strands(nan, p);
    ASSERT_FALSE(n) << ext;
    EXPECT_NE(n.error().message.find("point 1 is not a finite number"), std::string::npos) << n.error().message;
  }
  EXPECT_TRUE(files_in(dir).empty());
  fs::remove_all(dir);
}

TEST(StrandsIo, MissingFilesAndFoldersAreClearErrors) {
  const auto dir = test::scratch_dir("missing");
  auto r = read_strands(dir / "nope.hair");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::NotFound);
  Status w = write_strands(test::sample_strands(2), dir / "no-such-folder" / "hair.glb");
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().message.find("does not exist"), std::string::npos) << w.error().message;
  fs::remove_all(dir);
}

// Damaged files (random bytes overwritten, or cut short) must give an error naming the file or
// valid strands, never a crash or a read out of bounds (run under ASan to see the latter).
TEST(StrandsIo, DamagedFilesGiveErrorsOrValidStrands) {
  const auto dir = test::scratch_dir("damaged");
  const Strands s = test::sample_strands(6, true);
  ASSERT_TRUE(write_strands(s, dir / "ok.glb"));
  std::ifstream in(dir / "ok.glb", std::ios::binary);
  const std::vector<std::uint8_t> glb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto hair = encode_cy_hair(s);
  const auto data = encode_usc_data(s);
  ASSERT_TRUE(hair && data);
  std::mt19937 rng(20240601);
  int errors = 0, valid = 0;
  for (int round = 0; round < 600; ++round) {
    const int format = round % 3;
    std::vector<std::uint8_t> b = format == 0 ? *hair : format == 1 ? *data : glb;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) b[rng() % b.size()] = static_cast<std::uint8_t>(rng());
    if (rng() % 4 == 0) b.resize(rng() % b.size());
    Result<Strands> r = Strands{};
    if (format == 0) {
      r = decode_cy_hair(b, "damaged.hair");
    } else if (format == 1) {
      r = decode_usc_data(b, "damaged.data");
    } else {
      std::ofstream(dir / "damaged.glb", std::ios::binary)
          .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
      r = read_gltf(dir / "damaged.glb");
    }
    if (r) {
      ++valid;
      ASSERT_TRUE(validate(*r)) << "round " << round;
    } else {
      ++errors;
      ASSERT_NE(r.error().message.find("damaged."), std::string::npos) << r.error().message;
    }
  }
  EXPECT_GT(errors, 100);  // the damage is real
  EXPECT_GT(valid, 10);    // and flipped coordinate bytes still read
  fs::remove_all(dir);
}

TEST(AtomicFile, ReplacesContentKeepsPermissionsAndLeavesNoTemporaries) {
  const auto dir = test::scratch_dir("atomic");
  const fs::path p = dir / "out.bin";
  {
    std::ofstream f(p);
    f << "an older, longer file that must disappear entirely";
  }
  ::chmod(p.c_str(), 0640);
  const std::vector<std::uint8_t> bytes{1, 2, 3};
  ASSERT_TRUE(write_file_atomic(p, bytes));
  auto back = read_file(p, 100);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, bytes);
  struct stat st {};
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"out.bin"});

  // A fresh file gets ordinary permissions (mkstemp's 0600 would surprise other tools).
  const mode_t mask = ::umask(0);  // this test is single-threaded, so reading it this way is safe
  ::umask(mask);
  ASSERT_TRUE(write_file_atomic(dir / "new.bin", bytes));
  ASSERT_EQ(::stat((dir / "new.bin").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666u & ~mask);

  auto big = read_file(p, 2);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().message.find("3 bytes, more than the limit of 2"), std::string::npos) << big.error().message;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coif::io
