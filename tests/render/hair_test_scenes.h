#pragma once
// Procedural scenes for the render tests: a UV-sphere "head" and analytic strand sets over it
// (straight, wavy, curly), all from explicit seeds, so every run builds the same data.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/growth/strands.h"
#include "coif/render/hair_renderer.h"

namespace coif::render::testing {

struct SphereMesh {
  std::vector<glm::vec3> positions;  ///< cm
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
};

/// UV sphere of `radius` cm around `centre` with `rings` x `segments` quads.
SphereMesh make_sphere(glm::vec3 centre, float radius, int rings = 32, int segments = 48);

enum class HairStyle { Straight, Wavy, Curly };

/// `count` strands rooted on the upper part of a sphere of `head_radius` at the origin (a
/// hairline leaves the face, +z, free), combed down over the sphere and hanging under gravity;
/// wavy adds a sideways sine, curly a helix around the path. Radius per point `fibre_radius` cm
/// (tapering to 40% at the tip).
Strands make_hair(HairStyle style, int count, float head_radius, std::uint32_t seed,
                  float fibre_radius = 0.03f);

/// The scene view of a sphere and strands (non-owning).
Scene make_scene(const Strands* strands, const SphereMesh* head);

}  // namespace coif::render::testing
