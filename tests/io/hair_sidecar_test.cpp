// The .hair sidecar: the JSON names its files relative to itself and says the frame and colour,
// the head PLY's header declares exactly the bytes that follow and every value reads back.
#include "coif/io/hair_sidecar.h"

#include <bit>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace coif::io {
namespace {

namespace fs = std::filesystem;

// A tetrahedron: the smallest closed mesh, one face marked scalp.
struct Tetra {
  std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<glm::vec3> n{{-1, -1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<std::uint32_t> tri{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::vector<glm::vec2> uv{{0.5f, 0.0f}, {0.75f, 0.5f}, {0.25f, 1.0f}, {0.9f, 2.5f}};
  std::vector<std::uint8_t> scalp{0, 0, 0, 1};
  SidecarHead head() const { return {MeshView{p, tri, n}, uv, scalp}; }
};

float f32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u |= std::uint32_t{b[at + i]} << (8 * i);
  return std::bit_cast<float>(u);
}

TEST(HairSidecar, PathsSitBesideTheHairFile) {
  EXPECT_EQ(sidecar_json_path("out/long.hair"), fs::path("out/long.hair.json"));
  EXPECT_EQ(sidecar_head_path("out/long.hair"), fs::path("out/long.head.ply"));
}

TEST(HairSidecar, HeadPlyHeaderDeclaresExactlyTheBytesThatFollow) {
  const Tetra t;
  auto bytes = encode_head_ply(t.head());
  ASSERT_TRUE(bytes) << bytes.error().message;
  const std::string text(bytes->begin(), bytes->end());
  const std::string end = "end_header\n";
  const std::size_t body = text.find(end);
  ASSERT_NE(body, std::string::npos);
  const std::string header = text.substr(0, body);
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_NE(header.find("element vertex 4\n"), std::string::npos);
  EXPECT_NE(header.find("element face 4\n"), std::string::npos);
  const std::size_t at = body + end.size();
  // 8 floats a vertex; a face is a count byte, 3 uint32 and the scalp byte.
  ASSERT_EQ(bytes->size() - at, 4u * 32u + 4u * 14u);
  for (std::size_t v = 0; v < 4; ++v) {
    const std::size_t o = at + 32 * v;
    EXPECT_EQ(f32_at(*bytes, o + 0), t.p[v].x);
    EXPECT_EQ(f32_at(*bytes, o + 4), t.p[v].y);
    EXPECT_EQ(f32_at(*bytes, o + 8), t.p[v].z);
    EXPECT_EQ(f32_at(*bytes, o + 12), t.n[v].x);
    EXPECT_EQ(f32_at(*bytes, o + 24), t.uv[v].x);
    EXPECT_EQ(f32_at(*bytes, o + 28), t.uv[v].y);
  }
  const std::size_t faces = at + 4 * 32;
  for (std::size_t f = 0; f < 4; ++f) {
    const std::size_t o = faces + 14 * f;
    EXPECT_EQ((*bytes)[o], 3);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t idx = 0;
      for (int i = 0; i < 4; ++i) idx |= std::uint32_t{(*bytes)[o + 1 + 4 * k + i]} << (8 * i);
      EXPECT_EQ(idx, t.tri[3 * f + k]) << "face " << f << " corner " << k;
    }
    EXPECT_EQ((*bytes)[o + 13], t.scalp[f]);
  }
}

TEST(HairSidecar, RefusesArraysThatDisagree) {
  Tetra t;
  t.uv.pop_back();
  auto r = encode_head_ply(t.head());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("3 uvs"), std::string::npos) << r.error().message;
  Tetra u;
  u.tri[5] = 9;
  r = encode_head_ply(u.head());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("vertex 9 of 4"), std::string::npos) << r.error().message;
}

TEST(HairSidecar, JsonNamesItsFilesRelativeToItself) {
  const fs::path dir = fs::temp_directory_path() / ("coif_sidecar_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Tetra t;
  HairSidecar s;
  s.hair = dir / "long.hair";
  s.strand_count = 3;
  s.point_count = 30;
  s.hair_color = {0.11f, 0.055f, 0.028f};
  s.project = dir / "sub" / ".." / "long.coif";
  s.head = t.head();
  ASSERT_TRUE(write_hair_sidecar(s));

  std::ifstream in(dir / "long.hair.json");
  std::stringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str());
  EXPECT_EQ(j.at("format"), "coif-hair-sidecar");
  EXPECT_EQ(j.at("version"), kHairSidecarVersion);
  EXPECT_EQ(j.at("hair"), "long.hair");
  EXPECT_EQ(j.at("units"), "cm");
  EXPECT_EQ(j.at("up"), "+y");
  EXPECT_EQ(j.at("strand_count"), 3);
  EXPECT_EQ(j.at("point_count"), 30);
  EXPECT_FLOAT_EQ(j.at("hair_color")[1].get<float>(), 0.055f);
  EXPECT_EQ(fs::path(j.at("project").get<std::string>()), dir / "long.coif");
  EXPECT_EQ(j.at("head").at("file"), "long.head.ply");
  EXPECT_EQ(j.at("head").at("vertex_count"), 4);
  EXPECT_EQ(j.at("head").at("triangle_count"), 4);
  EXPECT_TRUE(fs::exists(dir / "long.head.ply"));

  // Without a head there is no "head" key and no PLY.
  HairSidecar bare = s;
  bare.hair = dir / "bare.hair";
  bare.head.reset();
  ASSERT_TRUE(write_hair_sidecar(bare));
  std::ifstream in2(dir / "bare.hair.json");
  std::stringstream text2;
  text2 << in2.rdbuf();
  EXPECT_FALSE(nlohmann::json::parse(text2.str()).contains("head"));
  EXPECT_FALSE(fs::exists(dir / "bare.head.ply"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coif::io
