#pragma once
// Which part of the body a surface point belongs to, and the one rule that labels everything
// that is not scalp (for the canonical head and for users' meshes alike).
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/head/mesh.h"

namespace coif::head {

enum class BodyPart { Scalp, Face, Neck, Torso };
std::string_view to_string(BodyPart part);

/// The frame the rule is measured in: the scalp centre c and the crown height R = (highest
/// scalp point).y - c.y (about 10 cm on an adult).
struct BodyFrame {
  glm::dvec3 center{0.0};
  double crown_height = 10.0;
};

/// Non-scalp rule, in units of R about c (+y up, +z forward):
///   Face  (forehead, face, ears, under the jaw) above the tilted plane
///         y = c.y - 1.074 R - 0.379 (z - c.z), which runs under the chin in front and just
///         below the nape hairline at the back;
///   Neck  below that plane, above y = c.y - 1.95 R and within 0.85 R of the vertical axis
///         through c;
///   Torso everything else (shoulders, chest, back).
/// On the canonical head (c = (0, 1, -0.75), R = 10) the plane passes y = -12.3 at z = 6 and
/// y = -7 at z = -8, and the neck ends at y = -18.5.
BodyPart classify_non_scalp(const BodyFrame& frame, const glm::dvec3& p);

/// Labels per face (scalp flags win, the rule above at the face centroid otherwise) and per
/// vertex (Scalp when any incident face is scalp, the rule at the vertex otherwise).
void label_body_parts(const TriMesh& mesh, const std::vector<unsigned char>& scalp_face,
                      const BodyFrame& frame, std::vector<BodyPart>& r_face_part,
                      std::vector<BodyPart>& r_vertex_part);

}  // namespace coif::head
