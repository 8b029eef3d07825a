#pragma once
// What styling tools may need beyond the strands: the head (inside tests, scalp uv, pushing
// points out of the skin), the 3D orientation field (extending strands along the flow), and the
// volume with the growth stage's options (the density tool grows its new strands with the
// growth stage's own rule, growth::StrandGrower). All are optional; a tool that needs one and
// does not get it says so.
#include <cstdint>

#include "coif/growth/grow.h"

namespace coif::head {
class HeadModel;
}
namespace coif::field {
struct OrientationField;
}
namespace coif::volume {
struct Volume;
}

namespace coif::styling {

struct ToolContext {
  const head::HeadModel* head = nullptr;
  const field::OrientationField* field = nullptr;
  /// Document's seeds.project: the seed of step i without its own seed is
  /// project::derive_seed(project_seed, "styling", i), the same as project::styling_seed.
  std::uint64_t project_seed = 1;
  /// The volume the field was solved on (deleted cells and the volume's edge stop growth).
  const volume::Volume* volume = nullptr;
  /// The project's growth options (step, field sampling, root offset) for strands a tool grows;
  /// length, points and radii are the tool's own.
  growth::GrowOptions growth{};
};

/// Distance (cm) by which tools place a point that would lie inside the head back outside,
/// along the surface normal of its closest surface point.
inline constexpr double kSurfaceOffset = 0.05;

}  // namespace coif::styling
