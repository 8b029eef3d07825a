#include "coif/head/mesh_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "coif/head/head_model.h"
#include "coif/head/mesh_check.h"
#include "test_support.h"

namespace coif::head {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("coif_head_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

// A cube as 12 triangles; `skip` leaves out that many to open it.
std::string cube_obj(int skip = 0, const std::string& first_vertex = "v 0 0 0") {
  std::string s = first_vertex + "\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  const char* faces[12] = {"1 3 2", "1 4 3", "5 6 7", "5 7 8", "1 2 6", "1 6 5",
                           "2 3 7", "2 7 6", "3 4 8", "3 8 7", "4 1 5", "4 5 8"};
  for (int i = skip; i < 12; ++i) s += std::string("f ") + faces[i] + "\n";
  return s;
}

std::string error_of(const fs::path& p) {
  auto r = read_mesh(p);
  return r ? std::string("(no error)") : r.error().message;
}

TEST_F(MeshFiles, ClosedCubeLoads) {
  auto r = read_mesh(write("cube.obj", cube_obj()));
  ASSERT_TRUE(r) << r.error().message;
  const MeshCheck c = check_mesh(r->mesh);
  EXPECT_EQ(c.boundary_edges, 0u);
  EXPECT_EQ(c.euler_characteristic, 2);
  EXPECT_NEAR(c.signed_volume, 1.0, 1e-12);
}

TEST_F(MeshFiles, OpenMeshIsRefusedWithHowToFix) {
  const std::string e = error_of(write("head.obj", cube_obj(2)));
  EXPECT_THAT(e, HasSubstr("head.obj: the mesh has 4 boundary edges (it is open)"));
  EXPECT_THAT(e, HasSubstr("Non Manifold then Face > Fill"));
}

TEST_F(MeshFiles, ThreeFacesOnOneEdgeAreNonManifold) {
  const std::string e = error_of(write("fin.obj",
                                       "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                                       "f 1 2 3\nf 2 1 4\nf 1 2 5\n"));
  EXPECT_THAT(e, HasSubstr("fin.obj: the mesh is not manifold (1 faces on complex edges"));
}

TEST_F(MeshFiles, EmptyMissingUnsupportedFacelessAndNaN) {
  EXPECT_THAT(error_of(write("empty.obj", "")), HasSubstr("empty.obj: the file is empty"));
  auto missing = read_mesh(dir_ / "missing.ply");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::NotFound);
  EXPECT_THAT(missing.error().message, HasSubstr("missing.ply: the mesh file does not exist"));
  EXPECT_THAT(error_of(write("head.fbx", cube_obj())), HasSubstr("head.fbx: unsupported mesh format '.fbx'"));
  EXPECT_THAT(error_of(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), HasSubstr("points.obj: the mesh has no faces"));
  EXPECT_THAT(error_of(write("nan.obj", cube_obj(0, "v nan 0 0"))), HasSubstr("nan.obj: line 1: the vertex 'v nan 0 0' has NaN or infinite coordinates"));
}

TEST_F(MeshFiles, WritesEveryFormatAtomicallyAndReadsItBack) {
  const TriMesh& mesh = testing::canonical_model().mesh();
  for (const char* name : {"head.obj", "head.ply", "head.off", "head.stl"}) {
    const fs::path p = dir_ / name;
    ASSERT_TRUE(write_mesh(mesh, p)) << name;
    auto back = read_mesh(p);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->mesh.n_faces(), mesh.n_faces()) << name;
    EXPECT_EQ(back->mesh.n_vertices(), mesh.n_vertices()) << name;
  }
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().front() == '.', false) << "temp file left: " << e.path();
    ++files;
  }
  EXPECT_EQ(files, 4);
  auto bad_ext = write_mesh(mesh, dir_ / "head.fbx");
  ASSERT_FALSE(bad_ext);
  EXPECT_THAT(bad_ext.error().message, HasSubstr("unsupported mesh format"));
  auto no_dir = write_mesh(mesh, dir_ / "no" / "such" / "head.obj");
  ASSERT_FALSE(no_dir);
  EXPECT_THAT(no_dir.error().message, HasSubstr("does not exist"));
}

// A closed UV sphere (radius r, centred at c) as OBJ; with `uv`, per-corner vt with
// v = 1 - polar/pi (so the top cap is v near 1) and u = longitude / 2pi (seam duplicated in vt
// only, so the surface stays closed).
std::string sphere_obj(double r, glm::dvec3 c, bool uv, int rings = 40, int segments = 64) {
  std::string s;
  auto vtx = [&](double polar, double lon) {
    s += "v " + std::to_string(c.x + r * std::sin(polar) * std::sin(lon)) + " " +
         std::to_string(c.y + r * std::cos(polar)) + " " +
         std::to_string(c.z + r * std::sin(polar) * std::cos(lon)) + "\n";
  };
  const double pi = std::numbers::pi;
  vtx(0, 0);  // 1: north pole
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) vtx(pi * i / rings, 2 * pi * j / segments);
  vtx(pi, 0);  // south pole
  const int south = 2 + (rings - 1) * segments;
  if (uv)
    for (int i = 0; i <= rings; ++i)
      for (int j = 0; j <= segments; ++j)
        s += "vt " + std::to_string(double(j) / segments) + " " + std::to_string(1.0 - double(i) / rings) + "\n";
  auto V = [&](int i, int j) { return i == 0 ? 1 : i == rings ? south : 2 + (i - 1) * segments + (j % segments); };
  auto T = [&](int i, int j) { return 1 + i * (segments + 1) + j; };
  auto corner = [&](int i, int j) {
    return uv ? std::to_string(V(i, j)) + "/" + std::to_string(T(i, j)) : std::to_string(V(i, j));
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      // Counter-clockwise seen from outside.
      if (i > 0) s += "f " + corner(i, j) + " " + corner(i + 1, j) + " " + corner(i, j + 1) + "\n";
      if (i < rings - 1) s += "f " + corner(i, j + 1) + " " + corner(i + 1, j) + " " + corner(i + 1, j + 1) + "\n";
    }
  return s;
}

void expect_usable_scalp(const HeadModel& m, double expected_area) {
  EXPECT_NEAR(m.scalp_area() / expected_area, 1.0, 0.02);
  for (int i = 0; i < 400; ++i) {
    const glm::dvec2 uv((i % 20 + 0.5) / 20, (i / 20 + 0.5) / 20);
    const auto s = m.uv_to_scalp(uv);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(m.face_part(s->face), BodyPart::Scalp);
  }
  EXPECT_EQ(m.part_near(m.scalp_center() + glm::dvec3(0, 20, 0)), BodyPart::Scalp);
  EXPECT_NE(m.part_near(m.scalp_center() + glm::dvec3(0, -20, 0)), BodyPart::Scalp);
}

TEST_F(MeshFiles, UserMeshWithScalpByUvRange) {
  const double r = 9.0, pi = std::numbers::pi;
  const fs::path p = write("ball.obj", sphere_obj(r, {0, 1, 0}, true));
  ScalpSpec spec;
  spec.uv_range = glm::dvec4(0.0, 0.6 - 1e-9, 1.0, 1.0);  // polar angle up to 0.4 pi
  auto m = HeadModel::load(p, spec);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_NEAR(glm::length(m->scalp_center() - glm::dvec3(0, 1, 0)), 0.0, 0.05);
  expect_usable_scalp(*m, 2 * pi * r * r * (1 - std::cos(0.4 * pi)));
}

TEST_F(MeshFiles, UserMeshWithScalpByVertices) {
  const double r = 9.0, pi = std::numbers::pi;
  const fs::path p = write("ball.obj", sphere_obj(r, {0, 1, 0}, false));
  auto file = read_mesh(p);
  ASSERT_TRUE(file);
  ScalpSpec spec;
  for (auto v : file->mesh.vertices())
    if (file->mesh.point(v)[1] - 1.0 > r * std::cos(0.4 * pi) - 1e-6) spec.vertices.push_back(v.idx());
  auto m = HeadModel::load(p, spec);
  ASSERT_TRUE(m) << m.error().message;
  expect_usable_scalp(*m, 2 * pi * r * r * (1 - std::cos(0.4 * pi)));
}

TEST_F(MeshFiles, BadScalpSpecsAreExplained) {
  const fs::path plain = write("plain.obj", sphere_obj(9, {0, 1, 0}, false, 12, 16));
  ScalpSpec by_uv;
  by_uv.uv_range = glm::dvec4(0, 0.5, 1, 1);
  auto no_uv = HeadModel::load(plain, by_uv);
  ASSERT_FALSE(no_uv);
  EXPECT_THAT(no_uv.error().message, HasSubstr("plain.obj: the mesh has no texture coordinates"));
  // STL cannot carry texture coordinates at all; OpenMesh's reader must not make zeros of them.
  auto plain_mesh = read_mesh(plain);
  ASSERT_TRUE(plain_mesh);
  ASSERT_TRUE(write_mesh(plain_mesh->mesh, dir_ / "plain.stl"));
  auto stl_uv = HeadModel::load(dir_ / "plain.stl", by_uv);
  ASSERT_FALSE(stl_uv);
  EXPECT_THAT(stl_uv.error().message, HasSubstr("plain.stl: the mesh has no texture coordinates"));
  ScalpSpec out_of_range;
  out_of_range.vertices = {0, 1, 100000};
  auto bad_index = HeadModel::load(plain, out_of_range);
  ASSERT_FALSE(bad_index);
  EXPECT_THAT(bad_index.error().message, HasSubstr("scalp vertex 100000 does not exist"));
  auto none = HeadModel::load(plain, ScalpSpec{});
  ASSERT_FALSE(none);
  EXPECT_THAT(none.error().message, HasSubstr("no scalp given"));
  auto open = HeadModel::load(write("open.obj", cube_obj(1)), out_of_range);
  ASSERT_FALSE(open);
  EXPECT_THAT(open.error().message, HasSubstr("open.obj: the mesh has 3 boundary edges"));
}

}  // namespace
}  // namespace coif::head
