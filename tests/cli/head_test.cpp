// `coif head --scalp --hairline --uv-image`: the files an artist paints length and density maps
// with. Checked by their own geometry: the scalp's triangles add up to the scalp area coif
// reports, its boundary is exactly the hairline loop, every uv lies in the map's square (u up
// to 2 across the seam) and the layout image has the asked size and is not blank.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "coif/imaging/image.h"
#include "run_command.h"

namespace coif::test {
namespace {

namespace fs = std::filesystem;

struct Obj {
  std::vector<glm::dvec3> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::array<int, 3>> f;       // vertex indices, 0-based
  std::vector<std::array<int, 3>> f_vt;    // texcoord indices, 0-based
  std::vector<int> line;                   // one `l` element, 0-based
};

Obj read_obj(const fs::path& path) {
  Obj o;
  std::ifstream in(path);
  for (std::string s; std::getline(in, s);) {
    std::istringstream ls(s);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      glm::dvec3 p;
      ls >> p.x >> p.y >> p.z;
      o.v.push_back(p);
    } else if (tag == "vt") {
      std::array<double, 2> t{};
      ls >> t[0] >> t[1];
      o.vt.push_back(t);
    } else if (tag == "f") {
      std::array<int, 3> a{}, b{};
      for (int k = 0; k < 3; ++k) {
        std::string c;
        ls >> c;
        int vi = 0, ti = 0, ni = 0;
        std::sscanf(c.c_str(), "%d/%d/%d", &vi, &ti, &ni);
        a[std::size_t(k)] = vi - 1;
        b[std::size_t(k)] = ti - 1;
      }
      o.f.push_back(a);
      o.f_vt.push_back(b);
    } else if (tag == "l") {
      for (int i; ls >> i;) o.line.push_back(i - 1);
    }
  }
  return o;
}

TEST(CliHead, WritesTheScalpHairlineAndUvLayout) {
  const fs::path dir = fs::temp_directory_path() / ("coif-cli-head-maps-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const CommandResult r = run_coif({"head", "--out", (dir / "head.obj").string(), "--scalp", (dir / "scalp.obj").string(),
                                    "--hairline", (dir / "hairline.obj").string(), "--uv-image",
                                    (dir / "uv.png").string(), "--uv-size", "256"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("scalp ([0-9]+) cm\\^2"))) << r.out;
  const double reported_area = std::stod(m[1]);

  const Obj scalp = read_obj(dir / "scalp.obj");
  ASSERT_GT(scalp.f.size(), 100u);
  double area = 0.0;
  std::map<std::pair<int, int>, int> edges;
  for (std::size_t t = 0; t < scalp.f.size(); ++t) {
    const auto& f = scalp.f[t];
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(f[std::size_t(k)] >= 0 && f[std::size_t(k)] < int(scalp.v.size()));
    area += 0.5 * glm::length(glm::cross(scalp.v[std::size_t(f[1])] - scalp.v[std::size_t(f[0])],
                                         scalp.v[std::size_t(f[2])] - scalp.v[std::size_t(f[0])]));
    for (int k = 0; k < 3; ++k) {
      const int a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
      ++edges[{std::min(a, b), std::max(a, b)}];
      const auto& uv = scalp.vt[std::size_t(scalp.f_vt[t][std::size_t(k)])];
      // u in [0, 2) (seam triangles carry u + 1), t = 1 - v in [0, 1] (on the scalp v <= 1).
      EXPECT_GE(uv[0], 0.0);
      EXPECT_LT(uv[0], 2.0);
      EXPECT_GE(uv[1], -1e-6);
      EXPECT_LE(uv[1], 1.0 + 1e-6);
    }
    // Away from the crown (where every azimuth meets) no triangle spans more than a small part
    // of the map: the seam is unwrapped.
    double lo = 9, hi = -9, vmin = 9;
    for (int k = 0; k < 3; ++k) {
      const auto& uv = scalp.vt[std::size_t(scalp.f_vt[t][std::size_t(k)])];
      lo = std::min(lo, uv[0]);
      hi = std::max(hi, uv[0]);
      vmin = std::min(vmin, 1.0 - uv[1]);
    }
    if (vmin > 0.15) EXPECT_LT(hi - lo, 0.1) << "triangle " << t << " spans the seam";
  }
  EXPECT_NEAR(area, reported_area, 1.0) << "the scalp file is the whole scalp";

  // The scalp's boundary edges (used by one triangle) are the hairline's points, one loop.
  const Obj hairline = read_obj(dir / "hairline.obj");
  ASSERT_GE(hairline.v.size(), 20u);
  ASSERT_EQ(hairline.line.size(), hairline.v.size() + 1);
  EXPECT_EQ(hairline.line.front(), hairline.line.back()) << "closed loop";
  std::size_t boundary = 0;
  std::set<int> boundary_vertices;
  for (const auto& [e, n] : edges)
    if (n == 1) {
      ++boundary;
      boundary_vertices.insert(e.first);
      boundary_vertices.insert(e.second);
    }
  EXPECT_EQ(boundary, hairline.v.size());
  for (const glm::dvec3& p : hairline.v) {
    double best = 1e9;
    for (int b : boundary_vertices) best = std::min(best, glm::length(scalp.v[std::size_t(b)] - p));
    EXPECT_LT(best, 1e-4) << "hairline point off the scalp's boundary";
  }

  auto image = imaging::load_image(dir / "uv.png");
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->width, 256);
  EXPECT_EQ(image->height, 256);
  float lo = 1, hi = 0;
  for (float p : image->pixels) {
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  EXPECT_GT(hi - lo, 0.5f) << "the layout is drawn";
  fs::remove_all(dir);
}

TEST(CliHead, RefusesWrongFormatsNamingTheOption) {
  const fs::path dir = fs::temp_directory_path() / ("coif-cli-head-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CommandResult r = run_coif({"head", "--out", (dir / "h.obj").string(), "--scalp", (dir / "s.ply").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--scalp"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".obj"), std::string::npos) << r.err;
  r = run_coif({"head", "--out", (dir / "h.obj").string(), "--uv-image", (dir / "uv.txt").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--uv-image"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "h.obj")) << "nothing written before the options are checked";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coif::test
