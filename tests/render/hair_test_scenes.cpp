#include "hair_test_scenes.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

namespace coif::render::testing {

SphereMesh make_sphere(glm::vec3 centre, float radius, int rings, int segments) {
  SphereMesh m;
  const float pi = 3.14159265358979f;
  for (int r = 0; r <= rings; ++r) {
    const float theta = pi * float(r) / float(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * pi * float(s) / float(segments);
      const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi)};
      m.positions.push_back(centre + radius * n);
      m.normals.push_back(n);
    }
  }
  const auto at = [&](int r, int s) { return std::uint32_t(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s)
      m.indices.insert(m.indices.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s),
                                         at(r + 1, s + 1), at(r, s + 1)});
  return m;
}

Strands make_hair(HairStyle style, int count, float head_radius, std::uint32_t seed,
                  float fibre_radius) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  Strands out;
  const float pi = 3.14159265358979f;
  const float step = style == HairStyle::Curly ? 0.2f : 0.4f;
  int made = 0;
  std::vector<glm::vec3> path;
  std::vector<float> radii;
  while (made < count) {
    // Uniform directions on the sphere, kept on the scalp: the top and back, with a hairline
    // above the face (+z).
    const float y = u01(rng) * 2.0f - 1.0f;
    const float phi = 2.0f * pi * u01(rng);
    const float rxz = std::sqrt(std::max(0.0f, 1.0f - y * y));
    const glm::vec3 d{rxz * std::cos(phi), y, rxz * std::sin(phi)};
    if (d.y < -0.1f) continue;                // below the ears
    if (d.z > 0.25f && d.y < 0.55f) continue;  // the face
    if (d.z > -0.2f && d.y < 0.15f && std::abs(d.x) > 0.6f && d.z > 0.0f) continue;
    ++made;
    const float layer = head_radius + 0.15f + 0.9f * u01(rng) * u01(rng);
    const float length = 13.0f + 6.0f * u01(rng);
    glm::vec3 p = d * layer;
    path.clear();
    path.push_back(p);
    // Comb: gravity, pushed back over the top for strands in front, parted sideways.
    for (float s = 0.0f; s < length; s += step) {
      glm::vec3 f{0.0f, -1.0f, 0.0f};
      const glm::vec3 n = glm::normalize(p);
      if (p.y > -2.0f) {
        f += glm::vec3(0.0f, 0.0f, -1.6f) * std::max(0.0f, n.z + 0.35f);
        f += glm::vec3(n.x > 0.0f ? 0.8f : -0.8f, 0.0f, 0.0f) * std::max(0.0f, n.y);
        f -= glm::dot(f, n) * n;  // slide along the sphere
      }
      if (glm::length(f) < 1e-4f) f = {0.0f, -1.0f, 0.0f};
      p += step * glm::normalize(f);
      if (glm::length(p) < layer) p = glm::normalize(p) * layer;  // stay outside the head
      path.push_back(p);
    }
    // Style offsets in a frame around the path.
    // Neighbouring strands wave together (a phase that varies smoothly over the scalp, plus a
    // little jitter); curls are independent.
    const float phase = style == HairStyle::Wavy ? 3.0f * d.x + 2.0f * d.z + 0.4f * u01(rng)
                                                 : 2.0f * pi * u01(rng);
    std::vector<glm::vec3> styled(path.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
      const glm::vec3 t = glm::normalize(path[std::min(i + 1, path.size() - 1)] -
                                         path[i > 0 ? i - 1 : 0]);
      glm::vec3 side = glm::cross(t, glm::normalize(path[i]));
      if (glm::length(side) < 1e-4f) side = glm::cross(t, glm::vec3(1, 0, 0));
      side = glm::normalize(side);
      const glm::vec3 out_dir = glm::normalize(glm::cross(side, t));
      const float s = float(i) * step;
      const float ramp = std::min(1.0f, s / 3.0f);  // roots stay on the scalp
      glm::vec3 offset{0.0f};
      // Waves follow the height, not the distance from the root, so strands rooted at different
      // heights stay in phase where they hang side by side.
      if (style == HairStyle::Wavy) offset = side * (0.6f * ramp * std::sin(1.4f * path[i].y + phase));
      if (style == HairStyle::Curly) {
        const float a = s * 3.0f + phase;
        offset = ramp * 0.55f * (side * std::cos(a) + out_dir * std::sin(a));
      }
      styled[i] = path[i] + offset;
    }
    if (style == HairStyle::Curly) {
      // Curls shorten the strand: keep the part above the shoulders.
      styled.resize(std::min<std::size_t>(styled.size(), 70));
    }
    radii.resize(styled.size());
    for (std::size_t i = 0; i < styled.size(); ++i)
      radii[i] = fibre_radius * (1.0f - 0.6f * float(i) / float(styled.size() - 1));
    out.add_strand(styled, radii);
  }
  return out;
}

Scene make_scene(const Strands* strands, const SphereMesh* head) {
  Scene s;
  s.strands = strands;
  if (head) {
    s.head_positions = head->positions;
    s.head_normals = head->normals;
    s.head_indices = head->indices;
  }
  return s;
}

}  // namespace coif::render::testing
