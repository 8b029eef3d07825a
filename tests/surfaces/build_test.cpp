#include "coif/surfaces/build.h"
#include "support/canonical_head_cache.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "coif/imaging/image.h"
#include "coif/project/project_io.h"
#include "coif/surfaces/surfaces_command.h"
#include "temp_dir.h"

namespace coif::surfaces {
namespace {

const head::HeadModel& canonical_head() {
  static const head::HeadModel* model = [] {
    auto h = coif::test::make_cached_canonical_head();
    if (!h) std::abort();
    return new head::HeadModel(std::move(*h));
  }();
  return *model;
}

// A front view at 0.05 cm/px (pixel (256, 256) = head-view (0, 5)) with three Catmull-Rom
// strokes running down over the forehead, woven into one surface, plus a placed mohawk.
project::Document make_doc() {
  project::Document doc;
  project::View v;
  v.photo = "front.png";
  v.alignment.scale = 0.05;
  v.alignment.translation = {-12.8, 17.8};
  for (double x : {196.0, 256.0, 316.0}) {
    project::Stroke s;
    s.kind = project::SplineKind::CatmullRom;
    s.snap = false;
    for (double y : {180.0, 210.0, 240.0, 270.0}) s.points.push_back({x + 0.05 * (y - 180), y});
    v.strokes.push_back(s);
  }
  doc.views.push_back(v);
  project::Surface surf;
  surf.strokes = {{0, 0, {}}, {0, 1, {}}, {0, 2, {}}};
  surf.samples = 10;
  doc.surfaces.push_back(surf);
  project::Template t;
  t.name = "mohawk";
  t.transform.translate = {0, 1, 0};
  doc.templates.push_back(t);
  return doc;
}

TEST(Build, SketchedSurfacesThenTemplates) {
  const auto doc = make_doc();
  auto s = build_guide_surfaces(doc, canonical_head());
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->size(), 2u);
  EXPECT_EQ((*s)[0].name, "surfaces[0]");
  EXPECT_EQ((*s)[1].name, "templates[0] (mohawk)");
  for (const auto& g : *s) ASSERT_TRUE(check_surface(g)) << g.name;
  // The woven surface lies on the hair layer over the forehead: 1 cm from the head along the
  // strokes (columns 0 and last; exactly at the control points, lift_test.cpp), never inside it, and its flow runs down like the strokes.
  const auto& w = (*s)[0];
  EXPECT_EQ(w.rows, 10);
  for (int j = 0; j < w.rows; ++j)
    for (int c : {0, w.columns - 1}) {
      const auto p = w.vertices[j * w.columns + c];
      EXPECT_NEAR(canonical_head().closest(p).distance, 1.0, 0.25) << j << " " << c;
    }
  for (const auto& p : w.vertices) EXPECT_FALSE(canonical_head().inside(p));
  for (const auto& f : w.flow) EXPECT_LT(f.y, -0.5);
  // The template's translation is applied.
  auto plain = generate_template(*default_template_library().find("mohawk"));
  ASSERT_TRUE(plain);
  EXPECT_NEAR(glm::length((*s)[1].vertices[3] - (plain->vertices[3] + glm::dvec3(0, 1, 0))), 0,
              1e-12);
}

TEST(Build, ErrorsNameTheDocumentPath) {
  auto doc = make_doc();
  doc.templates[0].name = "beehive";
  auto r = build_guide_surfaces(doc, canonical_head());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("templates[0].name"), std::string::npos);
  doc = make_doc();
  doc.surfaces[0].strokes[2].stroke = 7;
  r = build_guide_surfaces(doc, canonical_head());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("surfaces[0].strokes[2]"), std::string::npos);
  doc = make_doc();
  doc.surfaces[0].strokes[1] = doc.surfaces[0].strokes[0];
  doc.surfaces[0].strokes.resize(2);
  r = build_guide_surfaces(doc, canonical_head());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("coincide"), std::string::npos);
  doc = make_doc();
  doc.templates[0].params["rows"] = std::string("many");
  r = build_guide_surfaces(doc, canonical_head());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("templates[0].params.rows"), std::string::npos);
}

TEST(Build, SurfacesCommandWritesPlyAndATemplate) {
  test::TempDir dir;
  auto doc = make_doc();
  doc.base_dir = dir.path();
  ASSERT_TRUE(imaging::write_image(imaging::make_image(512, 512, 3), dir / "front.png"));
  ASSERT_TRUE(project::save_project(doc, dir / "hair.coif"));
  SurfacesCommandArgs args;
  args.project = dir / "hair.coif";
  args.out = dir / "surfaces.ply";
  args.save_template = dir / "forehead.json";
  auto r = run_surfaces_command(args);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->surfaces, 2u);
  EXPECT_TRUE(std::filesystem::exists(args.out));
  auto t = read_template_file(*args.save_template);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->name, "forehead");
  EXPECT_TRUE(generate_template(*t));
  args.template_surface = 5;
  EXPECT_FALSE(run_surfaces_command(args));
  args.template_surface = 0;
  args.out = dir / "nowhere" / "s.ply";
  auto missing = run_surfaces_command(args);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("--out"), std::string::npos);
}

}  // namespace
}  // namespace coif::surfaces
