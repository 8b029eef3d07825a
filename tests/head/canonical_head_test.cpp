#include "coif/head/canonical_head.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "coif/head/mesh_check.h"
#include "test_support.h"

namespace coif::head {
namespace {

using testing::canonical_model;
using testing::G;

TEST(CanonicalHead, BuildsBitIdenticallyTwice) {
  const auto t0 = std::chrono::steady_clock::now();
  const CanonicalHead a = build_canonical_head();
  const auto t1 = std::chrono::steady_clock::now();
  const CanonicalHead b = build_canonical_head();
  std::printf("[ timing ] canonical head: %zu triangles, %zu vertices, built in %.3f s\n",
              a.mesh.n_faces(), a.mesh.n_vertices(), std::chrono::duration<double>(t1 - t0).count());
  ASSERT_EQ(a.mesh.n_vertices(), b.mesh.n_vertices());
  ASSERT_EQ(a.mesh.n_faces(), b.mesh.n_faces());
  EXPECT_EQ(a.scalp_face, b.scalp_face);
  for (auto v : a.mesh.vertices()) {
    const auto& p = a.mesh.point(v);
    const auto& q = b.mesh.point(v);
    ASSERT_EQ(std::memcmp(&p, &q, sizeof(p)), 0) << "vertex " << v.idx();
  }
  for (auto f : a.mesh.faces()) {
    auto ia = a.mesh.cfv_begin(f);
    auto ib = b.mesh.cfv_begin(TriMesh::FaceHandle(f.idx()));
    for (int k = 0; k < 3; ++k, ++ia, ++ib) ASSERT_EQ(ia->idx(), ib->idx()) << "face " << f.idx();
  }
}

TEST(CanonicalHead, IsAClosedOrientedManifoldSphere) {
  const TriMesh& mesh = canonical_model().mesh();
  const MeshCheck c = check_mesh(mesh);
  EXPECT_EQ(c.boundary_edges, 0u);
  EXPECT_EQ(c.nonmanifold_vertices, 0u);
  EXPECT_EQ(c.nonfinite_vertices, 0u);
  EXPECT_EQ(c.degenerate_faces, 0u);
  EXPECT_EQ(c.isolated_vertices, 0u);
  EXPECT_EQ(c.euler_characteristic, 2);
  // Every edge has exactly two faces, every vertex's faces form one closed fan.
  for (auto e : mesh.edges()) {
    ASSERT_TRUE(mesh.face_handle(mesh.halfedge_handle(e, 0)).is_valid());
    ASSERT_TRUE(mesh.face_handle(mesh.halfedge_handle(e, 1)).is_valid());
  }
  std::vector<int> uses(mesh.n_vertices(), 0);
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f)) ++uses[static_cast<std::size_t>(v.idx())];
  for (auto v : mesh.vertices()) {
    int fan = 0;
    for (auto f : mesh.vf_range(v)) {
      (void)f;
      ++fan;
    }
    ASSERT_EQ(fan, uses[static_cast<std::size_t>(v.idx())]) << "vertex " << v.idx();
  }
  // Outward orientation and a plausible bust volume (head ~4 L, torso ~15 L).
  std::printf("[ info ] volume %.2f L, area %.0f cm^2\n", c.signed_volume / 1000.0, c.area);
  EXPECT_GT(c.signed_volume, 10000.0);
  EXPECT_LT(c.signed_volume, 35000.0);
}

TEST(CanonicalHead, TriangleCountAndQuality) {
  const TriMesh& mesh = canonical_model().mesh();
  EXPECT_GE(mesh.n_faces(), 18000u);
  EXPECT_LE(mesh.n_faces(), 40000u);
  std::size_t poor = 0;
  double worst = 180.0;
  for (auto f : mesh.faces()) {
    glm::dvec3 p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) p[k++] = G(mesh.point(v));
    double smallest = 180.0;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 a = glm::normalize(p[(i + 1) % 3] - p[i]), b = glm::normalize(p[(i + 2) % 3] - p[i]);
      smallest = std::min(smallest, std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * 180.0 / M_PI);
    }
    worst = std::min(worst, smallest);
    poor += smallest < 15.0;
  }
  std::printf("[ info ] %zu of %zu triangles have an angle under 15 deg (smallest %.2f deg)\n", poor,
              mesh.n_faces(), worst);
  EXPECT_LT(static_cast<double>(poor), 0.02 * static_cast<double>(mesh.n_faces()));
}

// The first surface point along a ray (the ray must hit).
glm::dvec3 hit_point(const HeadModel& m, glm::dvec3 origin, glm::dvec3 dir) {
  const auto hit = m.ray_cast(origin, dir);
  EXPECT_TRUE(hit.has_value()) << "ray from " << origin.x << " " << origin.y << " " << origin.z;
  return hit ? hit->point : origin;
}

TEST(CanonicalHead, AdultProportions) {
  const HeadModel& m = canonical_model();
  const glm::dvec3 lo = m.bounds_min(), hi = m.bounds_max();
  EXPECT_NEAR(hi.y, 11.0, 0.5) << "top of the head";
  EXPECT_NEAR(lo.y, -40.0, 0.5) << "bottom of the torso";
  EXPECT_NEAR(hi.x - lo.x, 40.0, 2.5) << "shoulder width";
  // Head width above the ears and depth from forehead to the back, by ray casts.
  // Head width just above the ears, depth at the brow (glabella to the back of the head).
  const double left = hit_point(m, {30, 4, -1}, {-1, 0, 0}).x;
  const double right = hit_point(m, {-30, 4, -1}, {1, 0, 0}).x;
  EXPECT_NEAR(left - right, 15.0, 1.0) << "head width";
  EXPECT_NEAR(left + right, 0.0, 0.05) << "left-right symmetry";
  const double front = hit_point(m, {0, 3, 30}, {0, 0, -1}).z;
  const double back = hit_point(m, {0, 3, -30}, {0, 0, 1}).z;
  EXPECT_NEAR(front - back, 19.5, 1.2) << "head depth";
  // Chin: cast upward from in front of the neck.
  const auto under_chin = m.ray_cast({0, -16, 7.0}, {0, 1, 0});
  ASSERT_TRUE(under_chin.has_value());
  EXPECT_NEAR(under_chin->point.y, -12.0, 0.8) << "chin";
  EXPECT_GE(under_chin->point.y - lo.y, 25.0);
  EXPECT_LE(under_chin->point.y - lo.y, 30.0);
  // Nose tip: the frontmost point, in the middle of the face.
  const auto nose = m.ray_cast({0, -1.8, 30}, {0, 0, -1});
  ASSERT_TRUE(nose.has_value());
  EXPECT_NEAR(nose->point.z, 10.8, 0.7) << "nose tip";
  EXPECT_GT(nose->point.z, hit_point(m, {0, -4.0, 30}, {0, 0, -1}).z + 0.5) << "nose stands out";
  EXPECT_GT(nose->point.z, hit_point(m, {2.0, 0.0, 30}, {0, 0, -1}).z + 1.0) << "nose before the eyes";
  // Neck narrower than the head.
  const double neck_left = hit_point(m, {30, -13, -1.5}, {-1, 0, 0}).x;
  EXPECT_GT(neck_left, 4.5) << "neck half-width";
  EXPECT_LT(neck_left, 7.0) << "neck half-width";
}

}  // namespace
}  // namespace coif::head
