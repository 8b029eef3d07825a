#pragma once
// What styling tools may need beyond the strands: the head (inside tests, scalp uv, pushing
// points out of the skin) and the 3D orientation field (extending and growing strands along
// the flow). Both are optional; a tool that needs one and does not get it says so.
#include <cstdint>

namespace coif::head {
class HeadModel;
}
namespace coif::field {
struct OrientationField;
}

namespace coif::styling {

struct ToolContext {
  const head::HeadModel* head = nullptr;
  const field::OrientationField* field = nullptr;
  /// Document's seeds.project: the seed of step i without its own seed is
  /// project::derive_seed(project_seed, "styling", i), the same as project::styling_seed.
  std::uint64_t project_seed = 1;
};

/// Distance (cm) by which tools place a point that would lie inside the head back outside,
/// along the surface normal of its closest surface point.
inline constexpr double kSurfaceOffset = 0.05;

}  // namespace coif::styling
