#pragma once
// The scalp's spherical parameterisation (paper Fig. 6), as plain data and free functions.
//
// About a scalp centre c (inside the cranium), a direction d = (p - c)/|p - c| has
//   azimuth  phi   = atan2(d.x, d.z)   in (-pi, pi]: 0 straight ahead (+z), +pi/2 the subject's
//                                      left (+x), +-pi the back of the head;
//   polar    theta = angle from +y     in [0, pi]: 0 at the crown.
// The hairline is the scalp's boundary loop, a polygon of mesh vertices; theta_b(phi) is the
// polar angle where the half-plane of azimuth phi crosses that polygon. Then
//   u = 0.5 + phi / (2 pi)             u = 0.5 front centre, 0.75 subject's left, 0.25 right,
//                                      seam at the back (u = 0 and u = 1 meet)
//   v = theta / theta_b(phi)           v = 0 crown, v = 1 exactly on the hairline.
// Normalising v per azimuth makes every uv in [0,1]^2 land on the scalp (no wasted texels in
// length or density maps), and since theta_b comes from the boundary polygon itself, the ray
// from c through any uv with v <= 1 hits a scalp face.
//
// Area element: with r the distance from c to the surface point and n its unit outward normal,
//   dA = r^2 sin(theta) / |n . d| dtheta dphi,  dtheta dphi = 2 pi theta_b(phi) du dv,
// so   dA/(du dv) = 2 pi theta_b(phi) r^2 sin(theta) / |n . d|   (cm^2 per unit uv area),
// which scalp_area_density() evaluates; sampling follicles uniformly by area means sampling uv
// with this density (e.g. rejection against its maximum).
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/head/mesh.h"

namespace coif::head {

struct ScalpParameterisation {
  glm::dvec3 center{0.0};
  /// Hairline vertices (cm), ordered by strictly increasing azimuth, one full turn.
  std::vector<glm::dvec3> boundary;
  /// Azimuth of each boundary vertex (radians, increasing, within [-pi, pi)).
  std::vector<double> boundary_azimuth;
};

double azimuth_of(const glm::dvec3& direction);
double polar_of(const glm::dvec3& direction);
/// Unit direction from azimuth and polar angle (radians).
glm::dvec3 direction_of(double azimuth, double polar);

/// Builds the parameterisation from the scalp faces of `mesh` (scalp_face: #F flags): the faces
/// must form one disc whose boundary winds once around `center` in azimuth. Errors say which
/// condition fails (several loops, a pinched boundary, a boundary that doubles back).
Result<ScalpParameterisation> make_scalp_parameterisation(const TriMesh& mesh,
                                                          const std::vector<unsigned char>& scalp_face,
                                                          const glm::dvec3& center);

/// Polar angle (radians) of the hairline at azimuth phi.
double hairline_polar(const ScalpParameterisation& s, double azimuth);
/// uv of the direction from the centre toward p; v may exceed 1 (p beyond the hairline).
glm::dvec2 direction_uv(const ScalpParameterisation& s, const glm::dvec3& p);
/// Unit direction from the centre for uv (u wraps; v is clamped to [0, 1]).
glm::dvec3 uv_direction(const ScalpParameterisation& s, const glm::dvec2& uv);
/// dA/(du dv) at uv for the surface point at distance r from the centre with unit normal n.
double scalp_area_density(const ScalpParameterisation& s, const glm::dvec2& uv, double r,
                          const glm::dvec3& normal);

/// Least-squares sphere centre of the area-weighted scalp face centroids: a centre about which a
/// cranium is star-shaped (used for meshes that do not say where their scalp centre is).
glm::dvec3 fit_scalp_center(const TriMesh& mesh, const std::vector<unsigned char>& scalp_face);

}  // namespace coif::head
