#include "coif/io/hair_sidecar.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bytes.h"
#include "coif/io/atomic_file.h"
#include "coif/version.h"

namespace coif::io {
using namespace detail;
namespace fs = std::filesystem;

fs::path sidecar_json_path(const fs::path& hair) {
  fs::path p = hair;
  p += ".json";
  return p;
}

fs::path sidecar_head_path(const fs::path& hair) {
  fs::path p = hair;
  p.replace_extension(".head.ply");
  return p;
}

Result<std::vector<std::uint8_t>> encode_head_ply(const SidecarHead& head) {
  const std::size_t V = head.mesh.positions.size(), T = head.mesh.triangles.size() / 3;
  if (head.mesh.triangles.size() % 3 != 0 || head.mesh.normals.size() != V ||
      head.uv.size() != V || head.scalp_face.size() != T)
    return internal_error(fmt::format(
        "head for the sidecar: {} positions, {} normals, {} uvs, {} triangle indices and {} scalp "
        "flags do not agree",
        V, head.mesh.normals.size(), head.uv.size(), head.mesh.triangles.size(),
        head.scalp_face.size()));
  for (std::size_t i = 0; i < head.mesh.triangles.size(); ++i)
    if (head.mesh.triangles[i] >= V)
      return internal_error(fmt::format("head for the sidecar: triangle {} uses vertex {} of {}",
                                        i / 3, head.mesh.triangles[i], V));

  const std::string header = fmt::format(
      "ply\nformat binary_little_endian 1.0\n"
      "comment Coif {}: head mesh, cm, +y up; s t = scalp uv (coif/head/scalp_uv.h)\n"
      "element vertex {}\n"
      "property float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "property float s\nproperty float t\n"
      "element face {}\n"
      "property list uchar uint vertex_indices\nproperty uchar scalp\n"
      "end_header\n",
      COIF_VERSION_STRING, V, T);
  std::vector<std::uint8_t> out(header.begin(), header.end());
  out.reserve(out.size() + 32 * V + 14 * T);
  for (std::size_t v = 0; v < V; ++v) {
    const glm::vec3 p = head.mesh.positions[v], n = head.mesh.normals[v];
    for (float f : {p.x, p.y, p.z, n.x, n.y, n.z, head.uv[v].x, head.uv[v].y}) put_f32(out, f);
  }
  for (std::size_t t = 0; t < T; ++t) {
    out.push_back(3);
    for (int k = 0; k < 3; ++k) put_u32(out, head.mesh.triangles[3 * t + k]);
    out.push_back(head.scalp_face[t] ? 1 : 0);
  }
  return out;
}

Status write_hair_sidecar(const HairSidecar& s) {
  nlohmann::json j = {{"format", "coif-hair-sidecar"},
                      {"version", kHairSidecarVersion},
                      {"generator", std::string("Coif ") + COIF_VERSION_STRING},
                      {"hair", s.hair.filename().string()},
                      {"units", "cm"},
                      {"up", "+y"},
                      {"strand_count", s.strand_count},
                      {"point_count", s.point_count},
                      {"hair_color", {s.hair_color.x, s.hair_color.y, s.hair_color.z}},
                      {"project", s.project.empty() ? std::string()
                                                    : fs::absolute(s.project).lexically_normal().string()}};
  if (s.head) {
    auto bytes = encode_head_ply(*s.head);
    if (!bytes) return bytes.error();
    const fs::path ply = sidecar_head_path(s.hair);
    COIF_TRY(write_file_atomic(ply, *bytes));
    j["head"] = {{"file", ply.filename().string()},
                 {"vertex_count", s.head->mesh.positions.size()},
                 {"triangle_count", s.head->mesh.triangles.size() / 3},
                 {"uv", "scalp"}};
  }
  const std::string text = j.dump(2) + "\n";
  return write_file_atomic(sidecar_json_path(s.hair),
                           {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

}  // namespace coif::io
