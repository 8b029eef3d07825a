#pragma once
// The head and body the hair grows on: a closed triangle mesh in centimetres (+y up, +z out of
// the face), its scalp region and the scalp's spherical uv parameterisation (paper Fig. 6, see
// scalp_uv.h for the mapping and its area element), and the geometric queries every later stage
// uses (CGAL AABB tree and Side_of_triangle_mesh, hidden behind this interface so CGAL's
// templates compile in one translation unit, head_model.cpp).
//
// Queries are const and safe to call from many threads at once.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "coif/core/result.h"
#include "coif/head/body_parts.h"
#include "coif/head/mesh.h"
#include "coif/head/scalp_uv.h"

namespace coif::head {

struct RayHit {
  glm::dvec3 point;    ///< cm
  glm::dvec3 normal;   ///< unit, outward (vertex normals interpolated across the face)
  double distance;     ///< along the (normalised) ray, cm
  int face;            ///< triangle index in mesh()
  BodyPart part;
};

struct SurfacePoint {
  glm::dvec3 point;    ///< closest point on the surface, cm
  glm::dvec3 normal;   ///< unit outward normal there (vertex normals interpolated)
  double distance;     ///< unsigned distance from the query, cm (0 from uv_to_scalp)
  int face;
  BodyPart part;
};

/// How a user's own mesh says where its scalp is: exactly one of `vertices` or `uv_range`.
/// A face belongs to the scalp when all three of its vertices (or corner texcoords) do.
struct ScalpSpec {
  std::vector<int> vertices;                ///< scalp vertex indices (file order), or empty
  std::optional<glm::dvec4> uv_range;       ///< (u0, v0, u1, v1) of the mesh's own texcoords
  /// Centre of the spherical parameterisation; default: least-squares sphere centre of the
  /// scalp (fit_scalp_center), which lies inside a cranium.
  std::optional<glm::dvec3> center;
};

class HeadModel {
 public:
  /// The procedural canonical head, neck and shoulders (canonical_head.h; deterministic: the
  /// same mesh every call). Takes a few hundred milliseconds.
  static Result<HeadModel> canonical();
  /// A user's mesh (OBJ, PLY, OFF, STL; cm, +y up, +z forward); refuses open or non-manifold
  /// meshes and bad scalp specs with a message that names the file and the fix. Parts other
  /// than the scalp follow classify_non_scalp (body_parts.h).
  static Result<HeadModel> load(const std::filesystem::path& path, const ScalpSpec& scalp);
  /// A mesh already in memory (closed, manifold) with one scalp flag per face; `name` prefixes
  /// error messages.
  static Result<HeadModel> from_mesh(TriMesh mesh, std::vector<unsigned char> scalp_face,
                                     const glm::dvec3& scalp_center, std::string_view name);

  HeadModel(HeadModel&&) noexcept;
  HeadModel& operator=(HeadModel&&) noexcept;
  ~HeadModel();

  const TriMesh& mesh() const;
  glm::dvec3 bounds_min() const;
  glm::dvec3 bounds_max() const;

  /// Nearest hit along origin + t*direction for t in (1e-7 cm, max_distance + 1e-9 cm] (direction
  /// need not be unit; distance is in cm). The lower bound lets a ray leave the surface point it
  /// starts on; the upper slack keeps a hit at exactly max_distance whatever the rounding. A cast
  /// shorter than the model asks the AABB tree about a segment, which visits only nearby boxes.
  std::optional<RayHit> ray_cast(const glm::dvec3& origin, const glm::dvec3& direction,
                                 double max_distance = 1e9) const;
  /// Whether the segment from a to b meets the surface, a itself excluded as in ray_cast (the
  /// segment starts 1e-7 cm along it): ray_cast(a, b - a, |b - a|) without finding the nearest
  /// hit, so the AABB tree stops at the first triangle it meets (the growth stage's body test).
  bool segment_hits(const glm::dvec3& a, const glm::dvec3& b) const;
  /// True when p is inside the closed surface (points on the surface count as inside).
  bool inside(const glm::dvec3& p) const;
  SurfacePoint closest(const glm::dvec3& p) const;
  /// Body part of the surface point nearest p.
  BodyPart part_near(const glm::dvec3& p) const;
  BodyPart face_part(int face) const;
  BodyPart vertex_part(int vertex) const;
  bool is_scalp_face(int face) const;

  /// Scalp parameterisation (spherical coordinates about scalp_center(), scalp_uv.h):
  /// uv in [0,1]^2 <-> a point on the scalp, found by casting a ray from the centre.
  /// uv_to_scalp returns nullopt for uv outside [0,1]^2 or a ray that misses the scalp.
  glm::dvec3 scalp_center() const;
  const ScalpParameterisation& scalp() const;
  std::optional<SurfacePoint> uv_to_scalp(const glm::dvec2& uv) const;
  /// uv of the scalp point in the direction of p from the centre (p need not be on the
  /// surface); nullopt when that direction is beyond the hairline.
  std::optional<glm::dvec2> scalp_to_uv(const glm::dvec3& p) const;
  /// dA/(du dv) at uv, cm^2 per unit uv area (0 where uv_to_scalp fails): the density to sample
  /// follicles uniformly by area.
  double scalp_area_density(const glm::dvec2& uv) const;
  /// Area of the scalp faces in cm^2.
  double scalp_area() const;

 private:
  struct Impl;
  explicit HeadModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace coif::head
