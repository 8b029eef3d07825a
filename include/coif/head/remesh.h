#pragma once
// Adaptive isotropic remeshing (Botsch & Kobbelt 2004, "A remeshing approach to multiresolution
// modeling"): split long edges, collapse short ones, flip toward valence 6, relax tangentially,
// and project every moved vertex back onto the true surface. Built on OpenMesh's topological
// operators with their legality checks, so a closed manifold stays a closed manifold of the
// same genus; deterministic (edges are visited in handle order).
#include <functional>

#include <glm/vec3.hpp>

#include "coif/head/mesh.h"

namespace coif::head {

struct RemeshOptions {
  /// Desired edge length (cm) at a point; edges are kept within [4/5, 4/3] of it.
  std::function<double(const glm::dvec3&)> target_length;
  /// Maps a point near the surface onto it (e.g. Newton steps on a signed-distance function).
  /// Called concurrently; must be thread-safe.
  std::function<glm::dvec3(const glm::dvec3&)> project;
  int iterations = 5;
  /// A collapse or flip is refused when it turns any face normal by more than this (degrees).
  double max_normal_change_deg = 45.0;
};

/// Remeshes `mesh` (closed triangle mesh) in place, then garbage-collects and updates normals.
void remesh_isotropic(TriMesh& mesh, const RemeshOptions& options);

}  // namespace coif::head
