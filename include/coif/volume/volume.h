#pragma once
// The hair volume (paper section 4, "Volume Discretization"): a box cut into cubic cells, each
// free (unknown orientation), constrained (a known orientation from a guide surface, the scalp or
// the skin) or removed (inside the head/body, or deleted by the user's pruning edits).
//
// A volume is built in this order, each step a free function over the Volume:
//   make_volume(spec, body)          grid + cells inside the body removed (volume.h)
//   apply_edits(volume, edits)       the user's recorded pruning edits (volume_edit.h)
//   voxelize_surfaces(volume, ...)   guide-surface cells constrained to the flow (voxelize.h)
//   apply_body_constraints(...)      scalp and skin cells (constraints.h)
// Deleting is a mark, not a kind, so `Reset` brings deleted cells back with their constraints and
// the steps may run in any order after make_volume.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/volume/grid.h"

namespace coif::volume {

/// Which part of the body a surface point belongs to (same members, same order as
/// coif::head::BodyPart, so an adapter converts with a static_cast).
enum class BodyPart : std::uint8_t { Scalp, Face, Neck, Torso };

struct BodyPoint {
  glm::dvec3 point{0.0};    ///< closest point on the body surface, cm
  glm::dvec3 normal{0.0};   ///< unit outward normal there
  BodyPart part = BodyPart::Scalp;
};

/// What the volume needs to know about the head and body: a closed solid. The head stage's
/// HeadModel adapts to it in three lines (inside -> inside, closest -> closest + part).
/// Both calls are made concurrently from several threads and must be safe for that.
class BodyQuery {
 public:
  virtual ~BodyQuery() = default;
  /// True when p (cm) is inside the solid (points on the surface count as inside).
  virtual bool inside(const glm::dvec3& p) const = 0;
  /// The surface point nearest p, its outward normal and its body part.
  virtual BodyPoint closest(const glm::dvec3& p) const = 0;
};

/// What a cell is. Deletion by the user is a separate mark (see Volume::marks).
enum class CellKind : std::uint8_t {
  Free = 0,  ///< unknown: its orientation comes from the smoothness solve
  Surface,   ///< constrained to a guide surface's flow
  Scalp,     ///< constrained to the scalp's downhill flow lifted off it (constraints.h)
  Skin,      ///< constrained to gravity x skin normal (face, neck, shoulders)
  Body,      ///< removed: its centre lies inside the head/body
};
std::string_view to_string(CellKind kind);

/// Bits of Volume::marks (the pruning tools' state).
enum CellMark : std::uint8_t {
  kSelected = 1 << 0,
  kHidden = 1 << 1,
  kDeleted = 1 << 2,
  /// Outside the photo hull (volume/photo_hull.h): some aligned view sees the cell's centre
  /// outside its hair region. Set by the hull carve before the artist's pruning edits, never by
  /// them, so Reset and Undo of pruning edits leave it alone.
  kCarved = 1 << 3,
};
/// The marks that take a cell out of the hair: a deleted or carved cell is a wall the field
/// does not cross (no flux) and growing strands slide along instead of ending at.
inline constexpr std::uint8_t kWallMarks = kDeleted | kCarved;

struct Volume {
  Grid grid;
  std::vector<CellKind> kind;             ///< grid.count() entries
  std::vector<std::uint8_t> marks;        ///< grid.count() entries, CellMark bits
  std::vector<glm::vec3> direction;       ///< grid.count(); unit orientation of constrained
                                          ///< cells (the solve's Dirichlet value, used as
                                          ///< given), zero elsewhere

  bool removed(std::int64_t i) const {
    return kind[i] == CellKind::Body || (marks[i] & kWallMarks) != 0;
  }
  /// Deleted or carved (not the body): hair must stay out, but flows along it.
  bool wall(std::int64_t i) const { return (marks[i] & kWallMarks) != 0; }
  bool constrained(std::int64_t i) const {
    return !removed(i) && kind[i] != CellKind::Free;
  }
  /// Free and not deleted or carved: an unknown of the field solve.
  bool unknown(std::int64_t i) const {
    return kind[i] == CellKind::Free && (marks[i] & kWallMarks) == 0;
  }
};

/// Cell counts by kind, for logs, the GUI's status line and tests.
/// Each cell is counted once: body, else deleted, else carved, else by its kind.
struct VolumeCounts {
  std::int64_t free = 0, surface = 0, scalp = 0, skin = 0, body = 0, deleted = 0;
  std::int64_t hidden = 0, selected = 0;
  std::int64_t carved = 0;  ///< outside the photo hull (kCarved) and not deleted
};
VolumeCounts count_cells(const Volume& volume);

/// The box the user gives (or auto_box computes) and the cell size.
struct VolumeSpec {
  glm::dvec3 box_min{-30.0};   ///< cm
  glm::dvec3 box_max{30.0};    ///< cm
  double cell_size = 1.0;      ///< cm (the paper uses 1 cm)
};

/// A box around `points` (cm: head bounds, surface vertices...) grown by `margin` cm on every
/// side. Refuses an empty point list, non-finite points and a negative margin.
Result<VolumeSpec> auto_box(std::span<const glm::dvec3> points, double margin, double cell_size);

/// The grid a spec gives: the box grown symmetrically to a whole number of cells. Refuses a NaN,
/// zero or negative cell size, an empty or inverted box, and a grid whose memory (see
/// volume_memory_bytes) exceeds what this machine has or the hard cap, saying how much it needs.
Result<Grid> make_grid(const VolumeSpec& spec);

/// Bytes a grid of `cells` cells needs through the field solve: the volume, the solver's vectors,
/// its multigrid levels and the output field (an estimate of 128 bytes per cell, measured at
/// about 100 at 200^3).
std::uint64_t volume_memory_bytes(std::int64_t cells);
/// Physical memory of this machine (sysconf), bytes.
std::uint64_t physical_memory_bytes();
/// Hard cap on any one volume regardless of the machine: 64 GiB.
inline constexpr std::uint64_t kVolumeMemoryCap = 64ull << 30;
/// "2.6 TB", "512 MB": a byte count for messages (decimal units).
std::string format_bytes(double bytes);

/// Turns every Surface, Scalp and Skin cell back into a free cell (for a rebuild after a stroke
/// edit that keeps the costly body removal of make_volume).
void clear_constraints(Volume& volume);

/// make_grid, then every cell whose centre is inside `body` (when given) becomes CellKind::Body.
Result<Volume> make_volume(const VolumeSpec& spec, const BodyQuery* body,
                           Progress& progress = null_progress());

}  // namespace coif::volume
