// hair_mask.h: alpha mattes exactly, grabCut on a synthetic portrait against its known hair
// region, brush strokes, degenerate masks and the carve's distance map.
#include "coif/imaging/hair_mask.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <random>

#include <glm/geometric.hpp>

#include "coif/imaging/synthetic_hair.h"

namespace coif::imaging {
namespace {

// COIF_MASK_DUMP=DIR writes the photos and masks of these tests, to look at them.
void dump(const std::string& name, const Image& photo, const HairMask& m) {
  const char* dir = std::getenv("COIF_MASK_DUMP");
  if (!dir) return;
  (void)write_image(photo, std::string(dir) + "/" + name + "_photo.png");
  (void)write_image(mask_image(m), std::string(dir) + "/" + name + "_mask.png");
}

double iou(const HairMask& a, const std::vector<std::uint8_t>& truth) {
  std::int64_t both = 0, either = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    both += a.pixels[i] && truth[i];
    either += a.pixels[i] || truth[i];
  }
  return either ? double(both) / double(either) : 0.0;
}

// A portrait with a known hair region: a smooth backdrop (vertical gradient), a smoothly
// shaded face (ellipse), and hair (a cap over the face and two lengths down its sides) whose
// pixels come from the synthetic strand generator, tinted brown. truth = the hair region.
struct Portrait {
  Image photo;
  std::vector<std::uint8_t> truth;
  std::vector<std::vector<glm::dvec2>> strokes;  // three traced along the hair
};

Portrait make_portrait(int size, std::uint64_t seed) {
  SyntheticHairParams p;
  p.width = p.height = size;
  p.seed = seed;
  p.angle = 1.45f;  // nearly vertical: hair falling
  p.flow = HairFlow::Wavy;
  auto hair = generate_synthetic_hair(p);
  EXPECT_TRUE(hair) << hair.error().message;
  Portrait out;
  out.photo = make_image(size, size, 3);
  out.truth.assign(std::size_t(size) * size, 0);
  const double s = size;
  const glm::dvec2 face_c(0.5 * s, 0.52 * s), face_r(0.17 * s, 0.24 * s);
  const glm::dvec2 cap_c(0.5 * s, 0.40 * s), cap_r(0.27 * s, 0.26 * s);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::dvec2 q(x + 0.5, y + 0.5);
      const glm::dvec2 f = (q - face_c) / face_r, c = (q - cap_c) / cap_r;
      const bool in_face = glm::dot(f, f) <= 1.0;
      const bool in_cap = glm::dot(c, c) <= 1.0;
      // Lengths: the cap's width carried down to 85% of the height, beside the face.
      const bool in_lengths = q.y >= cap_c.y && q.y <= 0.85 * s &&
                              std::abs(q.x - cap_c.x) <= cap_r.x && !in_face;
      const bool is_hair = (in_cap && !(in_face && q.y > 0.36 * s)) || in_lengths;
      float r, g, b;
      if (is_hair) {
        const float v = hair->image.at(x, y, 0);
        r = 0.55f * v + 0.05f, g = 0.35f * v + 0.03f, b = 0.2f * v + 0.02f;
      } else if (in_face) {
        const float shade = float(0.85 - 0.25 * glm::dot(f, f));
        r = 0.93f * shade, g = 0.72f * shade, b = 0.6f * shade;
      } else {
        const float t = float(y) / float(size);
        r = 0.62f + 0.1f * t, g = 0.68f + 0.1f * t, b = 0.78f + 0.08f * t;
      }
      out.photo.at(x, y, 0) = r, out.photo.at(x, y, 1) = g, out.photo.at(x, y, 2) = b;
      out.truth[std::size_t(y) * size + x] = is_hair;
    }
  out.strokes = {{{0.35 * s, 0.25 * s}, {0.30 * s, 0.50 * s}, {0.28 * s, 0.80 * s}},
                 {{0.50 * s, 0.17 * s}, {0.55 * s, 0.25 * s}},
                 {{0.65 * s, 0.25 * s}, {0.70 * s, 0.50 * s}, {0.72 * s, 0.80 * s}}};
  return out;
}

// The front of a face as the head's silhouette draws it: an ellipse fan at depth 10 cm.
void add_face(HeadSilhouette& head, glm::dvec2 c, glm::dvec2 r) {
  const int first = int(head.points.size());
  head.points.push_back(c);
  head.depth.push_back(10.0);
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 64;
    head.points.push_back(c + r * glm::dvec2(std::cos(a), std::sin(a)));
    head.depth.push_back(10.0);
    head.triangles.push_back({first, first + 1 + k, first + 1 + (k + 1) % 64});
    head.part.push_back(HeadPart::Face);
  }
}

TEST(HairMask, AlphaMaskIsExactlyAlphaAtLeastHalf) {
  Image img = make_image(37, 23, 4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& v : img.pixels) v = u(rng);
  img.at(3, 4, 3) = 0.5f;           // the threshold itself is hair
  img.at(5, 6, 3) = 0.49999f;
  ASSERT_TRUE(has_informative_alpha(img));
  auto m = alpha_hair_mask(img);
  ASSERT_TRUE(m) << m.error().message;
  ASSERT_EQ(m->width, 37);
  ASSERT_EQ(m->height, 23);
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 37; ++x)
      ASSERT_EQ(m->pixels[std::size_t(y) * 37 + x], img.at(x, y, 3) >= 0.5f ? 1 : 0) << x << "," << y;
  EXPECT_EQ(m->pixels[4 * 37 + 3], 1);
  EXPECT_EQ(m->pixels[6 * 37 + 5], 0);

  Image opaque = make_image(8, 8, 4);
  std::fill(opaque.pixels.begin(), opaque.pixels.end(), 1.0f);
  EXPECT_FALSE(has_informative_alpha(opaque));
  EXPECT_FALSE(has_informative_alpha(make_image(8, 8, 3)));
  auto none = alpha_hair_mask(make_image(8, 8, 3));
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("no alpha channel"), std::string::npos);
}

TEST(HairMask, GrabCutRecoversASyntheticPortraitsHair) {
  for (std::uint64_t seed : {1u, 2u}) {
    const Portrait p = make_portrait(640, seed);
    SegmentSeeds seeds;
    seeds.strokes = p.strokes;
    auto m = segment_hair(p.photo, seeds);
    ASSERT_TRUE(m) << m.error().message;
    ASSERT_EQ(m->width, 640);  // upsampled back from the 512 px segmentation
    ASSERT_EQ(m->height, 640);
    dump("portrait" + std::to_string(seed), p.photo, *m);
    const double score = iou(*m, p.truth);
    EXPECT_GT(score, 0.9) << "seed " << seed;
    // The texture estimate alone, for comparison: grabCut must do at least as well.
    auto field = compute_orientation_field(p.photo);
    ASSERT_TRUE(field);
    auto texture = texture_hair_region(p.photo, *field);
    ASSERT_TRUE(texture);
    EXPECT_GE(score + 0.02, iou(*texture, p.truth)) << "seed " << seed;
  }
}

TEST(HairMask, ScalpOfTheHeadSilhouetteSeedsHairWithoutStrokes) {
  // No strokes: the head's silhouette seeds it. A disc behind (its upper half scalp) and the
  // face nearer the camera over it (not scalp), as a head projects: the face must win over the
  // scalp behind it (painter's order), so skin never seeds the hair's colours.
  const Portrait p = make_portrait(400, 3);
  HeadSilhouette head;
  auto fan = [&](glm::dvec2 c, glm::dvec2 radii, double depth, bool upper_is_scalp) {
    const int first = int(head.points.size());
    head.points.push_back(c);
    head.depth.push_back(depth);
    for (int k = 0; k < 64; ++k) {
      const double a = 2.0 * 3.14159265358979 * k / 64;
      head.points.push_back(c + radii * glm::dvec2(std::cos(a), std::sin(a)));
      head.depth.push_back(depth);
    }
    for (int k = 0; k < 64; ++k) {
      head.triangles.push_back({first, first + 1 + k, first + 1 + (k + 1) % 64});
      const double mid = 2.0 * 3.14159265358979 * (k + 0.5) / 64;
      // y down: the upper half is scalp.
      head.part.push_back(!upper_is_scalp       ? HeadPart::Face
                          : std::sin(mid) < 0.0 ? HeadPart::Scalp
                                                : HeadPart::Body);
    }
  };
  fan({200, 170}, {95, 100}, 0.0, true);        // skull: scalp above its centre
  fan({200, 208}, {68, 96}, 10.0, false);        // face, in front
  SegmentSeeds seeds;
  seeds.head = &head;
  auto m = segment_hair(p.photo, seeds);
  ASSERT_TRUE(m) << m.error().message;
  dump("scalp_seeded", p.photo, *m);
  EXPECT_GT(iou(*m, p.truth), 0.85);
}

TEST(HairMask, AVeilOverTheFrontOfTheFaceIsNotHair) {
  // The portrait with strands drawn faintly over the face (a veil, as the example's photos
  // have): its texture would seed the face as hair; the face of the head's silhouette keeps it
  // probable background, so the mask keeps to the real hair.
  Portrait p = make_portrait(400, 4);
  SyntheticHairParams hp;
  hp.width = hp.height = 400;
  hp.seed = 9;
  hp.angle = 1.5f;
  auto veil = generate_synthetic_hair(hp);
  ASSERT_TRUE(veil);
  const glm::dvec2 face_c(200, 208), face_r(68, 96);
  std::vector<std::uint8_t> face(400 * 400, 0);
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      const glm::dvec2 f = (glm::dvec2(x + 0.5, y + 0.5) - face_c) / face_r;
      if (p.truth[std::size_t(y) * 400 + x] || glm::dot(f, f) > 1.0) continue;
      face[std::size_t(y) * 400 + x] = 1;
      const float v = veil->image.at(x, y, 0);
      for (int c = 0; c < 3; ++c) p.photo.at(x, y, c) = 0.6f * p.photo.at(x, y, c) + 0.3f * v;
    }
  HeadSilhouette head;
  add_face(head, face_c, face_r);
  SegmentSeeds seeds;
  seeds.strokes = p.strokes;
  seeds.head = &head;
  auto m = segment_hair(p.photo, seeds);
  ASSERT_TRUE(m) << m.error().message;
  dump("veil", p.photo, *m);
  std::int64_t face_px = 0, face_hair = 0;
  for (std::size_t i = 0; i < face.size(); ++i) {
    face_px += face[i];
    face_hair += face[i] && m->pixels[i];
  }
  ASSERT_GT(face_px, 10000);
  EXPECT_LT(double(face_hair) / double(face_px), 0.1);
  EXPECT_GT(iou(*m, p.truth), 0.85);
}

TEST(HairMask, SmoothSkinOfTheHairsColourIsNotHairButHairOverSkinIs) {
  // Red hair and fair skin: the face is painted smooth in the hair's own mean colour, so
  // grabCut's colour model cannot tell them apart. The head's silhouette puts skin under the
  // face and under the lengths beside it (a body part, not scalp): over skin only textured
  // hair stays, so the face goes and the strands lying over the skin stay.
  Portrait p = make_portrait(400, 5);
  const glm::dvec2 face_c(200, 208), face_r(68, 96);
  std::vector<std::uint8_t> face(400 * 400, 0);
  glm::dvec3 mean(0.0);
  std::int64_t hair_px = 0;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x)
      if (p.truth[std::size_t(y) * 400 + x]) {
        mean += glm::dvec3(p.photo.at(x, y, 0), p.photo.at(x, y, 1), p.photo.at(x, y, 2));
        ++hair_px;
      }
  mean /= double(hair_px);
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      const glm::dvec2 f = (glm::dvec2(x + 0.5, y + 0.5) - face_c) / face_r;
      if (p.truth[std::size_t(y) * 400 + x] || glm::dot(f, f) > 1.0) continue;
      face[std::size_t(y) * 400 + x] = 1;
      const double shade = 1.05 - 0.1 * glm::dot(f, f);
      for (int c = 0; c < 3; ++c) p.photo.at(x, y, c) = float(mean[c] * shade);
    }
  HeadSilhouette head;
  auto quad = [&](glm::dvec2 lo, glm::dvec2 hi, double depth, HeadPart part) {
    const int first = int(head.points.size());
    for (glm::dvec2 c : {lo, glm::dvec2(hi.x, lo.y), hi, glm::dvec2(lo.x, hi.y)}) {
      head.points.push_back(c);
      head.depth.push_back(depth);
    }
    head.triangles.push_back({first, first + 1, first + 2});
    head.triangles.push_back({first, first + 2, first + 3});
    head.part.push_back(part);
    head.part.push_back(part);
  };
  quad({90, 230}, {310, 400}, 0.0, HeadPart::Body);  // neck and shoulders behind the lengths
  add_face(head, face_c, face_r);
  SegmentSeeds seeds;
  seeds.strokes = p.strokes;
  seeds.head = &head;
  const auto face_share = [&](const HairMask& m) {
    std::int64_t n = 0, in = 0;
    for (std::size_t i = 0; i < face.size(); ++i) n += face[i], in += face[i] && m.pixels[i];
    return double(in) / double(n);
  };
  auto m = segment_hair(p.photo, seeds);
  ASSERT_TRUE(m) << m.error().message;
  dump("red_hair_fair_skin", p.photo, *m);
  // What stays of the face is the band within reach of the hair's texture along its edge
  // (3 px at the segmented size, then upsampled), not the face: without the rule all of it.
  EXPECT_LT(face_share(*m), 0.2);
  EXPECT_GT(iou(*m, p.truth), 0.8);
  // The lengths lying over the body's skin are kept: most of the hair below the face's top.
  std::int64_t lengths = 0, kept = 0;
  for (int y = 240; y < 340; ++y)
    for (int x = 0; x < 400; ++x)
      if (p.truth[std::size_t(y) * 400 + x]) ++lengths, kept += m->pixels[std::size_t(y) * 400 + x];
  ASSERT_GT(lengths, 5000);
  EXPECT_GT(double(kept) / double(lengths), 0.85);
  // Without the rule the colour model takes the face for hair (the test is not vacuous).
  SegmentParams no_rule;
  no_rule.skin_texture_reach = -1;
  auto loose = segment_hair(p.photo, seeds, no_rule);
  ASSERT_TRUE(loose) << loose.error().message;
  EXPECT_GT(face_share(*loose), 0.3);
}

TEST(HairMask, NothingToSeedFailsWithAReason) {
  Image flat = make_image(64, 64, 3);
  std::fill(flat.pixels.begin(), flat.pixels.end(), 0.5f);
  auto m = segment_hair(flat, {});
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().kind, ErrorKind::Internal);
  EXPECT_NE(m.error().message.find("no hair to start from"), std::string::npos)
      << m.error().message;
}

TEST(HairMask, BrushStrokesAddAndRemoveDiscsInOrder) {
  HairMask m{100, 80, std::vector<std::uint8_t>(8000, 0)};
  const MaskBrush add{true, 10.0, {{30.0, 40.0}, {70.0, 40.0}}};
  apply_mask_brush(m, std::span(&add, 1));
  // A 20 px wide band 40 px long with round caps: 40 * 20 + pi * 10^2 = 1114 px.
  EXPECT_NEAR(double(m.count()), 800.0 + 3.14159 * 100.0, 60.0);
  EXPECT_EQ(m.pixels[40 * 100 + 50], 1);
  EXPECT_EQ(m.pixels[40 * 100 + 85], 0);
  EXPECT_EQ(m.pixels[10 * 100 + 50], 0);
  // Remove one end, then add a dab inside what was removed: later strokes win.
  const std::vector<MaskBrush> more = {{false, 15.0, {{70.0, 40.0}}}, {true, 3.0, {{70.0, 40.0}}}};
  apply_mask_brush(m, more);
  EXPECT_EQ(m.pixels[40 * 100 + 70], 1);
  EXPECT_EQ(m.pixels[40 * 100 + 62], 0);
  EXPECT_EQ(m.pixels[40 * 100 + 40], 1);
}

TEST(HairMask, DegenerateMasksAreNamed) {
  HairMask empty{10, 10, std::vector<std::uint8_t>(100, 0)};
  EXPECT_EQ(mask_problem(empty), "the hair mask is empty");
  HairMask full{10, 10, std::vector<std::uint8_t>(100, 1)};
  EXPECT_EQ(mask_problem(full), "the hair mask covers 100% of the photo (more than 97%), so it "
                                "cannot tell hair from background");
  HairMask half = empty;
  std::fill(half.pixels.begin(), half.pixels.begin() + 50, 1);
  EXPECT_EQ(mask_problem(half), "");
}

TEST(HairMask, DistanceMapIsConservativeAndEuclidean) {
  // A 1000 x 600 mask reduced to at most 250 px: factor 4. One hair pixel at (501, 301).
  HairMask m{1000, 600, std::vector<std::uint8_t>(600000, 0)};
  m.pixels[301 * 1000 + 501] = 1;
  const MaskDistance d = mask_distance(m, 250);
  ASSERT_EQ(d.scale, 4.0);
  ASSERT_EQ(d.width, 250);
  ASSERT_EQ(d.height, 150);
  EXPECT_EQ(d.distance_px[75 * 250 + 125], 0.0f);  // the map pixel over it is hair
  EXPECT_NEAR(d.distance_px[75 * 250 + 125 + 30], 30.0f, 0.01f);
  EXPECT_NEAR(d.distance_px[(75 + 40) * 250 + 125 + 30], 50.0f, 0.5f);
}

}  // namespace
}  // namespace coif::imaging
