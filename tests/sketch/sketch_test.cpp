#include "coif/sketch/sketch.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "coif/imaging/synthetic_hair.h"
#include "coif/project/project_io.h"
#include "coif/sketch/overlay.h"
#include "coif/sketch/splines_command.h"
#include "head_fixture.h"
#include "temp_dir.h"

namespace coif::sketch {
namespace {

constexpr float kAngle = 1.1f;  // strands run down-right, 63 degrees below the horizontal

// A project with one front photo of straight synthetic hair, 0.05 cm per pixel, pixel
// (256, 256) at head-view (0, 5), and one snapping Hermite stroke drawn roughly along the hair.
project::Document make_project(const test::TempDir& dir) {
  imaging::SyntheticHairParams hp;
  hp.angle = kAngle;
  auto hair = imaging::generate_synthetic_hair(hp);
  EXPECT_TRUE(hair) << hair.error().message;
  EXPECT_TRUE(imaging::write_image(hair->image, dir / "front.png"));
  project::Document doc;
  doc.base_dir = dir.path();
  project::View v;
  v.photo = "front.png";
  v.alignment.scale = 0.05;
  v.alignment.translation = {-12.8, 17.8};
  project::Stroke s;
  const glm::dvec2 d{std::cos(kAngle), std::sin(kAngle)}, n{-d.y, d.x};
  const double jitter[] = {0, 5, -6, 4, 0};
  for (int i = 0; i < 5; ++i) s.points.push_back(glm::dvec2{180, 100} + 60.0 * i * d + jitter[i] * n);
  v.strokes.push_back(s);
  doc.views.push_back(v);
  return doc;
}

TEST(Sketch, BuildsAlignedSnappedAndLiftedStrokes) {
  test::TempDir dir;
  const auto doc = make_project(dir);
  auto fields = compute_view_fields(doc);
  ASSERT_TRUE(fields) << fields.error().message;
  ASSERT_EQ(fields->size(), 1u);
  ASSERT_FALSE((*fields)[0].empty());
  auto sk = build_sketch(doc, test::canonical_head(), *fields);
  ASSERT_TRUE(sk) << sk.error().message;
  const SketchedStroke& s = sk->views[0].strokes[0];
  // Snapping moved the jittered interior points onto the line through the end points (the
  // field of straight hair has straight streamlines), and left the ends alone.
  const glm::dvec2 a = s.photo.control.front(), b = s.photo.control.back();
  const glm::dvec2 u = glm::normalize(b - a), nrm{-u.y, u.x};
  EXPECT_EQ(a, doc.views[0].strokes[0].points.front());
  double before = 0, after = 0;
  for (std::size_t i = 1; i + 1 < 5; ++i) {
    before += std::abs(glm::dot(s.photo.drawn[i] - a, nrm));
    after += std::abs(glm::dot(s.photo.control[i] - a, nrm));
  }
  EXPECT_LT(after, 0.25 * before);
  // The head-view spline is the photo spline mapped by the alignment.
  const auto& al = sk->views[0].alignment.alignment;
  for (double t : {0.0, 0.3, 1.7, 3.9})
    EXPECT_NEAR(glm::length(evaluate(s.head_view, t) -
                            project::photo_to_head(al, evaluate(s.photo.curve, t))),
                0, 1e-9);
  // Lifted: every point is on or in front of the face region.
  ASSERT_EQ(s.lifted.curve.points.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
    if (s.lifted.source[i] == DepthSource::Head) {
      EXPECT_NEAR(test::canonical_head().closest(s.lifted.curve.points[i]).distance, 1.0, 0.05);
    }

  auto photo = load_view_photo(doc, 0);
  ASSERT_TRUE(photo);
  auto img = draw_sketch_overlay(*photo, (*fields)[0], sk->views[0]);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->width, photo->width);
  EXPECT_EQ(img->height, photo->height);
  EXPECT_EQ(img->channels, 3);
  // The spline is drawn in yellow: red and green high, blue low, at a point on the curve.
  const glm::dvec2 mid = evaluate(s.photo.curve, 1.5);
  const int x = int(mid.x), y = int(mid.y);
  EXPECT_GT(img->at(x, y, 0), 0.7f);
  EXPECT_GT(img->at(x, y, 1), 0.6f);
  EXPECT_LT(img->at(x, y, 2), 0.5f);
  imaging::OrientationField wrong;
  wrong.width = 3;
  wrong.height = 3;
  wrong.angle.assign(9, 0.f);
  wrong.confidence.assign(9, 1.f);
  EXPECT_FALSE(draw_sketch_overlay(*photo, wrong, sk->views[0]));
}

// The same hair photographed at twice the analysis size: strokes drawn at the same places snap
// to the same places (in the photo's own pixels, twice as far), because both the field and the
// snapping work at the analysis size (imaging::kAnalysisSize).
TEST(Sketch, ASharperPhotoSnapsTheSameStrokesTheSameWay) {
  test::TempDir dir;
  imaging::SyntheticHairParams hp;
  hp.width = hp.height = imaging::kAnalysisSize;
  hp.flow = imaging::HairFlow::Wavy;
  hp.angle = kAngle;
  auto hair = imaging::generate_synthetic_hair(hp);
  ASSERT_TRUE(hair) << hair.error().message;
  ASSERT_TRUE(imaging::write_image(hair->image, dir / "base.png"));
  const int big = 2 * imaging::kAnalysisSize;
  ASSERT_TRUE(imaging::write_image(imaging::resize_image(hair->image, big, big), dir / "sharp.png"));
  auto make = [&](const char* photo, double k) {
    project::Document doc;
    doc.base_dir = dir.path();
    project::View v;
    v.photo = photo;
    v.alignment.scale = 0.05 / k;
    v.alignment.translation = {-25.6, 17.8};
    const glm::dvec2 d{std::cos(kAngle), std::sin(kAngle)}, n{-d.y, d.x};
    const double jitter[] = {0, 10, -9, 10, 0};  // pixels of the base photo: beyond 12 / 2
    project::Stroke s;
    for (int i = 0; i < 5; ++i)
      s.points.push_back(k * (glm::dvec2{400, 200} + 120.0 * i * d + jitter[i] * n));
    v.strokes.push_back(s);
    doc.views.push_back(v);
    return doc;
  };
  const auto base = make("base.png", 1.0), sharp = make("sharp.png", 2.0);
  auto fb = compute_view_fields(base), fs = compute_view_fields(sharp);
  ASSERT_TRUE(fb && fs);
  ASSERT_EQ((*fs)[0].width, big);
  auto sb = build_sketch(base, test::canonical_head(), *fb);
  auto ss = build_sketch(sharp, test::canonical_head(), *fs);
  ASSERT_TRUE(sb && ss);
  const auto& cb = sb->views[0].strokes[0].photo.control;
  const auto& cs = ss->views[0].strokes[0].photo.control;
  ASSERT_EQ(cb.size(), cs.size());
  double moved = 0;
  for (std::size_t i = 0; i < cb.size(); ++i) {
    EXPECT_LT(glm::length(cs[i] / 2.0 - cb[i]), 1.5) << "control point " << i;
    moved = std::max(moved, glm::length(cb[i] - base.views[0].strokes[0].points[i]));
  }
  EXPECT_GT(moved, 6.0) << "the strokes were drawn off the hair: snapping had to move them";
}

TEST(Sketch, LandmarksDriveTheAlignment) {
  test::TempDir dir;
  auto doc = make_project(dir);
  project::Alignment truth = doc.views[0].alignment;
  truth.rotation = 10;
  doc.views[0].alignment.landmarks = {{{0, 0}, project::photo_to_head(truth, {0, 0}), {}},
                                      {{512, 0}, project::photo_to_head(truth, {512, 0}), {}},
                                      {{0, 512}, project::photo_to_head(truth, {0, 512}), {}}};
  doc.views[0].strokes[0].kind = project::SplineKind::CatmullRom;
  doc.views[0].strokes[0].snap = false;
  EXPECT_FALSE(view_needs_field(doc.views[0]));
  auto fields = compute_view_fields(doc);
  ASSERT_TRUE(fields);
  EXPECT_TRUE((*fields)[0].empty());
  auto sk = build_sketch(doc, test::canonical_head(), *fields);
  ASSERT_TRUE(sk) << sk.error().message;
  EXPECT_NEAR(sk->views[0].alignment.alignment.rotation, 10, 1e-9);
  doc.views[0].alignment.landmarks.resize(1);
  auto bad = build_sketch(doc, test::canonical_head(), *fields);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("views[0].alignment.landmarks"), std::string::npos);
}

TEST(Sketch, SplinesCommandWritesTheOverlay) {
  test::TempDir dir;
  auto doc = make_project(dir);
  ASSERT_TRUE(project::save_project(doc, dir / "hair.coif"));
  SplinesCommandArgs args;
  args.project = dir / "hair.coif";
  args.view = "front";
  args.out = dir / "splines.png";
  auto r = run_splines_command(args);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->strokes, 1u);
  EXPECT_GT(r->max_snap_px, 1.0);
  auto img = imaging::load_image(args.out);
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 512);
  args.view = "left";
  auto none = run_splines_command(args);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("0 (front)"), std::string::npos);
  args.view = "0";
  EXPECT_TRUE(run_splines_command(args));
  args.out = dir / "missing" / "x.png";
  EXPECT_FALSE(run_splines_command(args));
}

// A stroke seen in the side view fixes the depth of the hair it crosses in the front view: the
// left view's stroke lies at z = 3 (its u = -z), lifted at x = 6; the front ray through x = 6.5
// meets it at depth 3; a ray far from the stroke's lifted point, or from a view looking along
// the stroke's own, gets nothing.
TEST(Sketch, AStrokeOfAnotherViewFixesTheDepthItCrosses) {
  Sketch sk;
  sk.views.resize(2);
  sk.views[0].frame = view_frame(project::ViewSide::Front);
  sk.views[1].frame = view_frame(project::ViewSide::Left);
  SketchedStroke side;
  const std::vector<glm::dvec3> line{{6, 0, 3}, {6, -10, 3.5}, {6, -20, 4}};
  side.lifted.curve = catmull_rom<glm::dvec3>(line);
  sk.views[1].strokes.push_back(side);
  const ViewFrame front = sk.views[0].frame;
  auto d = stroke_crossing_depth(sk, 0, front, {6.5, -10});
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 3.5, 1e-6);
  d = stroke_crossing_depth(sk, 0, front, {6.5, -5});
  ASSERT_TRUE(d.has_value());
  EXPECT_GT(*d, 3.0);
  EXPECT_LT(*d, 3.5);
  EXPECT_FALSE(stroke_crossing_depth(sk, 0, front, {12.0, -10}).has_value());  // 6 cm across
  EXPECT_FALSE(stroke_crossing_depth(sk, 0, front, {6.5, 5}).has_value());     // above it
  // The left view itself, and a view whose rays run along the left view's (the right view),
  // learn nothing from it.
  EXPECT_FALSE(stroke_crossing_depth(sk, 1, sk.views[1].frame, {-3.5, -10}).has_value());
  EXPECT_FALSE(stroke_crossing_depth(sk, 0, view_frame(project::ViewSide::Right), {3.5, -10})
                   .has_value());
}

// One thickness: the project's parameters.sketch.thickness, saved and read back, checked, and
// what sketch_options (the build's and the previews' lifting) uses.
TEST(Sketch, TheHairLayerThicknessComesFromTheProject) {
  test::TempDir dir;
  project::Document doc = make_project(dir);
  doc.parameters.sketch.thickness = 2.75;
  ASSERT_TRUE(project::save_project(doc, dir / "t.coif"));
  auto loaded = project::load_project(dir / "t.coif");
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->parameters.sketch.thickness, 2.75);
  EXPECT_EQ(sketch_options(*loaded).lift.thickness, 2.75);
  loaded->parameters.sketch.thickness = 25;
  const Status bad = project::validate(*loaded);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("parameters.sketch.thickness"), std::string::npos)
      << bad.error().message;
  // Lifted onto the head, the points lie the project's thickness off the skin.
  auto head_doc = make_project(dir);
  head_doc.parameters.sketch.thickness = 2.0;
  auto fields = compute_view_fields(head_doc);
  ASSERT_TRUE(fields) << fields.error().message;
  auto sk = build_sketch(head_doc, test::canonical_head(), *fields, sketch_options(head_doc));
  ASSERT_TRUE(sk) << sk.error().message;
  int on_head = 0;
  for (const auto& v : sk->views)
    for (const auto& s : v.strokes)
      for (std::size_t i = 0; i < s.lifted.source.size(); ++i)
        if (s.lifted.source[i] == DepthSource::Head) {
          ++on_head;
          // 2 cm along the normal: no farther than that from the skin, and farther than the
          // default 1 cm could put it (a curved head brings other skin a little nearer).
          const double d = test::canonical_head().closest(s.lifted.curve.points[i]).distance;
          EXPECT_LE(d, 2.05);
          EXPECT_GT(d, 1.1);
        }
  EXPECT_GT(on_head, 0);
}

}  // namespace
}  // namespace coif::sketch
