#pragma once
// The artist's current hair selection (issue 14 item 2; paper Sec. 5, "select a cluster of hair
// fibres in a specific view"), apart from any window: an ordered list of regions, each one a
// project::Selection (a screen rectangle, lasso or brush disc with its view's camera, or a
// sphere painted on the scalp), combined as they were drawn:
//
//   Replace   the selection becomes the region (a plain drag)
//   Add       union with the region (Shift)
//   Subtract  minus the region (Ctrl)
//   Invert    the complement of everything before it
//
// A region may also keep only strands rooted on the side of the head facing its view (the
// `near_side` plane): an orthographic front view sees the back hair behind the fringe at the
// same pixels, and a lasso over the fringe should not take it.
//
// A styling step stores one project::Selection. When the whole set is one region (inverted or
// not) and has no near-side plane, that region is stored as it is, so a screen shape replays
// exactly with its own camera; anything else is stored as the "strands" it selects now (exact
// for the same grown hair; the indices refer to the strands the step receives).
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/project/document.h"
#include "coif/styling/selection.h"
#include "coif/tools/input.h"

namespace coif::head {
class HeadModel;
}

namespace coif::tools {

enum class SelectOp { Replace, Add, Subtract, Invert };

/// Shift adds, Ctrl subtracts (Ctrl wins when both are held), otherwise the region replaces.
SelectOp select_op(Modifiers m);

struct SelectionTerm {
  SelectOp op = SelectOp::Replace;
  project::Selection region;  ///< unused for Invert
  /// Keeps strands whose root r has dot(plane.xyz, r) + plane.w >= 0; nullopt keeps all.
  std::optional<glm::dvec4> near_side;
  bool operator==(const SelectionTerm&) const = default;
};

class SelectionSet {
 public:
  /// Adds a region. Replace drops what was there; Add on an empty set is a Replace; Subtract
  /// on an empty set changes nothing. `op` must not be Invert (use invert()).
  void apply(SelectOp op, project::Selection region, std::optional<glm::dvec4> near_side = std::nullopt);
  void select_all();
  void select_none();
  /// The complement. Two inverts in a row cancel; inverting nothing selects everything.
  void invert();
  /// Replaces the set by one stored selection (a step's "Select this step's hair").
  void assign(const project::Selection& selection);

  /// True when nothing can be selected (no regions): the step editor asks before adding a step.
  bool empty() const { return terms_.empty(); }
  const std::vector<SelectionTerm>& terms() const { return terms_; }
  /// Raised by every change, so views can cache the evaluated mask.
  std::uint64_t version() const { return version_; }

  /// One flag per strand. `head` is needed by uv regions only. Errors name the region
  /// (`selection[2].radius: ...`).
  Result<styling::Mask> evaluate(const Strands& strands, const head::HeadModel* head = nullptr) const;

  /// What a styling step stores (see the top of the file): the one region as drawn, or the
  /// strands `mask` (this set's evaluate() on the strands the step receives) selects.
  project::Selection to_project(const styling::Mask& mask) const;
  /// True when to_project stores a region rather than a strand list.
  bool is_single_region() const;

 private:
  std::vector<SelectionTerm> terms_;
  std::uint64_t version_ = 1;
};

}  // namespace coif::tools
