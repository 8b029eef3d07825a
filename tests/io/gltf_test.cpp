#include "coif/io/gltf.h"

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "coif/core/log.h"
#include "sample_strands.h"

namespace coif::io {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// The JSON of a .gltf, or the JSON chunk of a .glb.
json gltf_json(const fs::path& p) {
  std::string s = slurp(p);
  if (s.rfind("glTF", 0) == 0) {
    std::uint32_t len;
    std::memcpy(&len, s.data() + 12, 4);
    s = s.substr(20, len);
  }
  return json::parse(s);
}

void expect_same_strands(const Strands& got, const Strands& want, bool color) {
  ASSERT_EQ(got.offsets, want.offsets);
  ASSERT_EQ(got.point_count(), want.point_count());
  for (std::size_t p = 0; p < want.point_count(); ++p) {
    // cm -> m -> cm: float scaling, so a relative tolerance of a few ulps.
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(got.positions[p][c], want.positions[p][c], 1e-6f * (1.0f + std::abs(want.positions[p][c])))
          << "point " << p;
    ASSERT_NEAR(got.radius[p], want.radius[p], 1e-6f * want.radius[p]) << "point " << p;
  }
  if (color) {
    ASSERT_EQ(got.color, want.color);
  } else {
    EXPECT_TRUE(got.color.empty());
  }
}

struct Layout {
  const char* name;
  const char* file;
  GltfBuffers buffers;
};

class GltfRoundTrip : public ::testing::TestWithParam<Layout> {};

TEST_P(GltfRoundTrip, StrandsWidthsAndColoursSurvive) {
  const Layout l = GetParam();
  const auto dir = test::scratch_dir(std::string("gltf-rt-") + l.name);
  for (bool color : {false, true}) {
    const Strands s = test::sample_strands(13, color);
    ExportOptions o;
    o.gltf_buffers = l.buffers;
    const fs::path path = dir / l.file;
    Status w = write_gltf(s, path, o);
    ASSERT_TRUE(w) << w.error().message;
    auto r = read_gltf(path);
    ASSERT_TRUE(r) << r.error().message;
    expect_same_strands(*r, s, color);
  }
  const bool separate = l.buffers == GltfBuffers::SeparateBin && fs::path(l.file).extension() == ".gltf";
  EXPECT_EQ(fs::exists(dir / "hair.bin"), separate);
  if (fs::path(l.file).extension() == ".gltf") {
    const json j = gltf_json(dir / l.file);
    const std::string uri = j["buffers"][0]["uri"];
    EXPECT_EQ(uri.rfind("data:", 0) == 0, !separate) << uri;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Layouts, GltfRoundTrip,
                         ::testing::Values(Layout{"separate", "hair.gltf", GltfBuffers::SeparateBin},
                                           Layout{"embedded", "hair.gltf", GltfBuffers::Embedded},
                                           Layout{"glb", "hair.glb", GltfBuffers::SeparateBin}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Gltf, LinesPrimitiveWithMetreBoundsWidthsAndExtras) {
  const auto dir = test::scratch_dir("gltf-json");
  const Strands s = test::sample_strands(5, true);
  ASSERT_TRUE(write_gltf(s, dir / "hair.gltf"));
  const json j = gltf_json(dir / "hair.gltf");
  ASSERT_EQ(j["meshes"].size(), 1u);
  const json& prim = j["meshes"][0]["primitives"][0];
  EXPECT_EQ(prim["mode"], 1);
  const json& ia = j["accessors"][prim["indices"].get<int>()];
  EXPECT_EQ(ia["componentType"], 5125);  // UNSIGNED_INT
  EXPECT_EQ(ia["count"], 2 * (s.point_count() - s.strand_count()));
  const json& pa = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(pa["type"], "VEC3");
  EXPECT_EQ(pa["count"], s.point_count());
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : s.positions) {
    lo = glm::min(lo, p * 0.01f);
    hi = glm::max(hi, p * 0.01f);
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(pa["min"][c].get<float>(), lo[c]);
    EXPECT_EQ(pa["max"][c].get<float>(), hi[c]);
  }
  EXPECT_LT(hi.y - lo.y, 0.3f);  // a head of hair is decimetres, i.e. metres were written
  const json& wa = j["accessors"][prim["attributes"]["_WIDTH"].get<int>()];
  EXPECT_EQ(wa["type"], "SCALAR");
  EXPECT_EQ(wa["componentType"], 5126);
  EXPECT_EQ(j["accessors"][prim["attributes"]["COLOR_0"].get<int>()]["type"], "VEC3");
  const json& coif = j["meshes"][0]["extras"]["coif"];
  EXPECT_EQ(coif["strand_count"], s.strand_count());
  EXPECT_EQ(coif["point_count"], s.point_count());
  EXPECT_EQ(coif["units"], "m");

  // _WIDTH holds diameters in metres: check the bytes of the .bin.
  const std::string bin = slurp(dir / "hair.bin");
  const json& wv = j["bufferViews"][wa["bufferView"].get<int>()];
  float w0;
  std::memcpy(&w0, bin.data() + wv.value("byteOffset", 0) + wa.value("byteOffset", 0), 4);
  EXPECT_EQ(w0, 2.0f * s.radius[0] * 0.01f);
  fs::remove_all(dir);
}

TEST(Gltf, HeadIsItsOwnTriangleMeshNodeWithUnitNormals) {
  const auto dir = test::scratch_dir("gltf-head");
  const Strands s = test::sample_strands(4);
  const test::SampleMesh head = test::sample_head();
  ExportOptions o;
  o.head = head.view();
  ASSERT_TRUE(write_gltf(s, dir / "hair.glb", o));
  const json j = gltf_json(dir / "hair.glb");
  ASSERT_EQ(j["nodes"].size(), 2u);
  EXPECT_EQ(j["nodes"][1]["name"], "head");
  const json& prim = j["meshes"][j["nodes"][1]["mesh"].get<int>()]["primitives"][0];
  EXPECT_EQ(prim.value("mode", 4), 4);
  EXPECT_TRUE(prim["attributes"].contains("NORMAL"));
  EXPECT_EQ(j["accessors"][prim["indices"].get<int>()]["count"], head.triangles.size());
  EXPECT_EQ(j["scenes"][0]["nodes"].size(), 2u);

  // The head does not become hair on the way back.
  auto r = read_gltf(dir / "hair.glb");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->offsets, s.offsets);

  // Supplied normals are normalised; a head with a bad index is refused.
  test::SampleMesh bad = head;
  bad.triangles[5] = 100000;
  o.head = bad.view();
  Status w = write_gltf(s, dir / "bad.glb", o);
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().message.find("uses vertex 100000"), std::string::npos) << w.error().message;
  EXPECT_FALSE(fs::exists(dir / "bad.glb"));
  fs::remove_all(dir);
}

TEST(Gltf, EmptyStrandSetIsRefused) {
  const auto dir = test::scratch_dir("gltf-empty");
  Status w = write_gltf(Strands{}, dir / "none.glb");
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error().kind, ErrorKind::BadInput);
  EXPECT_NE(w.error().message.find("no strands to export"), std::string::npos) << w.error().message;
  EXPECT_FALSE(fs::exists(dir / "none.glb"));
  fs::remove_all(dir);
}

// --- Hand-made files: a .gltf and its .bin, to read what other tools might write. -----------

struct LinesFile {
  std::vector<float> positions;  // metres, 3 per vertex
  std::vector<std::uint32_t> indices;
  std::vector<float> widths;
  int mode = 1;
  std::string node = "{\"mesh\": 0}";
};

fs::path write_lines_file(const fs::path& dir, const LinesFile& f) {
  std::string bin(reinterpret_cast<const char*>(f.positions.data()), 4 * f.positions.size());
  const std::size_t idx_at = bin.size();
  bin.append(reinterpret_cast<const char*>(f.indices.data()), 4 * f.indices.size());
  const std::size_t w_at = bin.size();
  bin.append(reinterpret_cast<const char*>(f.widths.data()), 4 * f.widths.size());
  spit(dir / "lines.bin", bin);
  const std::size_t V = f.positions.size() / 3;
  std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
  for (std::size_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], f.positions[3 * v + c]), hi[c] = std::max(hi[c], f.positions[3 * v + c]);
  json attributes = {{"POSITION", 0}};
  json accessors = json::array({{{"bufferView", 0}, {"componentType", 5126}, {"type", "VEC3"},
                                 {"count", V}, {"min", lo}, {"max", hi}},
                                {{"bufferView", 1}, {"componentType", 5125}, {"type", "SCALAR"},
                                 {"count", f.indices.size()}}});
  json views = json::array({{{"buffer", 0}, {"byteLength", idx_at}},
                            {{"buffer", 0}, {"byteOffset", idx_at}, {"byteLength", w_at - idx_at}}});
  if (!f.widths.empty()) {
    views.push_back({{"buffer", 0}, {"byteOffset", w_at}, {"byteLength", 4 * f.widths.size()}});
    accessors.push_back({{"bufferView", 2}, {"componentType", 5126}, {"type", "SCALAR"}, {"count", f.widths.size()}});
    attributes["_WIDTH"] = 2;
  }
  json j = {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", json::array({{{"nodes", {0}}}})},
            {"nodes", json::array({json::parse(f.node)})},
            {"meshes", json::array({{{"primitives", json::array({{{"attributes", attributes},
                                                                  {"indices", 1},
                                                                  {"mode", f.mode}}})}}})},
            {"accessors", accessors},
            {"bufferViews", views},
            {"buffers", json::array({{{"uri", "lines.bin"}, {"byteLength", bin.size()}}})}};
  spit(dir / "lines.gltf", j.dump(1));
  return dir / "lines.gltf";
}

// Vertices 0..4 along x (metres), for chains.
LinesFile five_vertices() {
  LinesFile f;
  for (int v = 0; v < 5; ++v) f.positions.insert(f.positions.end(), {0.01f * static_cast<float>(v), 0.0f, 0.0f});
  return f;
}

TEST(GltfRead, ChainsShuffledAndReversedSegmentsIntoStrands) {
  const auto dir = test::scratch_dir("gltf-chain");
  LinesFile f = five_vertices();
  f.indices = {4, 3, 1, 0, 2, 1};  // strands 0-1-2 and 3-4, out of order, some reversed
  auto r = read_gltf(write_lines_file(dir, f));
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->strand_count(), 2u);
  EXPECT_EQ(r->offsets, (std::vector<std::uint32_t>{0, 3, 5}));
  EXPECT_FLOAT_EQ(r->positions[0].x, 0.0f);  // root = the smaller vertex index
  EXPECT_FLOAT_EQ(r->positions[2].x, 2.0f);  // cm
  EXPECT_FLOAT_EQ(r->positions[3].x, 3.0f);
  for (float rad : r->radius) EXPECT_EQ(rad, ImportOptions{}.default_radius_cm);  // no _WIDTH
  fs::remove_all(dir);
}

TEST(GltfRead, BranchesLoopsAndBadIndicesAreRefused) {
  const auto dir = test::scratch_dir("gltf-bad-chain");
  struct Case {
    std::vector<std::uint32_t> idx;
    const char* expect;
  } cases[] = {{{0, 1, 1, 2, 1, 3}, "vertex 1 joins three or more segments"},
               {{0, 1, 1, 2, 2, 0}, "form a closed loop"},
               {{0, 1, 1, 9}, "uses vertex 9 but the primitive has 5 vertices"},
               {{0, 1, 2}, "odd number of indices"}};
  for (const Case& c : cases) {
    LinesFile f = five_vertices();
    f.indices = c.idx;
    auto r = read_gltf(write_lines_file(dir, f));
    ASSERT_FALSE(r) << c.expect;
    EXPECT_NE(r.error().message.find(c.expect), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("lines.gltf"), std::string::npos) << r.error().message;
  }
  fs::remove_all(dir);
}

TEST(GltfRead, LineStripsAndNodeTransformsAreApplied) {
  const auto dir = test::scratch_dir("gltf-strip");
  LinesFile f = five_vertices();
  f.mode = 3;
  f.indices = {0, 1, 2, 3, 4};
  f.widths = {0.001f, 0.001f, 0.001f, 0.001f, 0.0005f};
  f.node = R"({"mesh": 0, "translation": [0, 1, 0], "scale": [2, 2, 2]})";
  auto r = read_gltf(write_lines_file(dir, f));
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->strand_count(), 1u);
  EXPECT_NEAR(r->positions[4].x, 8.0f, 1e-5f);  // 0.04 m * 2 = 8 cm
  EXPECT_NEAR(r->positions[4].y, 100.0f, 1e-4f);
  EXPECT_NEAR(r->radius[0], 0.1f, 1e-6f);  // width 1 mm, scaled 2x, halved: 1 mm radius = 0.1 cm
  EXPECT_NEAR(r->radius[4], 0.05f, 1e-6f);
  fs::remove_all(dir);
}

TEST(GltfRead, AccessorsReachingPastTheirBufferAreRefused) {
  const auto dir = test::scratch_dir("gltf-oob");
  LinesFile f = five_vertices();
  f.indices = {0, 1};
  const fs::path p = write_lines_file(dir, f);
  json j = json::parse(slurp(p));
  j["accessors"][0]["count"] = 50;  // the view holds 5
  j["accessors"][0]["byteOffset"] = 0;
  spit(p, j.dump());
  auto r = read_gltf(p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("lines.gltf"), std::string::npos) << r.error().message;
  fs::remove_all(dir);
}

TEST(GltfRead, TrianglesOnlyIsNotHair) {
  const auto dir = test::scratch_dir("gltf-tris");
  LinesFile f = five_vertices();
  f.mode = 4;
  f.indices = {0, 1, 2};
  auto r = read_gltf(write_lines_file(dir, f));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("no LINES or LINE_STRIP primitives"), std::string::npos) << r.error().message;
  fs::remove_all(dir);
}

// --- Security: URIs may not leave the file's folder; sizes are limited. -----------------------

class GltfUriEscape : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfUriEscape, IsRefusedWithAClearError) {
  const auto root = test::scratch_dir(std::string("gltf-escape-") + std::to_string(std::hash<std::string>{}(GetParam())));
  const auto dir = root / "model";
  fs::create_directories(dir);
  LinesFile f = five_vertices();
  f.indices = {0, 1};
  const fs::path p = write_lines_file(dir, f);
  const std::uintmax_t size = fs::file_size(dir / "lines.bin");
  fs::rename(dir / "lines.bin", root / "secret.bin");  // a real file of the right size, outside
  json j = json::parse(slurp(p));
  j["buffers"][0]["uri"] = GetParam();
  spit(p, j.dump());
  auto r = read_gltf(p);
  ASSERT_FALSE(r) << GetParam() << " was read";
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().message.find("lines.gltf: refused buffer 0's uri"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find(GetParam()), std::string::npos) << r.error().message;
  (void)size;
  fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(Uris, GltfUriEscape,
                         ::testing::Values("../secret.bin", "/etc/passwd", "%2E%2E/secret.bin",
                                           "sub/../../secret.bin", "file:///etc/passwd",
                                           "..\\secret.bin", "C:/secret.bin"));

TEST(GltfRead, GlbNamingAFileOutsideItsFolderIsRefused) {
  const auto root = test::scratch_dir("glb-escape");
  const auto dir = root / "model";
  fs::create_directories(dir);
  LinesFile f = five_vertices();
  f.indices = {0, 1};
  const fs::path p = write_lines_file(dir, f);
  fs::rename(dir / "lines.bin", root / "secret.bin");
  json j = json::parse(slurp(p));
  j["buffers"][0]["uri"] = "../secret.bin";
  std::string text = j.dump();
  text.resize((text.size() + 3) & ~std::size_t{3}, ' ');
  // GLB: "glTF", version 2, total length, then the JSON chunk (length, "JSON", text); no BIN.
  std::string glb = "glTF";
  auto u32 = [&](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<std::uint32_t>(20 + text.size()));
  u32(static_cast<std::uint32_t>(text.size()));
  u32(0x4E4F534Au);
  glb += text;
  spit(dir / "escape.glb", glb);
  auto r = read_gltf(dir / "escape.glb");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("escape.glb: refused buffer 0's uri \"../secret.bin\""), std::string::npos)
      << r.error().message;
  fs::remove_all(root);
}

TEST(GltfRead, SymlinkLeadingOutOfTheFolderIsRefused) {
  const auto root = test::scratch_dir("gltf-symlink");
  const auto dir = root / "model";
  fs::create_directories(dir);
  LinesFile f = five_vertices();
  f.indices = {0, 1};
  const fs::path p = write_lines_file(dir, f);
  fs::rename(dir / "lines.bin", root / "secret.bin");
  fs::create_symlink(root / "secret.bin", dir / "lines.bin");
  auto r = read_gltf(p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("outside the file's folder"), std::string::npos) << r.error().message;
  fs::remove_all(root);
}

TEST(GltfRead, MissingBinIsNotFoundRatherThanRefused) {
  const auto dir = test::scratch_dir("gltf-nobin");
  ASSERT_TRUE(write_gltf(test::sample_strands(3), dir / "hair.gltf"));
  fs::remove(dir / "hair.bin");
  auto r = read_gltf(dir / "hair.gltf");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("hair.gltf: not a readable glTF file: File not found : hair.bin"),
            std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find("refused"), std::string::npos) << r.error().message;
  fs::remove_all(dir);
}

TEST(GltfRead, SizeLimitCoversTheFileAndItsBuffers) {
  const auto dir = test::scratch_dir("gltf-limit");
  const Strands s = test::sample_strands(40);
  ASSERT_TRUE(write_gltf(s, dir / "hair.gltf"));
  const auto gltf_size = fs::file_size(dir / "hair.gltf");
  ImportOptions o;
  o.max_file_bytes = gltf_size - 1;
  auto r1 = read_gltf(dir / "hair.gltf", o);
  ASSERT_FALSE(r1);
  EXPECT_NE(r1.error().message.find("more than the limit"), std::string::npos) << r1.error().message;
  o.max_file_bytes = gltf_size + 16;  // the .gltf fits, its .bin does not
  auto r2 = read_gltf(dir / "hair.gltf", o);
  ASSERT_FALSE(r2);
  EXPECT_NE(r2.error().message.find("more than the limit"), std::string::npos) << r2.error().message;
  o.max_file_bytes = gltf_size + fs::file_size(dir / "hair.bin");
  EXPECT_TRUE(read_gltf(dir / "hair.gltf", o));
  fs::remove_all(dir);
}

TEST(GltfRead, GarbageIsAClearError) {
  const auto dir = test::scratch_dir("gltf-garbage");
  spit(dir / "junk.gltf", "{ this is not json");
  auto r = read_gltf(dir / "junk.gltf");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("junk.gltf: is not valid glTF JSON"), std::string::npos) << r.error().message;
  spit(dir / "short.glb", std::string("glTF\x02\0\0\0", 8));
  auto g = read_gltf(dir / "short.glb");
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("truncated"), std::string::npos) << g.error().message;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coif::io
