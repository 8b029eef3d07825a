#include "coif/surfaces/guide_surface.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace coif::surfaces {
namespace {

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Status check_surface(const GuideSurface& s) {
  const std::size_t nv = s.vertices.size();
  if (s.flow.size() != nv)
    return bad_input(fmt::format("{}: {} flow vectors for {} vertices", s.name, s.flow.size(), nv));
  for (std::size_t i = 0; i < nv; ++i) {
    if (!finite(s.vertices[i]))
      return bad_input(fmt::format("{}: vertex {} is not finite", s.name, i));
    if (!finite(s.flow[i]) || std::abs(glm::length(s.flow[i]) - 1.0) > 1e-6)
      return bad_input(fmt::format("{}: the flow at vertex {} is not a unit vector", s.name, i));
  }
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const glm::ivec3 f = s.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || static_cast<std::size_t>(f[k]) >= nv)
        return bad_input(fmt::format("{}: triangle {} names vertex {}, but there are {}", s.name,
                                     t, f[k], nv));
    if (f.x == f.y || f.y == f.z || f.x == f.z)
      return bad_input(fmt::format("{}: triangle {} repeats a vertex", s.name, t));
  }
  return {};
}

head::TriMesh to_trimesh(const GuideSurface& s, int* r_dropped) {
  head::TriMesh mesh;
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> flow;
  mesh.add_property(flow, "flow");
  mesh.property(flow).set_persistent(true);
  std::vector<head::TriMesh::VertexHandle> vh;
  vh.reserve(s.vertices.size());
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    const auto& p = s.vertices[i];
    vh.push_back(mesh.add_vertex({p.x, p.y, p.z}));
    const auto& f = s.flow[i];
    mesh.property(flow, vh.back()) = {f.x, f.y, f.z};
  }
  int dropped = 0;
  for (const auto& t : s.triangles) {
    const auto fh = mesh.add_face(vh[t.x], vh[t.y], vh[t.z]);
    if (!fh.is_valid()) ++dropped;
  }
  mesh.update_normals();
  if (r_dropped) *r_dropped = dropped;
  return mesh;
}

Result<GuideSurface> from_trimesh(const head::TriMesh& mesh, std::string name) {
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> flow;
  if (!mesh.get_property_handle(flow, "flow"))
    return bad_input(fmt::format("{}: the mesh has no \"flow\" vertex property", name));
  GuideSurface s;
  s.name = std::move(name);
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    const auto f = mesh.property(flow, v);
    s.vertices.push_back({p[0], p[1], p[2]});
    s.flow.push_back({f[0], f[1], f[2]});
  }
  for (auto f : mesh.faces()) {
    glm::ivec3 t;
    int k = 0;
    for (auto v : mesh.fv_range(f)) t[k++] = v.idx();
    s.triangles.push_back(t);
  }
  return s;
}

glm::dmat4 placement_matrix(const project::TemplateTransform& t) {
  const double d = std::numbers::pi / 180.0;
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), t.translate);
  m = glm::rotate(m, t.rotate.z * d, glm::dvec3(0, 0, 1));
  m = glm::rotate(m, t.rotate.y * d, glm::dvec3(0, 1, 0));
  m = glm::rotate(m, t.rotate.x * d, glm::dvec3(1, 0, 0));
  return glm::scale(m, t.scale);
}

GuideSurface transformed(const GuideSurface& s, const glm::dmat4& m) {
  GuideSurface out = s;
  const glm::dmat3 lin(m);
  for (auto& p : out.vertices) p = glm::dvec3(m * glm::dvec4(p, 1.0));
  for (auto& f : out.flow) {
    const glm::dvec3 g = lin * f;
    const double len = glm::length(g);
    f = len > 0 ? g / len : f;
  }
  if (glm::determinant(lin) < 0)
    for (auto& t : out.triangles) std::swap(t.y, t.z);
  return out;
}

bool bounds(std::span<const GuideSurface> surfaces, glm::dvec3& lo, glm::dvec3& hi) {
  bool any = false;
  for (const auto& s : surfaces)
    for (const auto& p : s.vertices) {
      if (!any) {
        lo = hi = p;
        any = true;
      }
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return any;
}

}  // namespace coif::surfaces
