#include "coif/head/body_parts.h"

#include <cmath>

namespace coif::head {

std::string_view to_string(BodyPart part) {
  switch (part) {
    case BodyPart::Scalp: return "scalp";
    case BodyPart::Face: return "face";
    case BodyPart::Neck: return "neck";
    case BodyPart::Torso: return "torso";
  }
  return "unknown";
}

BodyPart classify_non_scalp(const BodyFrame& frame, const glm::dvec3& p) {
  const glm::dvec3& c = frame.center;
  const double r = frame.crown_height;
  const double jaw_plane = c.y - 1.074 * r - 0.379 * (p.z - c.z);
  if (p.y >= jaw_plane) return BodyPart::Face;
  const double axis_distance = std::hypot(p.x - c.x, p.z - c.z);
  if (p.y >= c.y - 1.95 * r && axis_distance <= 0.85 * r) return BodyPart::Neck;
  return BodyPart::Torso;
}

void label_body_parts(const TriMesh& mesh, const std::vector<unsigned char>& scalp_face,
                      const BodyFrame& frame, std::vector<BodyPart>& r_face_part,
                      std::vector<BodyPart>& r_vertex_part) {
  r_face_part.assign(mesh.n_faces(), BodyPart::Face);
  r_vertex_part.assign(mesh.n_vertices(), BodyPart::Face);
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    r_vertex_part[static_cast<std::size_t>(v.idx())] = classify_non_scalp(frame, {p[0], p[1], p[2]});
  }
  for (auto f : mesh.faces()) {
    const auto i = static_cast<std::size_t>(f.idx());
    if (i < scalp_face.size() && scalp_face[i]) {
      r_face_part[i] = BodyPart::Scalp;
      for (auto v : mesh.fv_range(f)) r_vertex_part[static_cast<std::size_t>(v.idx())] = BodyPart::Scalp;
      continue;
    }
    glm::dvec3 centroid(0.0);
    for (auto v : mesh.fv_range(f)) {
      const auto& p = mesh.point(v);
      centroid += glm::dvec3(p[0], p[1], p[2]) / 3.0;
    }
    r_face_part[i] = classify_non_scalp(frame, centroid);
  }
}

}  // namespace coif::head
