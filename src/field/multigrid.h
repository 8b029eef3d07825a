#pragma once
// Geometric multigrid V-cycle on the voxel grid, used as the preconditioner of OpenNL's CG
// (internal to coif::field).
//
// Coarsening: cell-centred, 2x2x2 children per coarse cell, piecewise-constant prolongation P and
// restriction R = P^T. The coarse operator is the Galerkin product P^T A P, which for a 7-point
// operator is again 7-point: a coarse face weight is the number of fine unknown-unknown faces
// crossing it, and a coarse cell's lumped Dirichlet term is the sum of its children's. Carrying
// that Dirichlet term down is what keeps interior constraints (guide surfaces, scalp) visible on
// coarse grids; dropping it costs 2-3x the iterations. Piecewise-constant Galerkin operators are
// about twice too stiff for the Laplacian, so each level is scaled by `coarse_scale` (0.5
// rediscretises the Laplacian exactly in the interior; 0.6 with a W-cycle took the fewest
// iterations on the benchmark scene: 11 per component at 100^3, against 14-18 for the other
// combinations of 0.5-0.8, V or W, 1 or 2 sweeps except 2 sweeps, which take 9-10 at ~1.5x the
// cost per iteration).
//
// Soft targets (problem.h): the screened weight w joins the fine diagonal (the smoother divides
// by d + w, the residuals multiply by it) and is restricted to coarse levels with the lumped
// Dirichlet term, since both are couplings of a cell to fixed data.
//
// Symmetry (PCG needs a symmetric positive definite preconditioner): the pre-smoother is
// red-black Gauss-Seidel (red then black), the post-smoother the same sweeps in reverse order
// (black then red), the coarsest level is solved exactly by dense Cholesky, so the V-cycle is
// M = M^T. Every level's stages run slab by slab in pipelined passes (pipelined_slabs in
// multigrid.cpp: smoothing with restriction, prolongation with smoothing), over thread chunks of
// z slabs on the fine level and on coarse levels of 64k+ cells; the results are the same bits
// for any thread count.
#include <cstdint>
#include <memory>
#include <vector>

#include "problem.h"

namespace coif::field::detail {

struct MultigridOptions {
  int smoothing = 1;              ///< red-black sweep pairs before and after the coarse correction
  double coarse_scale = 0.6;      ///< scale of each Galerkin coarse operator (see above)
  /// Coarse corrections per coarse level (1: V-cycle, 2: W-cycle below the finest level, which
  /// piecewise-constant aggregation needs for a level-independent rate; coarse levels are cheap).
  int gamma = 2;
  std::int64_t coarsest_cells = 64;    ///< coarsen until a level has at most this many cells
  std::int64_t parallel_cells = 32768;  ///< a finest level with fewer cells runs serially
  /// Unfused path (fused = false, or more than one sweep pair) only: coarse levels with fewer
  /// cells run serially. There a 50^3 level (the first coarse level at 100^3) makes eight
  /// parallel regions per visit and loses more to fork/join than it gains.
  std::int64_t parallel_coarse_cells = 262144;
  /// Restriction and prolongation fused into the fine smoothing passes (false: separate passes,
  /// the reference the tests compare the fused kernels with; the results agree to rounding).
  bool fused = true;
  /// Coarse levels with at least this many cells run their fused passes over both threads.
  std::int64_t parallel_fused_cells = 65536;
};

class Multigrid {
 public:
  Multigrid(const Problem& problem, const MultigridOptions& options);
  ~Multigrid();
  Multigrid(const Multigrid&) = delete;
  Multigrid& operator=(const Multigrid&) = delete;

  /// z = M^-1 r: one symmetric V-cycle from a zero guess. r and z are padded fine vectors; z's
  /// interior is overwritten (zero at non-unknowns), its ghost cells must be 0 and stay 0.
  void apply(const double* r, double* z) const;
  /// The same for CG (src/field/opennl_solve.cpp), with two of its passes riding along:
  /// first r += update_a * update_src (unless update_src is null), then z = M^-1 r; and, when
  /// dot_rz is not null, dot(r, z) and dot(r, r) per padded z slab (arrays of dims.z + 2; sum
  /// them in order) computed in the last pass. Returns whether it computed the dot products
  /// (not on the unfused path or with more than one smoothing sweep: the caller computes them).
  bool apply_fused(double* r, const double* update_src, double update_a, double* z,
                   double* dot_rz, double* dot_rr) const;

  int levels() const { return int(coarse_.size()) + 1; }
  std::uint64_t memory_bytes() const;

 private:
  struct Level;
  const Problem& fine_;
  MultigridOptions options_;
  std::vector<std::unique_ptr<Level>> coarse_;
  // Dense Cholesky factor of the coarsest level (row-major lower triangle) over its active cells.
  std::vector<std::int64_t> coarsest_cells_;
  std::vector<double> cholesky_;
  // 1 / (d + w) per padded fine cell when the problem has soft targets (empty otherwise).
  std::vector<double> fine_inv_;
  mutable std::vector<double> coarsest_work_;

  // Per-slab stages of the fused fine-level passes; colour A is the pass's first sweep colour
  // (0 red, 1 black), B the other.
  enum class Stage : std::uint8_t { SweepFromZeroA, SweepA, SweepB, ProlongB, RestrictA };
  void smooth_fine_pair(const double* r, double* z, int first, bool from_zero) const;
  struct PassExtras {
    double* update_r = nullptr;           // r += update_a * update_src, slab by slab
    const double* update_src = nullptr;
    double update_a = 0;
    double* dot_rz = nullptr;             // per-slab dot products after the third stage
    double* dot_rr = nullptr;
  };
  void pipeline_fine(const double* r, double* z, Stage first, Stage second, Stage third,
                     int colour_a, Level* coarse, const PassExtras& extra) const;
  void apply_update(double* r, const double* src, double a) const;
  void smooth_coarse(const Level& l, int colour) const;
  void restrict_fine(const double* r, const double* z, Level& c) const;
  void restrict_coarse(const Level& f, Level& c) const;
  void prolong_fine(const Level& c, double* z) const;
  void prolong_coarse(const Level& c, Level& f) const;
  void solve_coarsest(Level& l) const;
  void cycle(int level) const;   // coarse levels, level >= 1 -> coarse_[level - 1]
};

}  // namespace coif::field::detail
