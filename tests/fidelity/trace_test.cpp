// Strokes traced on the suite's photos (include/coif/fidelity/trace.h) and the photos' cameras
// (include/coif/fidelity/photos.h): the camera and the project's alignment put a point on the
// same pixel; the traced project is valid, within the stroke budget, and its strokes lie on
// strands that the photo shows.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "coif/fidelity/groom.h"
#include "coif/fidelity/photos.h"
#include "coif/fidelity/trace.h"
#include "coif/head/head_model.h"
#include "head/test_support.h"
#include "coif/project/validate.h"
#include "coif/sketch/view_frame.h"

namespace coif::fidelity {
namespace {

// One canonical head per test program (the head tests' fixture).
const head::HeadModel& canonical_head() { return head::testing::canonical_model(); }

TEST(Photos, CameraAndAlignmentAgreeOnEveryPixel) {
  PhotoFraming framing;
  framing.size = 200;
  const project::Alignment alignment = framing_alignment(framing);
  EXPECT_DOUBLE_EQ(alignment.scale, 48.0 / 200.0);
  EXPECT_DOUBLE_EQ(alignment.translation.x, -24.0);
  EXPECT_DOUBLE_EQ(alignment.translation.y, 14.0);
  for (project::ViewSide side : kSuiteSides) {
    const render::Camera camera = view_camera(side, framing);
    ASSERT_TRUE(render::validate(camera));
    const glm::mat4 vp = render::projection_matrix(camera, 1.0f, 1.0f, 400.0f) *
                         render::view_matrix(camera);
    const sketch::ViewFrame frame = sketch::view_frame(side);
    for (const glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(7, 9, -3), glm::dvec3(-12, -25, 6)}) {
      const glm::vec4 clip = vp * glm::vec4(glm::vec3(p), 1.0f);
      const glm::dvec2 rendered((clip.x / clip.w + 1.0) * 0.5 * framing.size,
                                (clip.y / clip.w + 1.0) * 0.5 * framing.size);
      const glm::dvec2 aligned =
          project::head_to_photo(alignment, glm::dvec2(sketch::to_view(frame, p)));
      EXPECT_NEAR(rendered.x, aligned.x, 1e-2) << project::to_string(side);
      EXPECT_NEAR(rendered.y, aligned.y, 1e-2) << project::to_string(side);
    }
  }
}

TEST(Photos, KeyLightTurnsWithTheView) {
  GroomLook look;
  look.key_light = {25, 45, 55};
  PhotoFraming framing;
  const auto front = photo_settings(look, project::ViewSide::Front, framing, 8000);
  const auto left = photo_settings(look, project::ViewSide::Left, framing, 8000);
  const auto back = photo_settings(look, project::ViewSide::Back, framing, 8000);
  EXPECT_NEAR(front.key.position.x, 25.0f, 1e-4);
  // The example's lights (scripts/make-example.sh): left (55, 45, -25), back (-25, 45, -55).
  EXPECT_NEAR(left.key.position.x, 55.0f, 1e-4);
  EXPECT_NEAR(left.key.position.z, -25.0f, 1e-4);
  EXPECT_NEAR(back.key.position.x, -25.0f, 1e-4);
  EXPECT_NEAR(back.key.position.z, -55.0f, 1e-4);
  EXPECT_EQ(front.background.a, 1.0f);  // opaque, as photos are
  EXPECT_TRUE(front.orientation_aov);
  EXPECT_GT(front.strand_density, 1.0f);
}

class TracedGroom : public ::testing::TestWithParam<std::string> {};

TEST_P(TracedGroom, ProjectIsValidWithinBudgetAndOnVisibleStrands) {
  auto g = find_groom(GetParam());
  ASSERT_TRUE(g);
  auto truth = generate_groom(**g, canonical_head(), GroomOptions{1500, 2});
  ASSERT_TRUE(truth) << truth.error().message;
  PhotoFraming framing;
  framing.size = 320;
  ProjectSetup setup;
  setup.name = GetParam();
  setup.photos = {"front.png", "left.png", "back.png"};
  setup.look = (*g)->look;
  setup.strand_count = 1500;
  setup.strand_length = median_strand_length(*truth);
  std::vector<std::size_t> traced;
  auto doc = trace_project(*truth, canonical_head(), framing, setup, {}, &traced);
  ASSERT_TRUE(doc) << doc.error().message;
  EXPECT_TRUE(project::validate(*doc)) << project::validate(*doc).error().message;
  EXPECT_TRUE(doc->templates.empty());
  ASSERT_EQ(doc->views.size(), 3u);
  std::size_t strokes = 0;
  for (const auto& view : doc->views) {
    EXPECT_LE(view.strokes.size(), 20u);
    strokes += view.strokes.size();
  }
  EXPECT_LE(strokes, 20u);
  EXPECT_GE(doc->surfaces.size(), 1u);
  ASSERT_EQ(traced.size(), strokes);

  // Every surface pairs two strokes of one view; every stroke starts on its strand's pixel and
  // stays inside the photo.
  std::size_t k = 0;
  for (const auto& surface : doc->surfaces) {
    ASSERT_EQ(surface.strokes.size(), 2u);
    EXPECT_EQ(surface.strokes[0].view, surface.strokes[1].view);
    for (const auto& ref : surface.strokes) {
      const project::View& view = doc->views[ref.view];
      const project::Stroke& stroke = view.strokes[ref.stroke];
      ASSERT_GE(stroke.points.size(), 2u);
      for (const glm::dvec2& px : stroke.points) {
        EXPECT_GE(px.x, 0.0);
        EXPECT_LE(px.x, framing.size);
        EXPECT_GE(px.y, 0.0);
        EXPECT_LE(px.y, framing.size);
      }
      // The stroke's control points are on the strand's projection (within a pixel).
      const sketch::ViewFrame frame = sketch::view_frame(view.side);
      const auto pts = truth->strand_positions(traced[k++]);
      double nearest = 1e9;
      for (const glm::vec3& p : pts) {
        const glm::dvec2 q = project::head_to_photo(view.alignment,
                                                    glm::dvec2(sketch::to_view(frame, glm::dvec3(p))));
        nearest = std::min(nearest, glm::distance(q, stroke.points.front()));
      }
      EXPECT_LT(nearest, 1.5) << "stroke " << ref.stroke << " of view " << ref.view;
    }
  }
  EXPECT_NEAR(doc->parameters.growth.length, setup.strand_length, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Suite, TracedGroom, ::testing::Values("chin_bob", "ponytail", "short_crop"));

TEST(Trace, ExcludedStrandsAreNotTraced) {
  auto g = find_groom("long_layered");
  ASSERT_TRUE(g);
  auto truth = generate_groom(**g, canonical_head(), GroomOptions{1500, 2});
  ASSERT_TRUE(truth);
  PhotoFraming framing;
  auto first = trace_view(*truth, canonical_head(), project::ViewSide::Back, framing, 3);
  ASSERT_TRUE(first);
  ASSERT_FALSE(first->empty());
  std::vector<std::size_t> exclude;
  for (const auto& t : *first) exclude.push_back(t.strand);
  auto second = trace_view(*truth, canonical_head(), project::ViewSide::Back, framing, 3, {}, exclude);
  ASSERT_TRUE(second);
  for (const auto& t : *second)
    EXPECT_EQ(std::find(exclude.begin(), exclude.end(), t.strand), exclude.end());
}

}  // namespace
}  // namespace coif::fidelity
