#pragma once
// The paper's voxel pruning tools (section 4: select, hide/unhide, delete, undo, reset) as plain,
// replayable records. The project file stores the list the user made; a build calls apply_edits
// with the whole list, which starts from an unedited volume, so the same list always gives the
// same cells. Undo and Reset are records too: Undo cancels the latest edit still in effect
// (repeated Undos step further back; an Undo can undo a Reset), Reset clears all marks.
//
// Semantics (every geometric test uses the cell centre, cm):
//  - Select adds cells to the selection (Mode::Add) or takes them out (Mode::Remove, "unselect").
//    Hidden, deleted and body cells (already removed) are never selected.
//  - Hide hides the selected (or the visible unselected) cells and clears their selection, so
//    later selections and deletions leave them alone; UnhideAll shows every hidden cell.
//  - Delete deletes the visible selected (or visible unselected) cells; hidden cells are safe.
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/volume/volume.h"

namespace coif::volume {

enum class SelectMode : std::uint8_t { Add, Remove };
/// Which cells Hide and Delete act on.
enum class Target : std::uint8_t { Selected, Unselected };

struct SelectBox {
  glm::dvec3 min{0.0}, max{0.0};   ///< cm; cells with min <= centre <= max
  SelectMode mode = SelectMode::Add;
};
struct SelectSphere {
  glm::dvec3 center{0.0};          ///< cm
  double radius = 0.0;             ///< cm; cells with |centre - center| <= radius
  SelectMode mode = SelectMode::Add;
};
struct ClearSelection {};
struct Hide { Target target = Target::Selected; };
struct UnhideAll {};
struct DeleteCells { Target target = Target::Selected; };
struct Undo {};
struct Reset {};

using VolumeEdit = std::variant<SelectBox, SelectSphere, ClearSelection, Hide, UnhideAll,
                                DeleteCells, Undo, Reset>;

/// "select box", "delete unselected"...: for messages and the GUI's history list.
std::string describe(const VolumeEdit& edit);

/// The edits still in effect once every Undo has cancelled its edit (Undo records and Undos with
/// nothing left to undo are dropped; everything before the last Reset in effect is dropped too,
/// since the Reset clears it). Pure: the GUI shows this as the history.
std::vector<VolumeEdit> effective_edits(std::span<const VolumeEdit> edits);

/// Clears every mark of `volume`, then applies the effective edits in order. Refuses a list
/// with a non-finite coordinate, an inverted box or a negative radius (naming the edit's
/// position in the list) before changing anything.
Status apply_edits(Volume& volume, std::span<const VolumeEdit> edits);

}  // namespace coif::volume
