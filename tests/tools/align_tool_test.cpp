#include "coif/tools/align_tool.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "tools/tools_fixture.h"

namespace coif::tools {
namespace {

using MB = MouseButton;
using test::kViewport;
const PhotoViewContext kFront{0, test::kView2D, kViewport};
const glm::dvec2 kPhotoSize{400, 400};

void run(AlignTool& t, project::Document& d, const InputEvent& e) {
  test::apply_all(d, t.handle(e, d, kFront, kPhotoSize).commands);
}

glm::dvec2 photo_under(const project::Document& d, glm::dvec2 s) {
  return screen_to_photo(kFront.view2d, kViewport, d.views[0].alignment, s);
}

TEST(AlignTool, LandmarksReproduceAKnownSimilarity) {
  project::Alignment truth;
  truth.scale = 0.08;
  truth.rotation = 15.0;
  truth.translation = {-12.0, 20.0};
  project::Document d = test::two_view_document();
  AlignTool t;
  t.begin_landmarks(0);
  const std::vector<glm::dvec2> photo = {{80, 60}, {320, 90}, {210, 330}};
  for (glm::dvec2 q : photo) {
    // The photo point is clicked where the photo shows it now (the alignment changes after
    // every fitted pair), the head point where the head view shows its true position.
    const glm::dvec2 s = photo_to_screen(kFront.view2d, kViewport, d.views[0].alignment, q);
    run(t, d, mouse_press(MB::Left, s));
    run(t, d, mouse_release(MB::Left, s));
    const glm::dvec2 h = head_to_screen(kFront.view2d, kViewport, project::photo_to_head(truth, q));
    run(t, d, mouse_press(MB::Left, h));
    run(t, d, mouse_release(MB::Left, h));
  }
  EXPECT_TRUE(t.message().empty()) << t.message();
  const project::Alignment& a = d.views[0].alignment;
  EXPECT_NEAR(a.scale, truth.scale, 1e-9);
  EXPECT_NEAR(a.rotation, truth.rotation, 1e-7);
  EXPECT_NEAR(glm::length(a.translation - truth.translation), 0.0, 1e-7);
  ASSERT_EQ(a.landmarks.size(), 3u);
  for (std::size_t i = 0; i < photo.size(); ++i)
    EXPECT_NEAR(glm::length(a.landmarks[i].photo - photo[i]), 0.0, 1e-7);
  // A fourth pair ends the mode.
  EXPECT_TRUE(t.landmark_mode());
  for (int i = 0; i < 4; ++i) run(t, d, mouse_press(MB::Left, {10.0 + 50 * i, 10.0 + 37 * i}));
  EXPECT_FALSE(t.landmark_mode());
  EXPECT_EQ(d.views[0].alignment.landmarks.size(), 4u);
}

TEST(AlignTool, OnePairDoesNotFitAndEscapeEnds) {
  project::Document d = test::two_view_document();
  const project::Alignment before = d.views[0].alignment;
  AlignTool t;
  t.begin_landmarks(0);
  run(t, d, mouse_press(MB::Left, {10, 10}));
  run(t, d, mouse_press(MB::Left, {30, 10}));
  run(t, d, mouse_press(MB::Left, {50, 50}));
  EXPECT_TRUE(t.awaiting_head());
  run(t, d, key_press(Key::Escape));
  EXPECT_FALSE(t.landmark_mode());
  EXPECT_EQ(d.views[0].alignment, before);
}

TEST(AlignTool, DragTranslatesThePhotoWithTheCursor) {
  project::Document d = test::two_view_document();
  d.views[0].alignment.landmarks = {project::Landmark{{0, 0}, {-20, 25}, {}},
                                    project::Landmark{{400, 0}, {20, 25}, {}}};
  AlignTool t;
  const glm::dvec2 s(150, 220);
  const glm::dvec2 q = photo_under(d, s);
  run(t, d, mouse_press(MB::Left, s));
  run(t, d, mouse_move(s + glm::dvec2(10, 5)));
  run(t, d, mouse_move(s + glm::dvec2(30, -20)));
  run(t, d, mouse_release(MB::Left, s + glm::dvec2(30, -20)));
  EXPECT_NEAR(glm::length(photo_under(d, s + glm::dvec2(30, -20)) - q), 0.0, 1e-9);
  EXPECT_TRUE(d.views[0].alignment.landmarks.empty());  // numbers win after a drag
  EXPECT_NEAR(d.views[0].alignment.scale, 0.1, 1e-12);
}

TEST(AlignTool, ShiftDragScalesByTheDistanceFromThePhotoCentreInAnyDirection) {
  const glm::dvec2 dirs[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {0.6, -0.8}};
  for (const glm::dvec2 dir : dirs)
    for (const double grow : {1.5, 0.6}) {
      project::Document d = test::two_view_document();
      AlignTool t;
      const glm::dvec2 centre = photo_to_screen(kFront.view2d, kViewport, d.views[0].alignment, 0.5 * kPhotoSize);
      const glm::dvec2 s = centre + 80.0 * dir;
      const glm::dvec2 q = photo_under(d, s);
      run(t, d, mouse_press(MB::Left, s, kShift));
      run(t, d, mouse_move(centre + 80.0 * grow * dir, kShift));
      EXPECT_NEAR(d.views[0].alignment.scale, 0.1 * grow, 1e-12) << dir.x << "," << dir.y;
      // The centre stays; the grabbed photo point is under the cursor again.
      EXPECT_NEAR(glm::length(photo_under(d, centre) - 0.5 * kPhotoSize), 0.0, 1e-9);
      EXPECT_NEAR(glm::length(photo_under(d, centre + 80.0 * grow * dir) - q), 0.0, 1e-9);
    }
}

TEST(AlignTool, CtrlDragRotatesAboutThePhotoCentre) {
  project::Document d = test::two_view_document();
  AlignTool t;
  const glm::dvec2 centre = photo_to_screen(kFront.view2d, kViewport, d.views[0].alignment,
                                            0.5 * kPhotoSize);
  const glm::dvec2 s = centre + glm::dvec2(100, 0);
  run(t, d, mouse_press(MB::Left, s, kCtrl));
  run(t, d, mouse_move(centre + glm::dvec2(0, -100), kCtrl));  // a quarter turn counter-clockwise
  EXPECT_NEAR(d.views[0].alignment.rotation, 90.0, 1e-9);
  EXPECT_NEAR(glm::length(photo_under(d, centre) - 0.5 * kPhotoSize), 0.0, 1e-9);
}

TEST(AlignTool, CtrlWheelScalesAboutTheCursorAndPlainWheelPassesThrough) {
  project::Document d = test::two_view_document();
  AlignTool t;
  const glm::dvec2 s(300, 80);
  const glm::dvec2 q = photo_under(d, s);
  EXPECT_FALSE(t.handle(mouse_wheel(1.0, s), d, kFront, kPhotoSize).consumed);
  run(t, d, mouse_wheel(2.0, s, kCtrl));
  EXPECT_NEAR(d.views[0].alignment.scale, 0.1 * 1.05 * 1.05, 1e-12);
  EXPECT_NEAR(glm::length(photo_under(d, s) - q), 0.0, 1e-9);
}

TEST(AlignTool, SimilarityHelpersKeepThePivot) {
  const project::Alignment a = test::unit_alignment();
  const glm::dvec2 pivot(3.0, -2.0), q = project::head_to_photo(a, pivot);
  EXPECT_NEAR(glm::length(project::photo_to_head(scaled_about(a, pivot, 1.7), q) - pivot), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(project::photo_to_head(rotated_about(a, pivot, -33.0), q) - pivot), 0.0,
              1e-9);
}

}  // namespace
}  // namespace coif::tools
