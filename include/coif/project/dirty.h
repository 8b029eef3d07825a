#pragma once
// Which pipeline stages an edit invalidates. The stages form one chain (ARCHITECTURE.md): an
// edit dirties the first stage whose input it changes and every stage after it.
#include <cstdint>
#include <optional>
#include <string_view>

#include "coif/project/commands.h"

namespace coif::project {

/// Pipeline stages in data-flow order.
enum class Stage : std::uint8_t {
  Imaging,   ///< photos -> images, 2D orientation fields
  Sketch,    ///< strokes -> 2D and lifted 3D splines (needs alignment, head, 2D fields)
  Surfaces,  ///< splines and templates -> guide surfaces
  Volume,    ///< voxel grid and its edits
  Field,     ///< 3D orientation field
  Growth,    ///< strands from follicles
  Styling,   ///< styling steps
  Render,    ///< shaded images
};
inline constexpr int kStageCount = 8;

/// Bit i set = Stage(i) dirty.
using StageMask = std::uint32_t;
inline constexpr StageMask stage_bit(Stage s) { return StageMask{1} << static_cast<int>(s); }
inline constexpr StageMask kAllStages = (StageMask{1} << kStageCount) - 1;
/// `s` and every stage after it.
inline constexpr StageMask from_stage(Stage s) {
  return kAllStages & ~(stage_bit(s) - 1);
}
inline constexpr bool has_stage(StageMask m, Stage s) { return (m & stage_bit(s)) != 0; }

std::string_view to_string(Stage s);

/// The first stage whose input the command changes; nullopt for edits no stage reads (SetName).
std::optional<Stage> first_dirty_stage(const Command& command);
/// Every stage the command invalidates: from_stage(first_dirty_stage(command)), or 0.
StageMask dirty_stages(const Command& command);

}  // namespace coif::project
