#include "coif/surfaces/ply.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <gtest/gtest.h>

#include "temp_dir.h"

namespace coif::surfaces {
namespace {

GuideSurface quad(double z, std::string name) {
  GuideSurface s;
  s.name = std::move(name);
  s.vertices = {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}};
  s.flow = {{0, -1, 0}, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  return s;
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Ply, AsciiHoldsEveryVertexFlowAndOffsetFace) {
  test::TempDir dir;
  const std::vector<GuideSurface> s{quad(0, "surfaces[0]"), quad(2, "templates[0] (mohawk)")};
  ASSERT_TRUE(write_surfaces_ply(s, dir / "s.ply", PlyEncoding::Ascii));
  std::istringstream in(read_all(dir / "s.ply"));
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line) && line != "end_header") header.push_back(line);
  EXPECT_EQ(header[1], "format ascii 1.0");
  EXPECT_NE(std::find(header.begin(), header.end(), "element vertex 8"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "element face 4"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "property float flow_x"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "comment surface 1: templates[0] (mohawk)"),
            header.end());
  for (int v = 0; v < 8; ++v) {
    double x, y, z, fx, fy, fz;
    int surface;
    in >> x >> y >> z >> fx >> fy >> fz >> surface;
    const auto& src = s[v / 4];
    EXPECT_DOUBLE_EQ(z, src.vertices[v % 4].z);
    EXPECT_DOUBLE_EQ(fx, src.flow[v % 4].x);
    EXPECT_DOUBLE_EQ(fy, src.flow[v % 4].y);
    EXPECT_EQ(surface, v / 4);
  }
  int n, a, b, c;
  for (int f = 0; f < 4; ++f) {
    in >> n >> a >> b >> c;
    EXPECT_EQ(n, 3);
    const auto& t = s[f / 2].triangles[f % 2];
    EXPECT_EQ(a, t.x + 4 * (f / 2));
    EXPECT_EQ(c, t.z + 4 * (f / 2));
  }
}

TEST(Ply, BinaryIsLittleEndianAndReadableByOpenMesh) {
  test::TempDir dir;
  const std::vector<GuideSurface> s{quad(0, "a"), quad(3, "b")};
  ASSERT_TRUE(write_surfaces_ply(s, dir / "s.ply"));
  const std::string bytes = read_all(dir / "s.ply");
  const std::size_t body = bytes.find("end_header\n") + 11;
  ASSERT_NE(body, std::string::npos);
  EXPECT_EQ(bytes.size(), body + 8 * (6 * 4 + 4) + 4 * (1 + 3 * 4));
  float z5;
  std::memcpy(&z5, bytes.data() + body + 5 * 28 + 8, 4);
  EXPECT_FLOAT_EQ(z5, 3.0f);
  // An independent reader agrees on the geometry.
  head::TriMesh mesh;
  OpenMesh::IO::Options opt;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, (dir / "s.ply").string(), opt));
  EXPECT_EQ(mesh.n_vertices(), 8u);
  EXPECT_EQ(mesh.n_faces(), 4u);
  EXPECT_DOUBLE_EQ(mesh.point(head::TriMesh::VertexHandle(6))[2], 3.0);
}

TEST(Ply, RefusesBrokenSurfacesAndMissingFolders) {
  test::TempDir dir;
  auto bad = quad(0, "surfaces[2]");
  bad.vertices[1].x = std::nan("");
  const std::vector<GuideSurface> s{bad};
  auto r = write_surfaces_ply(s, dir / "s.ply");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("surfaces[2]"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "s.ply"));
  const std::vector<GuideSurface> ok{quad(0, "a")};
  EXPECT_FALSE(write_surfaces_ply(ok, dir / "no" / "s.ply"));
}

}  // namespace
}  // namespace coif::surfaces
