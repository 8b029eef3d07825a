// HeadModel: the only translation unit that includes CGAL (AABB tree, Side_of_triangle_mesh,
// Surface_mesh), so CGAL's templates are compiled once.
#include "coif/head/head_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <unordered_set>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "coif/head/canonical_head.h"
#include "coif/head/mesh_check.h"
#include "coif/head/mesh_io.h"

namespace coif::head {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Vector3 = Kernel::Vector_3;
using Ray3 = Kernel::Ray_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel>;

glm::dvec3 G(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
glm::dvec3 G(const Point3& p) { return {p.x(), p.y(), p.z()}; }
Point3 C(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

constexpr double kMinRayDistance = 1e-7;
// A hit this far beyond max_distance still counts: a segment query and a ray construct the same
// hit point to within rounding (1e-14 cm here), and a cast of exactly a hit's distance must find
// it whichever query answered.
constexpr double kMaxDistanceSlack = 1e-9;

}  // namespace

struct HeadModel::Impl {
  TriMesh mesh;
  std::vector<unsigned char> scalp_face;
  std::vector<BodyPart> face_part, vertex_part;
  ScalpParameterisation scalp;
  double scalp_area = 0.0;
  glm::dvec3 lo{0.0}, hi{0.0};
  SurfaceMesh cgal_mesh;
  Tree tree;
  std::unique_ptr<Side> side;  // refers to tree, which refers to cgal_mesh: Impl never moves

  glm::dvec3 corner(int face, int k) const {
    auto it = mesh.cfv_begin(TriMesh::FaceHandle(face));
    for (int i = 0; i < k; ++i) ++it;
    return G(mesh.point(*it));
  }
  // Vertex normals interpolated at p (a point of the face) by barycentric weights.
  glm::dvec3 normal_at(int face, const glm::dvec3& p) const {
    glm::dvec3 q[3], n[3];
    int k = 0;
    for (auto v : mesh.fv_range(TriMesh::FaceHandle(face))) {
      q[k] = G(mesh.point(v));
      n[k] = G(mesh.normal(v));
      ++k;
    }
    const glm::dvec3 fn = glm::cross(q[1] - q[0], q[2] - q[0]);
    const double area2 = glm::dot(fn, fn);
    if (!(area2 > 0.0)) return n[0];
    const double w0 = glm::dot(glm::cross(q[2] - q[1], p - q[1]), fn) / area2;
    const double w1 = glm::dot(glm::cross(q[0] - q[2], p - q[2]), fn) / area2;
    const double w2 = 1.0 - w0 - w1;
    glm::dvec3 s = std::clamp(w0, 0.0, 1.0) * n[0] + std::clamp(w1, 0.0, 1.0) * n[1] +
                   std::clamp(w2, 0.0, 1.0) * n[2];
    const double len = glm::length(s);
    return len > 0.0 ? s / len : fn / std::sqrt(area2);
  }
  glm::dvec3 face_normal(int face) const { return G(mesh.normal(TriMesh::FaceHandle(face))); }
};

HeadModel::HeadModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HeadModel::HeadModel(HeadModel&&) noexcept = default;
HeadModel& HeadModel::operator=(HeadModel&&) noexcept = default;
HeadModel::~HeadModel() = default;

Result<HeadModel> HeadModel::from_mesh(TriMesh mesh, std::vector<unsigned char> scalp_face,
                                       const glm::dvec3& scalp_center, std::string_view name) {
  if (scalp_face.size() != mesh.n_faces())
    return internal_error(fmt::format("{}: {} scalp flags for {} faces", name, scalp_face.size(), mesh.n_faces()));
  const std::string problems = describe_problems(check_mesh(mesh));
  if (!problems.empty()) return bad_input(fmt::format("{}: {}", name, problems));

  auto impl = std::make_unique<Impl>();
  impl->mesh = std::move(mesh);
  impl->scalp_face = std::move(scalp_face);
  TriMesh& m = impl->mesh;
  m.update_normals();

  auto scalp = make_scalp_parameterisation(m, impl->scalp_face, scalp_center);
  if (!scalp) return scalp.error().prepend(name);
  impl->scalp = std::move(*scalp);

  BodyFrame frame;
  frame.center = scalp_center;
  double top = -std::numeric_limits<double>::infinity();
  for (auto f : m.faces()) {
    if (!impl->scalp_face[static_cast<std::size_t>(f.idx())]) continue;
    glm::dvec3 q[3];
    int k = 0;
    for (auto v : m.fv_range(f)) {
      q[k] = G(m.point(v));
      top = std::max(top, q[k].y);
      ++k;
    }
    impl->scalp_area += 0.5 * glm::length(glm::cross(q[1] - q[0], q[2] - q[0]));
  }
  frame.crown_height = top - scalp_center.y;
  if (!(frame.crown_height > 0.0))
    return bad_input(fmt::format("{}: the scalp centre ({:.2f}, {:.2f}, {:.2f}) is above the "
                                 "whole scalp; it must lie inside the cranium",
                                 name, scalp_center.x, scalp_center.y, scalp_center.z));
  label_body_parts(m, impl->scalp_face, frame, impl->face_part, impl->vertex_part);

  // Rays from the centre must meet the scalp from inside: warn where a scalp face turns away.
  std::size_t facing_away = 0;
  for (auto f : m.faces()) {
    if (!impl->scalp_face[static_cast<std::size_t>(f.idx())]) continue;
    const glm::dvec3 c = (impl->corner(f.idx(), 0) + impl->corner(f.idx(), 1) + impl->corner(f.idx(), 2)) / 3.0;
    if (glm::dot(impl->face_normal(f.idx()), c - scalp_center) <= 0.0) ++facing_away;
  }
  if (facing_away > 0)
    log::warning("{}: {} scalp faces face away from the scalp centre; the scalp is not "
                 "star-shaped about it, so parts of it cannot be reached through uv",
                 name, facing_away);

  impl->lo = glm::dvec3(std::numeric_limits<double>::infinity());
  impl->hi = -impl->lo;
  std::vector<SurfaceMesh::Vertex_index> vi;
  vi.reserve(m.n_vertices());
  for (auto v : m.vertices()) {
    const glm::dvec3 p = G(m.point(v));
    impl->lo = glm::min(impl->lo, p);
    impl->hi = glm::max(impl->hi, p);
    vi.push_back(impl->cgal_mesh.add_vertex(C(p)));
  }
  for (auto f : m.faces()) {
    SurfaceMesh::Vertex_index t[3];
    int k = 0;
    for (auto v : m.fv_range(f)) t[k++] = vi[static_cast<std::size_t>(v.idx())];
    const auto added = impl->cgal_mesh.add_face(t[0], t[1], t[2]);
    if (added == SurfaceMesh::null_face() || static_cast<int>(added) != f.idx())
      return internal_error(fmt::format("{}: CGAL refused face {}", name, f.idx()));
  }
  impl->tree.insert(faces(impl->cgal_mesh).first, faces(impl->cgal_mesh).second, impl->cgal_mesh);
  impl->tree.build();
  // Build the distance-query search tree now: it is otherwise built lazily by the first query,
  // which parallel callers would race to.
  impl->tree.accelerate_distance_queries();
  (void)impl->tree.closest_point(C(scalp_center));
  impl->side = std::make_unique<Side>(impl->tree);
  return HeadModel(std::move(impl));
}

Result<HeadModel> HeadModel::canonical() {
  CanonicalHead head = build_canonical_head();
  return from_mesh(std::move(head.mesh), std::move(head.scalp_face), canonical_scalp_center(),
                   "canonical head");
}

Result<HeadModel> HeadModel::load(const std::filesystem::path& path, const ScalpSpec& spec) {
  const std::string name = path.string();
  if (!spec.vertices.empty() && spec.uv_range)
    return bad_input(fmt::format("{}: the scalp is given both as vertices and as a uv range; "
                                 "give only one",
                                 name));
  if (spec.vertices.empty() && !spec.uv_range)
    return bad_input(fmt::format("{}: no scalp given; select the scalp's vertices or give the "
                                 "uv range (u0, v0, u1, v1) of its texture coordinates",
                                 name));
  auto file = read_mesh(path);
  if (!file) return file.error();
  TriMesh& mesh = file->mesh;
  std::vector<unsigned char> scalp(mesh.n_faces(), 0);
  if (!spec.vertices.empty()) {
    std::vector<unsigned char> selected(mesh.n_vertices(), 0);
    for (int v : spec.vertices) {
      if (v < 0 || static_cast<std::size_t>(v) >= mesh.n_vertices())
        return bad_input(fmt::format("{}: scalp vertex {} does not exist (the mesh has {} "
                                     "vertices, numbered from 0)",
                                     name, v, mesh.n_vertices()));
      selected[static_cast<std::size_t>(v)] = 1;
    }
    for (auto f : mesh.faces()) {
      bool all = true;
      for (auto v : mesh.fv_range(f)) all &= selected[static_cast<std::size_t>(v.idx())] != 0;
      scalp[static_cast<std::size_t>(f.idx())] = all;
    }
  } else {
    const glm::dvec4 r = *spec.uv_range;
    if (!(r.x < r.z && r.y < r.w))
      return bad_input(fmt::format("{}: the scalp uv range ({}, {}, {}, {}) is empty; give "
                                   "u0 < u1 and v0 < v1",
                                   name, r.x, r.y, r.z, r.w));
    if (file->corner_uv.empty())
      return bad_input(fmt::format("{}: the mesh has no texture coordinates, so its scalp cannot "
                                   "be given as a uv range; export it with UVs or select the "
                                   "scalp's vertices instead",
                                   name));
    for (auto f : mesh.faces()) {
      bool all = true;
      for (const glm::dvec2& t : file->corner_uv[static_cast<std::size_t>(f.idx())])
        all &= t.x >= r.x && t.x <= r.z && t.y >= r.y && t.y <= r.w;
      scalp[static_cast<std::size_t>(f.idx())] = all;
    }
  }
  if (std::none_of(scalp.begin(), scalp.end(), [](unsigned char s) { return s != 0; }))
    return bad_input(fmt::format("{}: no face lies wholly inside the given scalp (a face counts "
                                 "when all three of its corners are selected); widen the "
                                 "selection",
                                 name));
  const glm::dvec3 center = spec.center ? *spec.center : fit_scalp_center(mesh, scalp);
  auto model = from_mesh(std::move(mesh), std::move(scalp), center, name);
  if (model) {
    const double height = model->bounds_max().y - model->bounds_min().y;
    if (height < 5.0)
      log::warning("{}: the mesh is only {:.3g} units tall; coif works in centimetres (scale a "
                   "mesh in metres by 100)",
                   name, height);
  }
  return model;
}

const TriMesh& HeadModel::mesh() const { return impl_->mesh; }
glm::dvec3 HeadModel::bounds_min() const { return impl_->lo; }
glm::dvec3 HeadModel::bounds_max() const { return impl_->hi; }

std::optional<RayHit> HeadModel::ray_cast(const glm::dvec3& origin, const glm::dvec3& direction,
                                          double max_distance) const {
  const double len = glm::length(direction);
  if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
  const glm::dvec3 d = direction / len;
  double best = std::numeric_limits<double>::infinity();
  int best_face = -1;
  // A short cast (a growing strand's next step) asks the tree about a segment: it visits only
  // the boxes near the step, where a ray would descend to every triangle it meets beyond it.
  auto nearest = [&](const auto& query) {
    using Hit = typename Tree::template Intersection_and_primitive_id<
        std::decay_t<decltype(query)>>::Type;
    std::vector<Hit> hits;
    impl_->tree.all_intersections(query, std::back_inserter(hits));
    for (const Hit& h : hits) {
      double t = std::numeric_limits<double>::infinity();
      if (const Point3* p = boost::get<Point3>(&h.first)) {
        t = glm::dot(G(*p) - origin, d);
      } else if (const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&h.first)) {
        // The ray runs inside the triangle's plane: its entry point is the nearer end.
        const double t0 = glm::dot(G(s->source()) - origin, d),
                     t1 = glm::dot(G(s->target()) - origin, d);
        t = std::min(t0, t1) > kMinRayDistance ? std::min(t0, t1) : std::max(t0, t1);
      }
      const int face = static_cast<int>(h.second);
      if (t > kMinRayDistance && t <= max_distance + kMaxDistanceSlack &&
          (t < best || (t == best && face < best_face))) {
        best = t;
        best_face = face;
      }
    }
  };
  const double span = glm::length(impl_->hi - impl_->lo);
  if (max_distance < span) {
    // Longer by the slack, so a hit at max_distance is not lost to the rounding of the end point.
    const glm::dvec3 end = origin + (max_distance + 2 * kMaxDistanceSlack) * d;
    nearest(Kernel::Segment_3(C(origin), C(end)));
  } else {
    nearest(Ray3(C(origin), Vector3(d.x, d.y, d.z)));
  }
  if (best_face < 0) return std::nullopt;
  RayHit hit;
  hit.point = origin + best * d;
  hit.normal = impl_->normal_at(best_face, hit.point);
  hit.distance = best;
  hit.face = best_face;
  hit.part = impl_->face_part[static_cast<std::size_t>(best_face)];
  return hit;
}

bool HeadModel::segment_hits(const glm::dvec3& a, const glm::dvec3& b) const {
  const double len = glm::length(b - a);
  if (!(len > kMinRayDistance) || !std::isfinite(len)) return false;
  const glm::dvec3 d = (b - a) / len;
  return impl_->tree.do_intersect(
      Kernel::Segment_3(C(a + kMinRayDistance * d), C(b + kMaxDistanceSlack * d)));
}

bool HeadModel::inside(const glm::dvec3& p) const {
  return (*impl_->side)(C(p)) != CGAL::ON_UNBOUNDED_SIDE;
}

SurfacePoint HeadModel::closest(const glm::dvec3& p) const {
  const auto [q, f] = impl_->tree.closest_point_and_primitive(C(p));
  SurfacePoint s;
  s.point = G(q);
  s.face = static_cast<int>(f);
  s.normal = impl_->normal_at(s.face, s.point);
  s.distance = glm::length(s.point - p);
  s.part = impl_->face_part[static_cast<std::size_t>(s.face)];
  return s;
}

BodyPart HeadModel::part_near(const glm::dvec3& p) const { return closest(p).part; }
BodyPart HeadModel::face_part(int face) const { return impl_->face_part.at(static_cast<std::size_t>(face)); }
BodyPart HeadModel::vertex_part(int vertex) const {
  return impl_->vertex_part.at(static_cast<std::size_t>(vertex));
}
bool HeadModel::is_scalp_face(int face) const { return impl_->scalp_face.at(static_cast<std::size_t>(face)) != 0; }

glm::dvec3 HeadModel::scalp_center() const { return impl_->scalp.center; }
const ScalpParameterisation& HeadModel::scalp() const { return impl_->scalp; }

std::optional<SurfacePoint> HeadModel::uv_to_scalp(const glm::dvec2& uv) const {
  constexpr double tol = 1e-9;
  if (!(uv.x >= -tol && uv.x <= 1 + tol && uv.y >= -tol && uv.y <= 1 + tol)) return std::nullopt;
  const glm::dvec2 clamped = glm::clamp(uv, glm::dvec2(0.0), glm::dvec2(1.0));
  const glm::dvec3 d = uv_direction(impl_->scalp, clamped);
  const auto hit = ray_cast(impl_->scalp.center, d);
  if (!hit) return std::nullopt;
  // On the hairline itself (v = 1) the ray may meet the edge from the non-scalp side.
  if (hit->part != BodyPart::Scalp && clamped.y < 1.0 - 1e-6) return std::nullopt;
  return SurfacePoint{hit->point, hit->normal, 0.0, hit->face, BodyPart::Scalp};
}

std::optional<glm::dvec2> HeadModel::scalp_to_uv(const glm::dvec3& p) const {
  const glm::dvec3 d = p - impl_->scalp.center;
  if (!(glm::length(d) > 0.0)) return std::nullopt;
  glm::dvec2 uv = direction_uv(impl_->scalp, p);
  if (!(uv.y <= 1.0 + 1e-6)) return std::nullopt;
  return glm::clamp(uv, glm::dvec2(0.0), glm::dvec2(1.0));
}

double HeadModel::scalp_area_density(const glm::dvec2& uv) const {
  const auto s = uv_to_scalp(uv);
  if (!s) return 0.0;
  return coif::head::scalp_area_density(impl_->scalp, uv, glm::length(s->point - impl_->scalp.center),
                                        impl_->face_normal(s->face));
}

double HeadModel::scalp_area() const { return impl_->scalp_area; }

}  // namespace coif::head
