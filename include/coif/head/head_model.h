#pragma once
// The head and body the hair grows on: a closed triangle mesh in centimetres (+y up, +z out of
// the face), its scalp region and the scalp's spherical uv parameterisation (paper Fig. 6), and
// the geometric queries every later stage uses (CGAL AABB tree and Side_of_triangle_mesh,
// hidden behind this interface so CGAL's templates compile in one translation unit).
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/head/mesh.h"

namespace coif::head {

/// Which part of the body a surface point belongs to.
enum class BodyPart { Scalp, Face, Neck, Torso };
std::string_view to_string(BodyPart part);

struct RayHit {
  glm::dvec3 point;    ///< cm
  glm::dvec3 normal;   ///< unit, outward
  double distance;     ///< along the ray, cm
  int face;            ///< triangle index in mesh()
  BodyPart part;
};

struct SurfacePoint {
  glm::dvec3 point;    ///< closest point on the surface, cm
  glm::dvec3 normal;   ///< unit outward normal there
  double distance;     ///< unsigned distance from the query, cm
  int face;
  BodyPart part;
};

/// How a user's own mesh says where its scalp is.
struct ScalpSpec {
  std::vector<int> vertices;                ///< scalp vertex indices, or empty
  std::optional<glm::dvec4> uv_range;       ///< (u0, v0, u1, v1) of the mesh's own texcoords
};

class HeadModel {
 public:
  /// The procedural canonical head, neck and shoulders (deterministic: same mesh every call).
  static Result<HeadModel> canonical();
  /// A user's mesh (OBJ, PLY, OFF, STL); refuses open or non-manifold meshes with a message
  /// that names the file and says how many boundary or non-manifold edges were found.
  static Result<HeadModel> load(const std::filesystem::path& path, const ScalpSpec& scalp);

  HeadModel(HeadModel&&) noexcept;
  HeadModel& operator=(HeadModel&&) noexcept;
  ~HeadModel();

  const TriMesh& mesh() const;
  glm::dvec3 bounds_min() const;
  glm::dvec3 bounds_max() const;

  /// Nearest hit along origin + t*direction for t in (0, max_distance].
  std::optional<RayHit> ray_cast(const glm::dvec3& origin, const glm::dvec3& direction,
                                 double max_distance = 1e9) const;
  /// True when p is inside the closed surface (points on the surface count as inside).
  bool inside(const glm::dvec3& p) const;
  SurfacePoint closest(const glm::dvec3& p) const;
  /// Body part of the surface point nearest p.
  BodyPart part_near(const glm::dvec3& p) const;
  BodyPart face_part(int face) const;

  /// Scalp parameterisation (spherical coordinates about scalp_center(), paper Fig. 6):
  /// uv in [0,1]^2 <-> a point on the scalp. uv_to_scalp returns nullopt outside the scalp.
  glm::dvec3 scalp_center() const;
  std::optional<SurfacePoint> uv_to_scalp(const glm::dvec2& uv) const;
  std::optional<glm::dvec2> scalp_to_uv(const glm::dvec3& p) const;
  /// Area of the scalp in cm^2.
  double scalp_area() const;

 private:
  struct Impl;
  explicit HeadModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace coif::head
