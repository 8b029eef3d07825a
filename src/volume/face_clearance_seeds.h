#pragma once
// Internal to the volume stage: the face clearance rule from first-layer cells already known to
// lie in front of the face (apply_body_constraints finds them while it sets the skin layer, so
// the nearest-point queries are not made twice).
#include <span>

#include "coif/volume/face_clearance.h"

namespace coif::volume {

/// Whether a nearest body point is on the front of the face (face_clearance.h).
bool in_front_of_face(const BodyPoint& p, const FaceClearanceOptions& options);

std::int64_t apply_face_clearance_seeded(Volume& volume, const BodyQuery& body,
                                         const glm::dvec3& gravity,
                                         const FaceClearanceOptions& options,
                                         std::span<const std::int64_t> seeds);

}  // namespace coif::volume
