#pragma once
// Deterministic test hair and a small head mesh for the io tests (no randomness: every run and
// every format sees the same numbers).
#include <cmath>
#include <cstdint>
#include <unistd.h>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/growth/strands.h"
#include "coif/io/options.h"

namespace coif::io::test {

/// `count` strands of different lengths (3..9 points), curling down from a scalp-like dome,
/// with radii varying along each strand; colours when asked. Positions in cm.
inline Strands sample_strands(int count = 7, bool with_color = false) {
  Strands s;
  for (int i = 0; i < count; ++i) {
    const int n = 3 + (i * 5) % 7;
    std::vector<glm::vec3> p;
    std::vector<float> r;
    std::vector<glm::vec3> c;
    const float a = 0.9f * static_cast<float>(i);
    for (int k = 0; k < n; ++k) {
      const float t = static_cast<float>(k) / static_cast<float>(n - 1);
      p.push_back({8.0f * std::cos(a) + 0.7f * std::sin(6.0f * t), 9.5f - 14.0f * t,
                   8.0f * std::sin(a) + 0.7f * std::cos(6.0f * t) - 1.25f});
      r.push_back(0.004f * (1.0f - 0.6f * t) + 0.0001f * static_cast<float>(i));
      if (with_color) c.push_back({0.30f + 0.05f * t, 0.20f, 0.10f + 0.01f * static_cast<float>(i)});
    }
    s.add_strand(p, r, c);
  }
  return s;
}

/// A UV sphere of radius 9 cm centred at (0, 1, 0): a stand-in head for the "head node" export.
struct SampleMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> triangles;
  MeshView view() const { return {positions, triangles, {}}; }
};

inline SampleMesh sample_head(int rings = 8, int segments = 12) {
  SampleMesh m;
  const float pi = 3.14159265358979f;
  m.positions.push_back({0.0f, 10.0f, 0.0f});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const float th = pi * r / rings, ph = 2.0f * pi * s / segments;
      m.positions.push_back({9.0f * std::sin(th) * std::cos(ph), 1.0f + 9.0f * std::cos(th),
                             -9.0f * std::sin(th) * std::sin(ph)});
    }
  m.positions.push_back({0.0f, -8.0f, 0.0f});
  auto ring = [&](int r, int s) { return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments)); };
  const auto bottom = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int s = 0; s < segments; ++s) m.triangles.insert(m.triangles.end(), {0u, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.insert(m.triangles.end(), {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      m.triangles.insert(m.triangles.end(), {ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  for (int s = 0; s < segments; ++s)
    m.triangles.insert(m.triangles.end(), {ring(rings - 1, s), bottom, ring(rings - 1, s + 1)});
  return m;
}

/// A fresh empty folder for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("coif-io-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace coif::io::test
