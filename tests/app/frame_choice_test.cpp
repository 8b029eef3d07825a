// The 3D view's frame selection (src/app/frame_choice.h) apart from the window: which frame is
// shown for which camera and hair version, and what is asked of the two renderers.
#include "frame_choice.h"

#include <gtest/gtest.h>

namespace coif::app {
namespace {

FrameKey key(const char* camera, std::uint64_t scene) { return {camera, scene}; }

TEST(FrameChoice, APreviewComesFirstThenTheFullFrameWhenTheCameraStops) {
  FrameChoice fc;
  const FrameKey k = key("a", 1);
  // Opening: the preview is asked for, the full frame waits for it.
  auto r = fc.plan(k, /*moving=*/false, /*preview_works=*/true);
  EXPECT_TRUE(r.preview);
  EXPECT_FALSE(r.full);
  // Asked once per key.
  r = fc.plan(k, false, true);
  EXPECT_FALSE(r.preview);
  EXPECT_FALSE(r.full);
  EXPECT_TRUE(fc.arrived(FrameKind::Preview, k, k));
  EXPECT_EQ(fc.shown_kind(), FrameKind::Preview);
  r = fc.plan(k, false, true);
  EXPECT_FALSE(r.preview);
  EXPECT_TRUE(r.full);
  EXPECT_TRUE(fc.arrived(FrameKind::Full, k, k));
  EXPECT_EQ(fc.shown_kind(), FrameKind::Full);
  r = fc.plan(k, false, true);
  EXPECT_FALSE(r.preview || r.full);
}

TEST(FrameChoice, WhileTheCameraMovesOnlyPreviewsAreAskedFor) {
  FrameChoice fc;
  for (int i = 0; i < 5; ++i) {
    const FrameKey k = key(std::to_string(i).c_str(), 1);
    const auto r = fc.plan(k, /*moving=*/true, true);
    EXPECT_TRUE(r.preview) << i;
    EXPECT_FALSE(r.full) << i;
    EXPECT_TRUE(fc.arrived(FrameKind::Preview, k, k));
    EXPECT_TRUE(fc.shown_is_current(k));
  }
  // Stopped at the last camera: now the full frame.
  EXPECT_TRUE(fc.plan(key("4", 1), false, true).full);
}

TEST(FrameChoice, FramesOfAnOlderCameraOrOlderHairAreDropped) {
  FrameChoice fc;
  const FrameKey old_cam = key("a", 1), new_cam = key("b", 1), new_hair = key("b", 2);
  fc.plan(old_cam, false, true);
  ASSERT_TRUE(fc.arrived(FrameKind::Preview, old_cam, old_cam));
  ASSERT_TRUE(fc.plan(old_cam, false, true).full);
  // The camera moves before the full frame is done: it arrives for the old camera.
  EXPECT_FALSE(fc.arrived(FrameKind::Full, old_cam, new_cam));
  EXPECT_FALSE(fc.shown_is_current(new_cam));
  EXPECT_EQ(fc.shown_kind(), FrameKind::Preview);
  // A preview of the old camera arriving late is dropped too.
  EXPECT_FALSE(fc.arrived(FrameKind::Preview, old_cam, new_cam));
  // The hair changes (an edit) while the preview of the new camera renders: dropped as well.
  EXPECT_TRUE(fc.plan(new_cam, false, true).preview);
  EXPECT_FALSE(fc.arrived(FrameKind::Preview, new_cam, new_hair));
  // The new hair's preview is asked for and shown, then its full frame.
  auto r = fc.plan(new_hair, false, true);
  EXPECT_TRUE(r.preview);
  EXPECT_FALSE(r.full);
  EXPECT_TRUE(fc.arrived(FrameKind::Preview, new_hair, new_hair));
  EXPECT_TRUE(fc.plan(new_hair, false, true).full);
}

TEST(FrameChoice, APreviewNeverReplacesTheFullFrameOfTheSameKey) {
  FrameChoice fc;
  const FrameKey k = key("a", 1);
  fc.plan(k, false, true);
  ASSERT_TRUE(fc.arrived(FrameKind::Preview, k, k));
  fc.plan(k, false, true);
  ASSERT_TRUE(fc.arrived(FrameKind::Full, k, k));
  EXPECT_FALSE(fc.arrived(FrameKind::Preview, k, k));
  EXPECT_EQ(fc.shown_kind(), FrameKind::Full);
}

TEST(FrameChoice, AfterAnEditThePreviewShowsFirstEvenWithTheFullFrameOnScreen) {
  FrameChoice fc;
  const FrameKey before = key("a", 1), after = key("a", 2);
  fc.plan(before, false, true);
  fc.arrived(FrameKind::Preview, before, before);
  fc.plan(before, false, true);
  fc.arrived(FrameKind::Full, before, before);
  const auto r = fc.plan(after, false, true);
  EXPECT_TRUE(r.preview);
  EXPECT_FALSE(r.full);
  EXPECT_FALSE(fc.shown_is_current(after));
}

TEST(FrameChoice, WithoutAWorkingPreviewTheFullFrameIsAskedForDirectly) {
  FrameChoice fc;
  const FrameKey k = key("a", 1);
  const auto r = fc.plan(k, false, /*preview_works=*/false);
  EXPECT_FALSE(r.preview);
  EXPECT_TRUE(r.full);
  // Still not while moving.
  EXPECT_FALSE(fc.plan(key("b", 1), true, false).full);
}

TEST(FrameChoice, AFailedRequestIsAskedForAgain) {
  FrameChoice fc;
  const FrameKey k = key("a", 1);
  ASSERT_TRUE(fc.plan(k, true, true).preview);
  EXPECT_FALSE(fc.plan(k, true, true).preview);
  fc.failed(FrameKind::Preview);
  EXPECT_TRUE(fc.plan(k, true, true).preview);
}

}  // namespace
}  // namespace coif::app
