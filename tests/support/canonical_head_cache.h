#pragma once
// The canonical head for tests, built once per test executable instead of once per test.
//
// ctest starts one process per test (gtest_discover_tests), so a static in the process is
// rebuilt by every test, and build_canonical_head() costs about 0.3 s of CPU. The first process
// writes the built mesh (points, faces, scalp flags: the whole output of build_canonical_head)
// to a file beside the test executable; later processes read it (a few milliseconds) and make
// the HeadModel from it exactly as HeadModel::canonical() does. The file is keyed by the
// executable's size, modification time and inode, so a relinked test (new head code) never
// reads a stale head; writes go to a temporary file renamed into place, so parallel tests never
// see half a file. Anything unexpected (no /proc, an unreadable or foreign file) falls back to
// building the head. CanonicalHeadCache.ReadsBackWhatItBuilds checks that a read head equals a
// built one.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "coif/head/canonical_head.h"
#include "coif/head/head_model.h"

namespace coif::test {

namespace canonical_cache_detail {

inline constexpr char kMagic[8] = {'C', 'O', 'I', 'F', 'C', 'H', '1', '\n'};

struct ExeKey {
  std::uint64_t size = 0, inode = 0;
  std::int64_t mtime_ns = 0;
  bool operator==(const ExeKey&) const = default;
};

inline std::optional<ExeKey> exe_key() {
  struct stat st {};
  if (::stat("/proc/self/exe", &st) != 0) return std::nullopt;
  return ExeKey{static_cast<std::uint64_t>(st.st_size), static_cast<std::uint64_t>(st.st_ino),
                static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

inline std::filesystem::path cache_path() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path() / (exe.filename().string() + ".canonical_head.bin");
}

template <class T>
void put(std::ofstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(std::ifstream& in, T& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

inline void write_cache(const std::filesystem::path& path, const ExeKey& key,
                        const head::CanonicalHead& h) {
  const auto tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return;
    out.write(kMagic, sizeof kMagic);
    put(out, key.size);
    put(out, key.inode);
    put(out, key.mtime_ns);
    put(out, static_cast<std::uint64_t>(h.mesh.n_vertices()));
    put(out, static_cast<std::uint64_t>(h.mesh.n_faces()));
    for (auto v : h.mesh.vertices()) put(out, h.mesh.point(v));
    for (auto f : h.mesh.faces())
      for (auto v : h.mesh.fv_range(f)) put(out, static_cast<std::uint32_t>(v.idx()));
    out.write(reinterpret_cast<const char*>(h.scalp_face.data()),
              static_cast<std::streamsize>(h.scalp_face.size()));
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      return;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

inline std::optional<head::CanonicalHead> read_cache(const std::filesystem::path& path,
                                                     const ExeKey& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  char magic[sizeof kMagic];
  ExeKey stored;
  std::uint64_t nv = 0, nf = 0;
  if (!in.read(magic, sizeof magic) || !std::equal(magic, magic + sizeof magic, kMagic) ||
      !get(in, stored.size) || !get(in, stored.inode) || !get(in, stored.mtime_ns) ||
      !(stored == key) || !get(in, nv) || !get(in, nf) || nv > (1u << 24) || nf > (1u << 25))
    return std::nullopt;
  head::CanonicalHead h;
  std::vector<head::TriMesh::VertexHandle> vs(nv);
  for (auto& vh : vs) {
    head::TriMesh::Point p;
    if (!get(in, p)) return std::nullopt;
    vh = h.mesh.add_vertex(p);
  }
  for (std::uint64_t f = 0; f < nf; ++f) {
    std::uint32_t i[3];
    for (auto& x : i)
      if (!get(in, x) || x >= nv) return std::nullopt;
    if (!h.mesh.add_face(vs[i[0]], vs[i[1]], vs[i[2]]).is_valid()) return std::nullopt;
  }
  h.scalp_face.resize(nf);
  if (!in.read(reinterpret_cast<char*>(h.scalp_face.data()), static_cast<std::streamsize>(nf)))
    return std::nullopt;
  h.mesh.update_normals();
  return h;
}

}  // namespace canonical_cache_detail

/// build_canonical_head(), read from this executable's cache file when it holds this
/// executable's head, built (and the file written) otherwise.
/// COIF_TEST_HEAD_CACHE=0 in the environment builds the head in every process, as before the
/// cache (to measure what it saves: docs/benchmarks.md).
inline head::CanonicalHead cached_canonical_mesh() {
  using namespace canonical_cache_detail;
  const char* enabled = std::getenv("COIF_TEST_HEAD_CACHE");
  if (enabled && std::string_view(enabled) == "0") return head::build_canonical_head();
  const auto key = exe_key();
  const auto path = cache_path();
  if (key && !path.empty()) {
    if (auto h = read_cache(path, *key)) return std::move(*h);
  }
  head::CanonicalHead h = head::build_canonical_head();
  if (key && !path.empty()) write_cache(path, *key, h);
  return h;
}

/// HeadModel::canonical() made from cached_canonical_mesh(), as canonical() makes it.
inline Result<head::HeadModel> make_cached_canonical_head() {
  head::CanonicalHead h = cached_canonical_mesh();
  return head::HeadModel::from_mesh(std::move(h.mesh), std::move(h.scalp_face),
                                    head::canonical_scalp_center(), "canonical head");
}

/// make_cached_canonical_head(), once per process.
inline const head::HeadModel& cached_canonical_head() {
  static const head::HeadModel* model = [] {
    auto m = make_cached_canonical_head();
    if (!m) {
      ADD_FAILURE() << m.error().message;
      std::abort();
    }
    return new head::HeadModel(std::move(*m));
  }();
  return *model;
}

}  // namespace coif::test
