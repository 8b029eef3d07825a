#pragma once
// Warm-start repair after a small edit (internal to coif::field): a local solve of the residual
// equation in a box around the cells whose system changed, before the global CG.
//
// After a stroke edit the previous solution x0 is exact except near the edit: the residual
// r0 = b - A x0 is zero wherever neither a cell's kind nor its Dirichlet data changed, so it
// lives on the changed cells and their neighbours. Solving A_B e = r0 in a box B around them
// (cells outside B held at their current value: a zero Dirichlet condition for e on B's faces,
// which keeps the box system symmetric positive definite) and adding e removes the residual
// inside B; what is left is a residual on the layer just outside B, equal to e on B's outermost
// cells, which the margin keeps small. The box is a Problem like any other, solved by the same
// OpenNL CG with its own multigrid hierarchy, so its cost scales with the box, not the grid.
#include <cstdint>
#include <vector>

#include "multigrid.h"
#include "opennl_solve.h"
#include "problem.h"

namespace coif::field::detail {

struct LocalCorrection {
  bool applied = false;
  std::int64_t box_cells = 0;     ///< cells in the box (0 when nothing changed or it was too big)
  int iterations = 0;             ///< CG iterations of the box solves, all components
};

/// Corrects x[0..2] (padded solutions of `p`, 0 at non-unknowns) for the change from `previous`
/// (same grid) to `p`. Cells whose diag or any rhs component differ are the changed set; its
/// bounding box grows by `margin` cells per side. Skipped (returns applied = false) when nothing
/// changed or the box exceeds `max_fraction` of the grid, where a global solve is as cheap.
LocalCorrection correct_locally(const Problem& p, const Problem& previous, std::vector<double> x[3],
                                const MultigridOptions& mg_options, int margin,
                                double max_fraction, double tolerance, const IterationHook& hook);

}  // namespace coif::field::detail
