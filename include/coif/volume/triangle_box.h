#pragma once
// Triangle / axis-aligned box overlap by the separating axis theorem (Akenine-Moller 2001,
// "Fast 3D triangle-box overlap testing"; Eberly; Gottschalk et al.): 13 candidate axes, the 3 box
// normals, the triangle normal and the 9 cross products of box and triangle edges. Closed sets:
// a triangle that only touches the box counts as overlapping, as with CGAL's do_intersect.
#include <glm/vec3.hpp>

namespace coif::volume {

/// True when the triangle (a, b, c) and the box center +- half_size (per axis) share a point.
/// Degenerate triangles (segments, points) are handled: their normal axis is skipped.
bool triangle_box_overlap(const glm::dvec3& center, const glm::dvec3& half_size,
                          const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

/// Area of the part of triangle (a, b, c) inside the box [lo, hi] (Sutherland-Hodgman clip of
/// the triangle against the six faces), and that part's centroid in r_centroid (undefined when
/// the area is 0).
double clipped_triangle_area(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& a,
                             const glm::dvec3& b, const glm::dvec3& c, glm::dvec3* r_centroid);

}  // namespace coif::volume
