#pragma once
// The one place OpenNL's templates are instantiated (opennl_solve.cpp), behind plain functions
// (internal to coif::field).
#include <cstdint>
#include <functional>
#include <vector>

#include "multigrid.h"
#include "problem.h"

namespace coif::field::detail {

struct CgResult {
  int iterations = 0;
  bool converged = false;
};

/// Spare work vectors, reused by the CG solves given the same workspace (OpenNL's CG makes four
/// grid-sized vectors per solve). It holds its vectors until destroyed or cleared: FieldSolver
/// keeps one between solves, so a warm re-solve page-faults no new work vectors.
struct CgWorkspace {
  std::vector<std::vector<double>> spare;
};

/// Called once per CG iteration; throwing from it stops the solve (used for cancellation).
using IterationHook = std::function<void()>;

/// Solves A x = b (padded vectors) with OpenNL's Solver_preconditioned_CG, the matrix-free
/// 7-point operator as the matrix and the multigrid V-cycle as the preconditioner. x is the
/// starting guess on entry. b's storage is lent to OpenNL for the solve (no copy) and given back
/// unchanged, also when the hook throws.
CgResult solve_multigrid_cg(const Problem& p, const Multigrid& mg, std::vector<double>& b,
                            std::vector<double>& x, double tolerance, int max_iterations,
                            const IterationHook& hook, CgWorkspace* workspace = nullptr);

/// The baseline: OpenNL's SparseMatrix over the unknowns and its Jacobi_Preconditioner. x is the
/// starting guess on entry (padded, like b).
CgResult solve_jacobi_cg(const Problem& p, const std::vector<double>& b, std::vector<double>& x,
                         double tolerance, int max_iterations, const IterationHook& hook,
                         std::uint64_t* r_bytes);

}  // namespace coif::field::detail
