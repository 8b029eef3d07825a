#pragma once
// The masked Poisson solve for the orientation field (paper section 4, "3D Orientation Field
// Estimation"). Smoothness is the 7-point Laplacian over the free cells; constrained cells
// (surface, scalp, skin) are Dirichlet values; removed cells and the box walls are no-flux
// (Neumann) walls. That is one symmetric positive definite matrix and three right-hand sides,
// one per component, each solved by CGAL's OpenNL preconditioned conjugate gradient to a relative
// residual |b - A x| / |b| <= tolerance. The result is normalised and holes are filled (see
// OrientationField).
//
// Preconditioners: Multigrid (default) is a symmetric geometric W-cycle over the voxel grid
// with a matrix-free operator; Jacobi is OpenNL's own Jacobi preconditioner on OpenNL's
// SparseMatrix, the baseline (60-80x slower at 100^3).
//
// Cost: the multigrid solve is bound by memory bandwidth (a 100^3 grid vector is 8.5 MB), so the
// work is arranged to stream the grid as few times as possible per CG iteration (about 14 vector
// passes, from ~20):
//  - OpenNL's CG loop is kept; its vector type (src/field/opennl_solve.cpp) makes scal and axpy
//    lazy, merging them into the next pass over the same vector, and the operator computes
//    dot(d, Ad) while it writes Ad;
//  - the V-cycle (src/field/multigrid.cpp) runs its fine-level stages slab by slab in pipelines:
//    the pre-smoothing sweeps with the restriction and with CG's pending update r -= alpha Ad, the
//    post-smoothing sweeps with the prolongation and with dot(r, h), dot(r, r); each coarse level
//    visit is three such passes instead of eight;
//  - start and final residual norms of all three components come from one pass; the work
//    vectors and the system's vectors are reused between FieldSolver solves (no page faults).
// The three components are solved one after the other: in lock-step they would share only the
// 1-byte cell codes per cell, against 8-byte values per vector and component.
//
// Free cells that no constraint can reach through free cells (pockets sealed by removed cells)
// are not solved; they are filled like removed cells.
#include <cstdint>
#include <memory>
#include <vector>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/field/orientation_field.h"
#include "coif/volume/volume.h"

namespace coif::field {

enum class Preconditioner : std::uint8_t { Multigrid, Jacobi };

/// Soft constraints on free cells (the photos' targets, volume/photo_constraints.h): a screened
/// Poisson term. With W the diagonal of the weights and t the unit targets the solve becomes
///   (L + W) x = W t + (Dirichlet terms)
/// with the strokes, scalp and body still hard. A weight w pulls its cell toward t like w
/// neighbours would (a free cell has up to 6): w = 1 lets the photo matter as much as one
/// neighbour; the solution at a lone target cell in a uniform field u moves by w/(6 + w) of the
/// way from u to t. Cells that are not unknowns of the volume are ignored; a cell listed twice
/// gets the sum of its terms.
struct SoftTargets {
  std::vector<std::int64_t> cells;    ///< volume grid indices
  std::vector<glm::vec3> direction;   ///< unit target per cell
  std::vector<float> weight;          ///< > 0 per cell
  bool empty() const { return cells.empty(); }
  std::size_t size() const { return cells.size(); }
};

struct FieldOptions {
  Preconditioner preconditioner = Preconditioner::Multigrid;
  double tolerance = 1e-6;      ///< relative residual per component
  int max_iterations = 2000;    ///< per component; more is reported as not converged
  /// Multigrid tuning: red-black Gauss-Seidel sweep pairs before and after each coarse
  /// correction, and the scale of the Galerkin coarse operators (see src/field/multigrid.h;
  /// the defaults took the fewest iterations on the benchmark scene).
  int smoothing = 1;
  double coarse_scale = 0.6;
  int cycle_gamma = 2;          ///< coarse corrections per coarse level: 1 V-cycle, 2 W-cycle
  /// FieldSolver only: start from the previous solution when the grid is the same.
  bool warm_start = true;
  /// FieldSolver warm starts only: before the global CG, solve the residual equation in a box
  /// around the cells whose kind or Dirichlet data changed, this many cells wider than them on
  /// every side (0: off). See src/field/local_correction.h.
  int local_margin = 16;
};

struct FieldStats {
  int iterations[3] = {0, 0, 0};          ///< CG iterations per component
  double residual[3] = {0, 0, 0};         ///< true relative residual |b - A x| / |b| at the end
  bool converged = false;
  std::int64_t unknowns = 0;              ///< cells solved for
  std::int64_t soft_cells = 0;            ///< cells with a soft target (screened term)
  std::int64_t unreached = 0;             ///< free cells sealed off from every constraint
  std::int64_t filled = 0;                ///< cells given a neighbour's direction
  int levels = 0;                         ///< multigrid levels (1 for Jacobi)
  bool reused_setup = false;              ///< FieldSolver reused the previous hierarchy
  bool warm = false;                      ///< started from the previous solution
  double start_residual[3] = {1, 1, 1};   ///< relative residual the global CG started from
  std::int64_t local_cells = 0;           ///< cells of the warm start's local box (0: none)
  int local_iterations = 0;               ///< CG iterations in that box, all components
  double setup_seconds = 0;               ///< system assembly + hierarchy
  double solve_seconds = 0;               ///< the three CG solves
  double total_seconds = 0;               ///< including normalisation and fill
  std::uint64_t solver_bytes = 0;         ///< memory the solver held at its peak (accounted)
};

/// A one-off solve. Refuses a volume with no constrained cell (nothing to interpolate) and
/// out-of-range options; a solve that stops at max_iterations returns its field with
/// stats.converged false and a warning. Cancellation through `progress` returns Cancelled.
Result<OrientationField> solve_field(const volume::Volume& volume, const FieldOptions& options = {},
                                     FieldStats* r_stats = nullptr,
                                     Progress& progress = null_progress());
/// The same with soft targets (may be null).
Result<OrientationField> solve_field(const volume::Volume& volume, const SoftTargets* soft,
                                     const FieldOptions& options = {},
                                     FieldStats* r_stats = nullptr,
                                     Progress& progress = null_progress());

/// For repeated solves (the GUI after each stroke edit): keeps the multigrid hierarchy, reused
/// while the cells' kinds stay the same, and the last solution, used as the starting guess of
/// the next solve on the same grid.
///
/// Stopping rule, warm or cold: OpenNL's |r| <= tolerance |b| with the |b| of the new system, so
/// a warm solve stops at the same absolute residual as a cold one (never at tolerance times its
/// own smaller starting residual); stats().residual is the true residual recomputed afterwards.
///
/// What a warm start saves after an edit, measured at 100^3 moving one stroke (cells change kind
/// in a band and the stroke's flow turns 10 degrees): cells the edit frees start from their old
/// Dirichlet value (|r| = 0.039 |b|; from 0 it would be 0.33 |b|); a box solve around the changed
/// cells (FieldOptions::local_margin, src/field/local_correction.h) takes that to 5e-4 |b| (x),
/// 6e-5 |b| (y, z). The global CG still needs 7 + 5 + 4 iterations against 11 + 11 + 11 cold,
/// and the re-solve also rebuilds the system (and, when kinds changed, the hierarchy), then
/// normalises and fills the field: about 60% of a cold solve's time, not the 30%.
/// tests/bench/field/warm_floor.cpp (coif_bench_field_floor) shows why no repair gets much
/// further: the preconditioned operator's spectrum is continuous (Ritz values 0.36-1.18, no
/// outliers for deflation or Krylov recycling to remove), so every solve gains ~0.26-0.29 per
/// iteration, warm or cold; and the correction an edit makes is global, so even the exact
/// correction inside the box with the exact far field at half resolution outside leaves
/// 2e-4 |b| (x): at least 9 global iterations plus the box solve, ~37% of a cold solve's
/// iterations before the fixed costs both solves pay.
class FieldSolver {
 public:
  explicit FieldSolver(FieldOptions options = {});
  ~FieldSolver();
  FieldSolver(FieldSolver&&) noexcept;
  FieldSolver& operator=(FieldSolver&&) noexcept;

  Result<OrientationField> solve(const volume::Volume& volume,
                                 Progress& progress = null_progress());
  /// With soft targets (null or empty: none). The hierarchy is reused only while the cells'
  /// kinds and the weights stay the same; warm starts work as without targets, but the local
  /// box correction is skipped when there are targets.
  Result<OrientationField> solve(const volume::Volume& volume, const SoftTargets* soft,
                                 Progress& progress = null_progress());
  /// The last solve's unnormalised solution, grid.count() vectors: the solved value at every
  /// unknown cell, 0 elsewhere (constrained cells hold their Dirichlet value in the volume).
  /// Its length is a confidence: short where differing constraints meet. Empty before a solve.
  std::vector<glm::dvec3> unnormalised() const;
  /// Statistics of the last solve.
  const FieldStats& stats() const;
  const FieldOptions& options() const;
  /// Changes the options; the hierarchy is rebuilt on the next solve, the solution is kept.
  void set_options(const FieldOptions& options);
  /// Drops the hierarchy and the last solution (the next solve is cold).
  void clear();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coif::field
