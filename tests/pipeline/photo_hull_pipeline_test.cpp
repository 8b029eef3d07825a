// The volume stage's visual hull: the carve follows the photo's hair matte through the view's
// alignment, masks are computed once per photo and kept across edits that do not change them,
// and an unusable mask warns with the view's name and carves nothing.
#include <cmath>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "coif/core/log.h"
#include "coif/pipeline/pipeline.h"
#include "coif/project/validate.h"
#include "test_project.h"

namespace coif::pipeline {
namespace {

double size_of(const StageReport& r, const std::string& name) {
  for (const auto& [k, v] : r.sizes)
    if (k == name) return v;
  ADD_FAILURE() << "no size " << name;
  return -1;
}

// small_project's front view, with its photo replaced by an RGBA matte: hair is a disc of
// 14 px around pixel (32, 20), i.e. (alignment 0.5 cm/px, translation (-16, 16)) head-view
// u^2 + (v - 6)^2 <= 7^2 cm.
constexpr double kDiscU = 0.0, kDiscV = 6.0, kDiscR = 7.0;

void write_matte(const std::filesystem::path& path, double radius_px) {
  imaging::Image photo = imaging::make_image(64, 64, 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float stripes = 0.5f + 0.5f * float(std::sin(0.9 * x + 0.2 * y));
      for (int c = 0; c < 3; ++c) photo.at(x, y, c) = stripes;
      const double d = std::hypot(x + 0.5 - 32.0, y + 0.5 - 20.0);
      photo.at(x, y, 3) = d <= radius_px ? 1.0f : 0.0f;
    }
  ASSERT_TRUE(imaging::write_image(photo, path));
}

project::Document matte_project(const std::filesystem::path& dir, double radius_px = 14.0) {
  project::Document doc = test::small_project(dir);
  write_matte(dir / "front.png", radius_px);
  return doc;
}

TEST(PhotoHullPipeline, CarvesTheCellsOutsideTheMatteAndSparesSurfaces) {
  test::TempDir dir("hull_carve");
  Pipeline p(matte_project(dir.path));
  ASSERT_TRUE(p.update());
  const volume::Volume& v = p.volume();
  const StageReport& r = p.report(PipelineStage::Volume);
  EXPECT_EQ(size_of(r, "hull_views"), 1.0);
  ASSERT_EQ(p.photo_masks().states().size(), 1u);
  EXPECT_EQ(p.photo_masks().states()[0].method, "alpha");
  const double margin = p.document().volume.hull.margin;
  std::int64_t carved = 0, kept_inside = 0, spared_surface = 0;
  for (std::int64_t c = 0; c < v.grid.count(); ++c) {
    const glm::dvec3 x = v.grid.center(v.grid.coords(c));
    // Front view: u = x, v = y.
    const double d = glm::length(glm::dvec2(x.x - kDiscU, x.y - kDiscV)) - kDiscR;
    const bool on_photo = std::abs(x.x) < 16.0 && std::abs(x.y) < 16.0;
    const bool is_carved = (v.marks[c] & volume::kCarved) != 0;
    carved += is_carved;
    if (v.kind[c] == volume::CellKind::Body || (v.marks[c] & volume::kDeleted)) continue;
    if (v.kind[c] == volume::CellKind::Surface) {
      ASSERT_FALSE(is_carved) << "a surface cell was carved";
      spared_surface += on_photo && d > margin + 1.0;
      continue;
    }
    if (!on_photo) {
      // Beyond the frame the photo's border decides (volume/photo_hull.h); this matte's border
      // is background all round, so nothing crosses it.
      ASSERT_TRUE(is_carved) << "a cell beyond a background border was kept";
      continue;
    }
    // A pixel is 0.5 cm: away from the dilated outline by more than that, the answer is sure,
    // except behind the head, which the front camera cannot see (it shows skin there, and a
    // view does not carve what it cannot see: volume/photo_hull.h).
    // (Rays from the cell and half a pixel aside: the depth map is drawn in pixels.)
    bool hidden = false;
    for (glm::dvec3 o : {glm::dvec3(0.0), glm::dvec3(0.5, 0, 0), glm::dvec3(-0.5, 0, 0),
                         glm::dvec3(0, 0.5, 0), glm::dvec3(0, -0.5, 0)})
      hidden = hidden || p.head().segment_hits(x + o, x + o + glm::dvec3(0, 0, 200));
    if (d > margin + 0.75 && !hidden) ASSERT_TRUE(is_carved) << "distance " << d;
    if (d < margin - 0.75) {
      ASSERT_FALSE(is_carved) << "distance " << d;
      ++kept_inside;
    }
  }
  EXPECT_GT(carved, 100);
  EXPECT_GT(kept_inside, 20);
  EXPECT_GT(spared_surface, 0);  // the template's lengths reach outside the disc
  EXPECT_EQ(size_of(r, "carved"), double(volume::count_cells(v).carved));
  EXPECT_EQ(double(carved), double(volume::count_cells(v).carved));  // none is also deleted

  // Off: nothing carved.
  project::Hull off = p.document().volume.hull;
  off.enabled = false;
  ASSERT_TRUE(p.apply(project::SetHull{off}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(size_of(p.report(PipelineStage::Volume), "carved"), 0.0);
  for (std::uint8_t m : p.volume().marks) ASSERT_EQ(m & volume::kCarved, 0);
}

TEST(PhotoHullPipeline, MasksAreComputedOncePerPhotoAndAlignment) {
  test::TempDir dir("hull_cache");
  Pipeline p(matte_project(dir.path));
  ASSERT_TRUE(p.update());
  auto computed = [&] { return size_of(p.report(PipelineStage::Volume), "masks_computed"); };
  auto carved = [&] { return size_of(p.report(PipelineStage::Volume), "carved"); };
  ASSERT_EQ(computed(), 1.0);
  ASSERT_EQ(p.photo_masks().computed(), 1);
  const double carved0 = carved();

  // Growth only: the volume stage does not even run.
  project::GrowthParams g = p.document().parameters.growth;
  g.strand_count = 900;
  ASSERT_TRUE(p.apply(project::SetParameters{g}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(p.photo_masks().computed(), 1);

  // A pruning edit reruns the volume stage, with the cached mask.
  project::VolumeEdit sel;
  sel.op = project::VolumeOp::SelectSphere;
  sel.shape = project::RegionShape::Sphere;
  sel.center = {0, 30, 0};
  sel.radius = 1.0;
  ASSERT_TRUE(p.apply(project::AddVolumeEdit{sel}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(p.photo_masks().computed(), 1);
  EXPECT_EQ(carved(), carved0);

  // A brush stroke changes the carve, not the computed mask: erasing the disc's right half
  // carves more.
  project::HairMask mask = p.document().views[0].mask;
  mask.edits.push_back({project::MaskEditMode::Remove, 8.0, {{40.0, 8.0}, {40.0, 32.0}}, {}});
  ASSERT_TRUE(p.apply(project::SetViewMask{0, mask}));
  EXPECT_FALSE(project::has_stage(p.dirty(), project::Stage::Imaging));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(p.photo_masks().computed(), 1);
  EXPECT_GT(carved(), carved0);
  const imaging::HairMask* edited = p.photo_masks().mask(0);
  ASSERT_NE(edited, nullptr);
  EXPECT_EQ(edited->pixels[20 * 64 + 40], 0);
  EXPECT_EQ(edited->pixels[20 * 64 + 24], 1);

  // A new alignment moves the camera: the mask is recomputed (its seeds live in the photo).
  project::Alignment a = p.document().views[0].alignment;
  a.translation.x += 1.0;
  ASSERT_TRUE(p.apply(project::SetAlignment{0, a}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(p.photo_masks().computed(), 2);

  // A new photo file: recomputed again.
  write_matte(dir.path / "front.png", 10.0);
  ASSERT_TRUE(p.apply(project::SetViewPhoto{0, "front.png"}));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(p.photo_masks().computed(), 3);
}

TEST(PhotoHullPipeline, AnEmptyMaskWarnsNamingTheViewAndCarvesNothing) {
  test::TempDir dir("hull_empty");
  // An informative alpha that is zero everywhere: an empty matte.
  project::Document doc = matte_project(dir.path, 0.0);
  log::ScopedCapture capture;
  Pipeline p(doc);
  ASSERT_TRUE(p.update());
  EXPECT_NE(capture.text().find("views[0] (front.png): the hair mask is empty; this view does "
                                "not carve the volume"),
            std::string::npos)
      << capture.text();
  EXPECT_EQ(size_of(p.report(PipelineStage::Volume), "carved"), 0.0);
  EXPECT_EQ(size_of(p.report(PipelineStage::Volume), "hull_views"), 0.0);
  EXPECT_FALSE(p.photo_masks().states()[0].used);
  EXPECT_FALSE(p.strands().strand_count() == 0);  // the build went on
  // Once per reason: rebuilding the volume does not repeat it.
  const int warnings = capture.count(log::Level::Warning);
  p.mark_dirty(project::stage_bit(project::Stage::Volume));
  ASSERT_TRUE(p.update());
  EXPECT_EQ(capture.count(log::Level::Warning), warnings);

  // A photo that is texture from edge to edge (small_project's stripes, no alpha): all of it
  // looks like hair (only the projected face is probable background), so the mask covers
  // nearly the whole photo, says so, and the view carves nothing.
  {
    test::TempDir striped("hull_striped");
    log::ScopedCapture c2;
    Pipeline s(test::small_project(striped.path));
    ASSERT_TRUE(s.update());
    EXPECT_NE(c2.text().find("views[0] (front.png): the hair mask covers "), std::string::npos)
        << c2.text();
    EXPECT_NE(c2.text().find("of the photo (more than 97%), so it cannot tell hair from "
                             "background; this view does not carve the volume"),
              std::string::npos)
        << c2.text();
    EXPECT_EQ(s.photo_masks().states()[0].method, "segment");
    EXPECT_EQ(size_of(s.report(PipelineStage::Volume), "carved"), 0.0);
  }

  // An unaligned view is not used, silently; a "none" source likewise.
  project::Document unaligned = matte_project(dir.path);
  unaligned.views[0].alignment = project::Alignment{};
  Pipeline q(unaligned);
  ASSERT_TRUE(q.update());
  EXPECT_EQ(size_of(q.report(PipelineStage::Volume), "hull_views"), 0.0);
  EXPECT_EQ(q.photo_masks().states()[0].skipped, "it is not aligned to the head");
}

}  // namespace
}  // namespace coif::pipeline
