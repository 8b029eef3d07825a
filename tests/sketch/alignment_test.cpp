#include "coif/sketch/alignment.h"

#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace coif::sketch {
namespace {

project::Alignment known() {
  project::Alignment a;
  a.scale = 0.047;
  a.rotation = 17.5;
  a.translation = {-12.0, 20.5};
  return a;
}

std::vector<project::Landmark> landmarks_of(const project::Alignment& a,
                                            const std::vector<glm::dvec2>& photo,
                                            double noise = 0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise > 0 ? noise : 1.0);
  std::vector<project::Landmark> out;
  for (const auto& p : photo) {
    project::Landmark l;
    l.photo = p;
    l.head = project::photo_to_head(a, p);
    if (noise > 0) l.head += glm::dvec2{n(rng), n(rng)};
    out.push_back(l);
  }
  return out;
}

double sse(const project::Alignment& a, const std::vector<project::Landmark>& lm) {
  double s = 0;
  for (const auto& l : lm) {
    const double e = glm::length(project::photo_to_head(a, l.photo) - l.head);
    s += e * e;
  }
  return s;
}

TEST(Alignment, RecoversAKnownSimilarityExactly) {
  const auto a = known();
  for (std::size_t n : {2u, 3u, 4u}) {
    std::vector<glm::dvec2> photo{{120, 80}, {900, 1300}, {400, 1100}, {1000, 200}};
    photo.resize(n);
    auto fit = fit_similarity(landmarks_of(a, photo));
    ASSERT_TRUE(fit) << fit.error().message;
    EXPECT_NEAR(fit->alignment.scale, a.scale, 1e-12) << n;
    EXPECT_NEAR(fit->alignment.rotation, a.rotation, 1e-9) << n;
    EXPECT_NEAR(fit->alignment.translation.x, a.translation.x, 1e-9) << n;
    EXPECT_NEAR(fit->alignment.translation.y, a.translation.y, 1e-9) << n;
    EXPECT_LT(fit->rms_cm, 1e-9);
  }
}

TEST(Alignment, RecoversLargeRotations) {
  for (double rot : {-179.0, -90.0, 135.0, 180.0}) {
    auto a = known();
    a.rotation = rot;
    auto fit = fit_similarity(landmarks_of(a, {{10, 10}, {500, 40}, {200, 700}}));
    ASSERT_TRUE(fit);
    const double d = std::remainder(fit->alignment.rotation - rot, 360.0);
    EXPECT_NEAR(d, 0, 1e-9) << rot;
  }
}

TEST(Alignment, NoisyLandmarksGiveTheLeastSquaresFit) {
  const auto a = known();
  const auto lm = landmarks_of(a, {{120, 80}, {900, 1300}, {400, 1100}, {1000, 200}}, 0.05, 7);
  auto fit = fit_similarity(lm);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->alignment.scale, a.scale, 0.002);
  EXPECT_NEAR(fit->alignment.rotation, a.rotation, 0.5);
  EXPECT_GT(fit->rms_cm, 0.0);
  EXPECT_LT(fit->rms_cm, 0.2);
  // Optimality: any small change of the parameters makes the residual worse.
  const double best = sse(fit->alignment, lm);
  for (int k = 0; k < 4; ++k)
    for (double sign : {-1.0, 1.0}) {
      project::Alignment b = fit->alignment;
      const double h = 1e-4;
      if (k == 0) b.scale *= 1 + sign * h;
      if (k == 1) b.rotation += sign * h * 57.3;
      if (k == 2) b.translation.x += sign * h * 10;
      if (k == 3) b.translation.y += sign * h * 10;
      EXPECT_GT(sse(b, lm), best) << "parameter " << k;
    }
  EXPECT_NEAR(best, fit->rms_cm * fit->rms_cm * 4, 1e-12);
}

TEST(Alignment, RefusesDegenerateLandmarks) {
  const auto a = known();
  auto one = fit_similarity(landmarks_of(a, {{1, 2}}), "views[0].alignment.landmarks");
  ASSERT_FALSE(one);
  EXPECT_NE(one.error().message.find("views[0].alignment.landmarks"), std::string::npos);
  EXPECT_NE(one.error().message.find("at least 2"), std::string::npos);
  EXPECT_FALSE(fit_similarity({}));
  auto same_photo = landmarks_of(a, {{5, 5}, {5, 5}, {5, 5}});
  same_photo[1].head += glm::dvec2{1, 0};
  auto r = fit_similarity(same_photo);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("photo points"), std::string::npos);
  auto same_head = landmarks_of(a, {{5, 5}, {50, 5}});
  same_head[1].head = same_head[0].head;
  r = fit_similarity(same_head);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("head points"), std::string::npos);
  auto nan = landmarks_of(a, {{5, 5}, {50, 5}});
  nan[1].photo.x = std::nan("");
  EXPECT_FALSE(fit_similarity(nan));
}

TEST(Alignment, LandmarksWinOverTheNumbers) {
  auto a = known();
  project::Alignment stored;  // scale 1, rotation 0: stale numbers
  stored.landmarks = landmarks_of(a, {{0, 0}, {100, 0}, {0, 100}});
  auto r = resolve_alignment(stored, "views[1].alignment");
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->alignment.scale, a.scale, 1e-12);
  auto plain = resolve_alignment(a);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->alignment, a);
  project::Alignment bad;
  bad.scale = 0;
  auto e = resolve_alignment(bad, "views[1].alignment");
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("views[1].alignment.scale"), std::string::npos);
}

TEST(Alignment, DirectionsMapByTheLinearPart) {
  const auto a = known();
  const glm::dvec2 p{300, 200}, d{3, -4};
  const glm::dvec2 expect = project::photo_to_head(a, p + d) - project::photo_to_head(a, p);
  EXPECT_NEAR(glm::length(photo_to_head_direction(a, d) - expect), 0, 1e-12);
}

}  // namespace
}  // namespace coif::sketch
