#pragma once
// The discrete system of the field solve (internal to coif::field), on the volume's grid padded by
// one ghost cell on every side so stencils need no bounds checks.
//
// Unknowns are the free cells that a constrained cell can reach through free cells. For an
// unknown i with face neighbours j:
//   diag_i x_i - sum_{j unknown} x_j = sum_{j constrained} value_j
// where diag_i counts the unknown and constrained neighbours: a removed neighbour or the box wall
// contributes no flux (Neumann), a constrained one is a Dirichlet value. Every vector of the solve
// is zero at non-unknown cells (ghosts, removed, constrained, unreached), which lets the stencils
// sum all six neighbours unconditionally; the operator is the identity there.
//
// Soft targets (the photos' constraints, field_solve.h SoftTargets) add a screened Poisson term:
// an unknown i with weight w_i > 0 and unit target t_i gets w_i on its diagonal and w_i t_i on
// its right-hand side, (L + W) x = W t + Dirichlet terms. A cell with w_i > 0 is an unknown even
// when no Dirichlet cell reaches it (its own term makes the system nonsingular there).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/field/field_solve.h"
#include "coif/volume/volume.h"

namespace coif::field::detail {

struct Padded {
  glm::ivec3 dims{0};     ///< unpadded cells per axis
  glm::ivec3 pdims{0};    ///< dims + 2
  std::int64_t sy = 0, sz = 0, count = 0;   ///< strides (sx = 1) and padded cell count

  Padded() = default;
  explicit Padded(glm::ivec3 d)
      : dims(d), pdims(d + 2), sy(d.x + 2), sz(std::int64_t(d.x + 2) * (d.y + 2)),
        count(sz * (d.z + 2)) {}
  /// Padded index of unpadded cell (i, j, k).
  std::int64_t at(int i, int j, int k) const { return (i + 1) + sy * (j + 1) + sz * (k + 1); }
};

struct Problem {
  Padded grid;
  /// Per padded cell: 0 for a non-unknown, else the number of unknown + constrained neighbours.
  std::vector<std::uint8_t> diag;
  /// Screening weight w_i per padded cell (soft targets), or empty when there is none; when set
  /// it is 0 at every cell without a target and the matrix diagonal is diag + screen.
  std::vector<double> screen;
  /// Right-hand sides for the x, y and z components, per padded cell.
  std::vector<double> rhs[3];
  std::int64_t unknowns = 0;
  std::int64_t unreached = 0;   ///< free cells cut off from every constraint (left out)
};

/// Builds the system of `volume`. Serial BFS for reachability; the rest in parallel. The vectors
/// of `reuse` (an old system of the same grid) are overwritten instead of allocated: no page
/// faults for 25 bytes a cell on a re-solve.
/// `soft` (may be null or empty) adds the screened term above; its cells must be unknowns of the
/// volume (others are ignored).
Problem build_problem(const volume::Volume& volume, Problem reuse = {},
                      const SoftTargets* soft = nullptr);

/// r = b - A x over the padded grid (0 at non-unknowns).
void residual(const Problem& p, const double* b, const double* x, double* r);

/// |b_c - A x_c| and |b_c| for the three components c in one pass over memory (nothing is
/// written): the start and final residuals of the solve read the cell codes once, not six
/// times. Summed per z slab, then the slabs in order: the same bits for any thread count.
/// x[c] may be null (taken as 0).
void residual_norms(const Problem& p, const double* const x[3], double r_norm[3],
                    double b_norm[3]);

}  // namespace coif::field::detail
