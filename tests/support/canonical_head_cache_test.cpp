// The test-side canonical head cache (canonical_head_cache.h) must hand out exactly the head
// HeadModel::canonical() builds, and must never trust a file that is not its own.
#include "support/canonical_head_cache.h"

#include <gtest/gtest.h>

#include <fstream>
#include <glm/geometric.hpp>
#include <random>

#include "support/temp_dir.h"

namespace coif::test {
namespace {

using canonical_cache_detail::ExeKey;
using canonical_cache_detail::read_cache;
using canonical_cache_detail::write_cache;

void expect_same_mesh(const head::CanonicalHead& a, const head::CanonicalHead& b) {
  ASSERT_EQ(a.mesh.n_vertices(), b.mesh.n_vertices());
  ASSERT_EQ(a.mesh.n_faces(), b.mesh.n_faces());
  for (auto v : a.mesh.vertices()) {
    ASSERT_EQ(a.mesh.point(v), b.mesh.point(head::TriMesh::VertexHandle(v.idx()))) << v.idx();
    ASSERT_EQ(a.mesh.normal(v), b.mesh.normal(head::TriMesh::VertexHandle(v.idx()))) << v.idx();
  }
  for (auto f : a.mesh.faces()) {
    std::vector<int> fa, fb;
    for (auto v : a.mesh.fv_range(f)) fa.push_back(v.idx());
    for (auto v : b.mesh.fv_range(head::TriMesh::FaceHandle(f.idx()))) fb.push_back(v.idx());
    ASSERT_EQ(fa, fb) << "face " << f.idx();
  }
  EXPECT_EQ(a.scalp_face, b.scalp_face);
}

TEST(CanonicalHeadCache, ReadsBackWhatItBuilds) {
  const head::CanonicalHead built = head::build_canonical_head();
  TempDir dir;
  const ExeKey key{123, 456, 789};
  write_cache(dir / "head.bin", key, built);
  auto read = read_cache(dir / "head.bin", key);
  ASSERT_TRUE(read);
  expect_same_mesh(built, *read);
  // And the process-wide cached head answers queries like the real canonical head.
  auto real = head::HeadModel::canonical();
  ASSERT_TRUE(real) << real.error().message;
  const head::HeadModel& cached = cached_canonical_head();
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 p(u(rng), u(rng) + 10.0, u(rng));
    ASSERT_EQ(real->inside(p), cached.inside(p)) << i;
    const auto a = real->closest(p), b = cached.closest(p);
    ASSERT_EQ(a.face, b.face) << i;
    ASSERT_NEAR(a.distance, b.distance, 1e-12) << i;
    const glm::dvec2 uv(std::abs(u(rng)) / 30.0, std::abs(u(rng)) / 30.0);
    const auto sa = real->uv_to_scalp(uv), sb = cached.uv_to_scalp(uv);
    ASSERT_EQ(sa.has_value(), sb.has_value()) << i;
    if (sa) {
      ASSERT_NEAR(glm::distance(sa->point, sb->point), 0.0, 1e-9) << i;
    }
  }
}

TEST(CanonicalHeadCache, RefusesAnotherExecutablesOrADamagedFile) {
  const head::CanonicalHead built = head::build_canonical_head();
  TempDir dir;
  const ExeKey key{1, 2, 3};
  write_cache(dir / "head.bin", key, built);
  EXPECT_FALSE(read_cache(dir / "head.bin", ExeKey{1, 2, 4}));  // relinked executable
  EXPECT_FALSE(read_cache(dir / "missing.bin", key));
  // Truncated: every prefix shorter than the file is refused, never half a mesh.
  const auto size = std::filesystem::file_size(dir / "head.bin");
  for (std::uintmax_t cut : {std::uintmax_t{0}, std::uintmax_t{7}, std::uintmax_t{40},
                             size / 2, size - 1}) {
    std::filesystem::copy_file(dir / "head.bin", dir / "cut.bin",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(dir / "cut.bin", cut);
    EXPECT_FALSE(read_cache(dir / "cut.bin", key)) << cut << " of " << size << " bytes";
  }
  // A face index past the vertices (a flipped high byte in the first face) is refused.
  {
    std::fstream f(dir / "head.bin", std::ios::in | std::ios::out | std::ios::binary);
    const std::streamoff first_face =
        8 + 5 * 8 + static_cast<std::streamoff>(built.mesh.n_vertices()) * 24;
    f.seekp(first_face + 3);
    f.put(static_cast<char>(0x7f));
  }
  EXPECT_FALSE(read_cache(dir / "head.bin", key));
}

}  // namespace
}  // namespace coif::test
