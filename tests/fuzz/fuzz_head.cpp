// libFuzzer harness: a user's head mesh (OBJ, PLY, OFF, STL through OpenMesh) through read_mesh,
// and, when it reads and is small, through HeadModel::load with the upper half of its vertices as
// the scalp (scalp flags, body parts, scalp parameterisation, the AABB tree).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "coif/head/head_model.h"
#include "coif/head/mesh_io.h"
#include "scratch_file.h"

namespace {

// The extension OpenMesh dispatches on, from the bytes as a file manager would guess it.
const char* extension_for(const std::uint8_t* data, std::size_t size) {
  const std::string_view s(reinterpret_cast<const char*>(data), std::min<std::size_t>(size, 8));
  if (s.starts_with("ply")) return ".ply";
  if (s.starts_with("OFF") || s.starts_with("COFF") || s.starts_with("NOFF") ||
      s.starts_with("STOFF") || s.starts_with("CNOFF"))
    return ".off";
  if (s.starts_with("solid")) return ".stl";
  if (size >= 84) {  // binary STL: an 80-byte header, a count, 50 bytes per triangle
    std::uint32_t n = 0;
    std::memcpy(&n, data + 80, 4);
    if (84 + 50ull * n == size) return ".stl";
  }
  return ".obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coif::head;
  const auto path = coif::fuzz::write_scratch(data, size, extension_for(data, size));
  auto file = read_mesh(path);
  if (!file) return 0;
  const TriMesh& mesh = file->mesh;
  if (mesh.n_faces() == 0) __builtin_trap();  // read_mesh refuses meshes without faces
  if (mesh.n_faces() > 2000) return 0;        // keep executions fast; the reader ran already
  std::vector<double> ys;
  for (auto v : mesh.vertices()) ys.push_back(mesh.point(v)[1]);
  std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
  const double mid = ys[ys.size() / 2];
  ScalpSpec spec;
  for (auto v : mesh.vertices())
    if (mesh.point(v)[1] >= mid) spec.vertices.push_back(v.idx());
  auto head = HeadModel::load(path, spec);
  if (head) {
    const auto lo = head->bounds_min(), hi = head->bounds_max();
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) __builtin_trap();
  }
  return 0;
}
