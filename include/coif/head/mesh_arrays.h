#pragma once
// A triangle mesh as the flat arrays GPU code and drawing code take: #V positions (cm) and
// #T*3 vertex indices, in the mesh's vertex and face order.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/head/mesh.h"

namespace coif::head {

struct MeshArrays {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
};

MeshArrays mesh_arrays(const TriMesh& mesh);

}  // namespace coif::head
