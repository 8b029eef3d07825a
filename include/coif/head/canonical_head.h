#pragma once
// The built-in head, neck and shoulders: a signed-distance model of an adult (cm, +y up, +z out
// of the face, subject's left = +x) polygonised by marching tetrahedra, decimated and relaxed
// with OpenMesh, then cut along an analytic hairline so the scalp is an exact set of faces.
//
// Landmarks (cm): cranium centre at the origin, crown y = +11, chin y = -12, head width 15
// (x = +-7.5 above the ears), head depth 19.5 (forehead z = +9, back z = -10.5), nose tip
// z ~ +10.9, neck radius ~5.6, shoulders 40 wide (x = +-20), torso cut flat at y = -40
// (28 cm below the chin).
#include <vector>

#include <glm/vec3.hpp>

#include "coif/head/mesh.h"

namespace coif::head {

struct CanonicalHeadOptions {
  double grid_spacing = 0.6;   ///< marching-tetrahedra lattice spacing, cm (topology only: the
                               ///< remesher recovers finer detail from the SDF)
  double edge_scale = 1.0;     ///< multiplies the target edge lengths (0.3 cm on the face,
                               ///< 0.5 on the cranium, 1.2 on the torso)
  int remesh_iterations = 4;   ///< split/collapse/flip/relax rounds
};

/// Signed distance bound of the canonical body, cm: negative inside, |grad| <= 1 everywhere
/// (smooth unions of ellipsoid bounds, capsules, cones and boxes), so it never overestimates
/// the distance to the surface.
double canonical_head_sdf(const glm::dvec3& p);

/// The point the canonical scalp is parameterised about (inside the cranium, above the ears).
glm::dvec3 canonical_scalp_center();

/// The canonical hairline as a polar angle (radians from +y about canonical_scalp_center()) for
/// an azimuth phi = atan2(x - c.x, z - c.z) in [-pi, pi] (0 = straight ahead): 49 deg at the
/// front hairline (y ~ 7.5), 72 deg above the ears, 132 deg at the nape (y ~ -5.6).
double canonical_hairline_polar_angle(double azimuth);

struct CanonicalHead {
  TriMesh mesh;                    ///< closed, outward-oriented, normals updated
  std::vector<unsigned char> scalp_face;  ///< #F: 1 where the face lies inside the hairline
};

/// Builds the canonical head; deterministic (bit-identical for equal options on one machine).
CanonicalHead build_canonical_head(const CanonicalHeadOptions& options = {});

}  // namespace coif::head
