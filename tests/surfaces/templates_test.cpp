#include "coif/surfaces/templates.h"

#include <fstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "temp_dir.h"

namespace coif::surfaces {
namespace {

using glm::dvec3;

TemplateDefinition builtin(const std::string& name) {
  auto d = default_template_library().find(name);
  EXPECT_TRUE(d) << d.error().message;
  return d ? *d : TemplateDefinition{};
}

TEST(Templates, TheLibraryHasThePapersTemplates) {
  const auto names = default_template_library().names();
  for (const char* n : {"medium_straight", "mohawk", "blunt_bang", "side_swept_bang", "ponytail",
                        "long_straight"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& n : names) {
    const auto def = builtin(n);
    EXPECT_EQ(def.name, n);
    EXPECT_FALSE(def.description.empty()) << n;
    auto s = generate_template(def, {}, "templates[0]");
    ASSERT_TRUE(s) << n << ": " << s.error().message;
    ASSERT_TRUE(check_surface(*s)) << n;
    EXPECT_EQ(s->vertices.size(), std::size_t(s->rows) * s->columns) << n;
    EXPECT_GT(s->triangles.size(), 0u) << n;
    // Flow follows the rows from root to tip.
    for (int r = 0; r + 1 < s->rows; ++r)
      for (int c = 0; c < s->columns; ++c) {
        const dvec3 along = s->vertices[(r + 1) * s->columns + c] - s->vertices[r * s->columns + c];
        if (glm::length(along) > 1e-9) {
          ASSERT_GT(glm::dot(glm::normalize(along), s->flow[r * s->columns + c]), 0.9)
              << n << " row " << r << " column " << c;
        }
      }
  }
}

TEST(Templates, FlowsHaveEachShapesMeaning) {
  auto medium = generate_template(builtin("medium_straight"));
  ASSERT_TRUE(medium);
  for (const auto& f : medium->flow) EXPECT_LT(f.y, 0);  // down the meridians
  auto mohawk = generate_template(builtin("mohawk"));
  ASSERT_TRUE(mohawk);
  const dvec3 centre{0, 0, -0.5};
  for (std::size_t i = 0; i < mohawk->vertices.size(); ++i) {
    EXPECT_NEAR(mohawk->vertices[i].x, 0, 1e-12);  // a vertical plane
    EXPECT_NEAR(glm::dot(glm::normalize(mohawk->vertices[i] - centre), mohawk->flow[i]), 1, 1e-6);
  }
  for (const char* bang : {"blunt_bang", "long_straight"}) {
    auto s = generate_template(builtin(bang));
    ASSERT_TRUE(s);
    for (int c = 0; c < s->columns; ++c)  // tips below roots
      EXPECT_LT(s->vertices[(s->rows - 1) * s->columns + c].y, s->vertices[c].y);
  }
  auto side = generate_template(builtin("side_swept_bang"));
  ASSERT_TRUE(side);
  // Swept towards +x: the tips sit further to the subject's left than the roots.
  double sweep = 0;
  for (int c = 0; c < side->columns; ++c)
    sweep += side->vertices[(side->rows - 1) * side->columns + c].x - side->vertices[c].x;
  EXPECT_GT(sweep, 0);
  auto tail = generate_template(builtin("ponytail"));
  ASSERT_TRUE(tail);
  EXPECT_LT(tail->vertices.back().y, tail->vertices.front().y - 15);  // hangs down
}

TEST(Templates, PlacementAppliesTheTransform) {
  const auto def = builtin("mohawk");
  auto plain = generate_template(def);
  ASSERT_TRUE(plain);
  project::Template t;
  t.name = "mohawk";
  t.transform.translate = {1, 2, 3};
  t.transform.rotate = {0, 90, 0};
  t.transform.scale = {1, 1, 1};
  auto placed = place_template(def, t, "templates[0]");
  ASSERT_TRUE(placed) << placed.error().message;
  // Rotating 90 degrees about +y maps +z to +x: the plane x = 0 becomes z = 3 after translation.
  for (std::size_t i = 0; i < plain->vertices.size(); ++i) {
    const dvec3 p = plain->vertices[i];
    const dvec3 expect = dvec3{p.z, p.y, -p.x} + dvec3{1, 2, 3};
    EXPECT_NEAR(glm::length(placed->vertices[i] - expect), 0, 1e-9);
    const dvec3 f = plain->flow[i];
    EXPECT_NEAR(glm::length(placed->flow[i] - dvec3{f.z, f.y, -f.x}), 0, 1e-9);
  }
  // Non-uniform scale: flows stay unit and tangent to the scaled rows.
  t.transform = {};
  t.transform.scale = {1, 2, 0.5};
  auto scaled = place_template(builtin("medium_straight"), t);
  ASSERT_TRUE(scaled);
  ASSERT_TRUE(check_surface(*scaled));
  const int C = scaled->columns;
  for (int r = 1; r + 1 < scaled->rows; ++r)
    for (int c = 0; c < C; ++c) {
      const dvec3 along = glm::normalize(scaled->vertices[(r + 1) * C + c] - scaled->vertices[(r - 1) * C + c]);
      EXPECT_GT(glm::dot(along, scaled->flow[r * C + c]), 0.99);
    }
  t.transform.scale = {1, 0, 1};
  EXPECT_FALSE(place_template(builtin("mohawk"), t));
}

TEST(Templates, ProjectParamsOverrideTheFilesAndAreChecked) {
  const auto def = builtin("mohawk");
  auto s = generate_template(def, {{"rows", 5.0}, {"columns", 7.0}});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->vertices.size(), 35u);
  auto unknown = generate_template(def, {{"height", 3.0}}, "templates[4]");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("templates[4].params.height"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("radius"), std::string::npos);  // lists the real ones
  auto type = generate_template(def, {{"radius", 3.0}});
  ASSERT_FALSE(type);
  EXPECT_NE(type.error().message.find("array of 2 numbers"), std::string::npos);
  auto len = generate_template(def, {{"radius", std::vector<double>{1, 2, 3}}});
  EXPECT_FALSE(len);
  auto range = generate_template(def, {{"radius", std::vector<double>{5, 2}}});
  ASSERT_FALSE(range);
  EXPECT_NE(range.error().message.find("inner < outer"), std::string::npos);
  auto rows = generate_template(def, {{"rows", 1.0}});
  EXPECT_FALSE(rows);
  auto radii = generate_template(builtin("medium_straight"),
                                 {{"radii", std::vector<double>{-1, 2, 3}}});
  EXPECT_FALSE(radii);
}

TEST(Templates, UnknownNamesAndBadFilesAreReported) {
  auto missing = default_template_library().find("beehive");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::NotFound);
  EXPECT_NE(missing.error().message.find("mohawk"), std::string::npos);
  EXPECT_FALSE(default_template_library().find("../templates/mohawk"));
  EXPECT_FALSE(parse_template("{", "t.json"));
  EXPECT_FALSE(parse_template(R"({"format": "coif-project", "version": "1.0"})", "t.json"));
  auto gen = parse_template(
      R"({"format": "coif-template", "version": "1.0", "name": "x", "generator": "torus"})",
      "t.json");
  ASSERT_TRUE(gen);
  auto g = generate_template(*gen, {}, "templates[0]");
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("torus"), std::string::npos);
  EXPECT_FALSE(parse_template(R"({"format": "coif-template", "version": "2.0", "name": "x",
                                  "generator": "plane"})", "t.json"));
}

TEST(Templates, ASavedSurfaceLoadsBackAsAMeshTemplate) {
  test::TempDir dir;
  auto s = generate_template(builtin("side_swept_bang"));
  ASSERT_TRUE(s);
  ASSERT_TRUE(save_template(*s, "my_bang", "test", dir / "my_bang.json"));
  // The project's own templates/ folder is searched first.
  std::filesystem::create_directories(dir / "templates");
  std::filesystem::rename(dir / "my_bang.json", dir / "templates" / "my_bang.json");
  auto def = default_template_library(dir.path()).find("my_bang");
  ASSERT_TRUE(def) << def.error().message;
  EXPECT_EQ(def->generator, "mesh");
  auto back = generate_template(*def);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->vertices.size(), s->vertices.size());
  ASSERT_EQ(back->triangles, s->triangles);
  for (std::size_t i = 0; i < s->vertices.size(); ++i) {
    EXPECT_NEAR(glm::length(back->vertices[i] - s->vertices[i]), 0, 1e-12);
    EXPECT_NEAR(glm::length(back->flow[i] - s->flow[i]), 0, 1e-12);
  }
  GuideSurface broken = *s;
  broken.flow.pop_back();
  EXPECT_FALSE(save_template(broken, "b", "", dir / "b.json"));
}

TEST(Templates, TriMeshRoundTripKeepsTheFlow) {
  auto s = generate_template(builtin("ponytail"));
  ASSERT_TRUE(s);
  int dropped = -1;
  const auto mesh = to_trimesh(*s, &dropped);
  EXPECT_EQ(dropped, 0);
  EXPECT_EQ(mesh.n_vertices(), s->vertices.size());
  auto back = from_trimesh(mesh, "x");
  ASSERT_TRUE(back);
  for (std::size_t i = 0; i < s->flow.size(); ++i)
    EXPECT_NEAR(glm::length(back->flow[i] - s->flow[i]), 0, 1e-15);
  EXPECT_FALSE(from_trimesh(head::TriMesh{}, "empty"));
}

}  // namespace
}  // namespace coif::surfaces
