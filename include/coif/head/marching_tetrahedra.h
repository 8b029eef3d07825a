#pragma once
// Polygonises the zero level set of a signed-distance bound with marching tetrahedra on a
// rectilinear lattice cut into Freudenthal (Kuhn) tetrahedra. Because the output is the exact
// level set of the piecewise-linear interpolant on a true triangulation, and no lattice value is
// ever exactly zero, the result is always a closed, oriented 2-manifold (watertight, no complex
// edges or vertices) as long as the function is positive on the lattice's outer faces.
#include <array>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace coif::head {

/// Triangles as plain arrays.
struct IndexedTriangles {
  std::vector<glm::dvec3> points;             ///< #P positions, cm
  std::vector<std::array<int, 3>> triangles;  ///< #T vertex indices into points, counter-clockwise
                                              ///< seen from outside (f > 0)
};

/// f(p) < 0 inside. f must be a distance *bound*: |f(p) - f(q)| <= |p - q| (Lipschitz 1), which
/// lets the polygoniser skip 4x4x4-cell blocks whose centre value proves the surface is absent.
/// xs, ys, zs: strictly increasing lattice coordinates (cm), at least 2 each; f must be > 0 on
/// the lattice's boundary. f is called concurrently (OpenMP) and must be thread-safe. The output
/// is deterministic: vertices and triangles come out in lattice order, whatever the thread count.
IndexedTriangles marching_tetrahedra(std::span<const double> xs, std::span<const double> ys,
                                     std::span<const double> zs,
                                     const std::function<double(const glm::dvec3&)>& f);

}  // namespace coif::head
