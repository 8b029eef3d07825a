// OpenNL (CGAL/OpenNL/*.h) is header-only templates: everything that instantiates it lives here.
#include "opennl_solve.h"

#include <algorithm>
#include <cstring>

#include <CGAL/OpenNL/conjugate_gradient.h>
#include <CGAL/OpenNL/full_vector.h>
#include <CGAL/OpenNL/preconditioner.h>
#include <CGAL/OpenNL/sparse_matrix.h>

#include "coif/core/parallel.h"

namespace coif::field::detail {

/// OpenNL's vector concept over a padded grid: the same storage as std::vector<double>, with a
/// parallel BLAS (below) instead of FullVector's serial loops.
class GridVector {
 public:
  typedef double CoeffType;
  explicit GridVector(unsigned int n) : v_(n, 0.0) {}
  unsigned int dimension() const { return unsigned(v_.size()); }
  double& operator[](unsigned int i) { return v_[i]; }
  const double& operator[](unsigned int i) const { return v_[i]; }
  double* data() { return v_.data(); }
  const double* data() const { return v_.data(); }
  std::vector<double>& storage() { return v_; }

 private:
  std::vector<double> v_;
};

/// The matrix-free operator, with OpenNL's `dimension()` and `mult(A, x, y)` (below).
struct GridOperator {
  const Problem* problem;
  const IterationHook* hook;
  unsigned int dimension() const { return unsigned(problem->grid.count); }
};

struct MultigridPC {
  const Multigrid* mg;
};

void mult(const GridOperator& A, const GridVector& x, GridVector& y) {
  if (*A.hook) (*A.hook)();
  const Problem& p = *A.problem;
  const Padded& P = p.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  const double* xv = x.data();
  double* yv = y.data();
  const std::uint8_t* d = p.diag.data();
  parallel_for(1, P.dims.z + 1, [&](std::int64_t k) {
    for (std::int64_t j = 1; j <= P.dims.y; ++j) {
      const std::int64_t row = j * sy + k * sz;
      const double* xr = xv + row;
      double* yr = yv + row;
      const std::uint8_t* dr = d + row;
      for (std::int64_t i = 1; i <= P.dims.x; ++i) {
        const double s =
            xr[i - 1] + xr[i + 1] + xr[i - sy] + xr[i + sy] + xr[i - sz] + xr[i + sz];
        // At non-unknowns d = 0 and x = 0 (every vector of the solve is 0 there), so y = 0 = x:
        // the identity. Written without a branch (min(d, 1) masks the neighbours) so the loop
        // vectorizes.
        const int di = dr[i];
        yr[i] = double(di) * xr[i] - double(std::min(di, 1)) * s;
      }
    }
  });
}

void mult(const MultigridPC& M, const GridVector& x, GridVector& y) { M.mg->apply(x.data(), y.data()); }

namespace {

// Dot products are summed in fixed blocks, then the blocks in order: the same bits for any
// thread count, so a project builds the same field on any machine with the same inputs.
constexpr std::int64_t kBlock = 16384;

struct CountingSparse {
  const OpenNL::SparseMatrix<double>* m;
  const IterationHook* hook;
  unsigned int dimension() const { return m->dimension(); }
};
void mult(const CountingSparse& A, const OpenNL::FullVector<double>& x,
          OpenNL::FullVector<double>& y) {
  if (*A.hook) (*A.hook)();
  OpenNL::mult(*A.m, x, y);
}

}  // namespace
}  // namespace coif::field::detail

namespace OpenNL {

template <>
class BLAS<coif::field::detail::GridVector> {
 public:
  typedef coif::field::detail::GridVector VectorType;
  typedef double CoeffType;
  static void axpy(double a, const VectorType& x, VectorType& y) {
    const double* xv = x.data();
    double* yv = y.data();
    coif::parallel_for(0, x.dimension(), [&](std::int64_t i) { yv[i] += a * xv[i]; });
  }
  static void scal(double a, VectorType& x) {
    double* xv = x.data();
    coif::parallel_for(0, x.dimension(), [&](std::int64_t i) { xv[i] *= a; });
  }
  static void copy(const VectorType& x, VectorType& y) {
    std::memcpy(y.data(), x.data(), sizeof(double) * x.dimension());
  }
  static double dot(const VectorType& x, const VectorType& y) {
    using coif::field::detail::kBlock;
    const std::int64_t n = x.dimension();
    const std::int64_t blocks = (n + kBlock - 1) / kBlock;
    std::vector<double> partial(size_t(blocks), 0.0);
    const double* xv = x.data();
    const double* yv = y.data();
    coif::parallel_for(0, blocks, [&](std::int64_t b) {
      const std::int64_t end = std::min(n, (b + 1) * kBlock);
      double s = 0;
      for (std::int64_t i = b * kBlock; i < end; ++i) s += xv[i] * yv[i];
      partial[size_t(b)] = s;
    });
    double s = 0;
    for (double v : partial) s += v;
    return s;
  }
};

}  // namespace OpenNL

namespace coif::field::detail {

CgResult solve_multigrid_cg(const Problem& p, const Multigrid& mg, const std::vector<double>& b,
                            std::vector<double>& x, double tolerance, int max_iterations,
                            const IterationHook& hook) {
  const unsigned n = unsigned(p.grid.count);
  GridVector bv(0), xv(0);
  bv.storage() = b;
  xv.storage().swap(x);
  int calls = 0;
  IterationHook counting = [&]() {
    ++calls;
    if (hook) hook();
  };
  GridOperator A{&p, &counting};
  MultigridPC M{&mg};
  OpenNL::Solver_preconditioned_CG<GridOperator, MultigridPC, GridVector> solver;
  solver.set_epsilon(tolerance);
  solver.set_max_iter(unsigned(max_iterations));
  (void)n;
  CgResult r;
  try {
    r.converged = solver.solve(A, M, bv, xv);
  } catch (...) {
    xv.storage().swap(x);
    throw;
  }
  xv.storage().swap(x);
  r.iterations = std::max(0, calls - 1);  // one product before the loop, one per iteration
  return r;
}

CgResult solve_jacobi_cg(const Problem& p, const std::vector<double>& b, std::vector<double>& x,
                         double tolerance, int max_iterations, const IterationHook& hook,
                         std::uint64_t* r_bytes) {
  const Padded& P = p.grid;
  // Compressed numbering of the unknowns, as any assembled sparse solver needs.
  std::vector<std::int64_t> cells;
  cells.reserve(size_t(p.unknowns));
  std::vector<int> number(size_t(P.count), -1);
  for (std::int64_t c = 0; c < P.count; ++c)
    if (p.diag[c]) {
      number[c] = int(cells.size());
      cells.push_back(c);
    }
  const unsigned n = unsigned(cells.size());
  OpenNL::SparseMatrix<double> A(n);
  OpenNL::FullVector<double> bv(n), xv(n);
  const std::int64_t offsets[6] = {1, -1, P.sy, -P.sy, P.sz, -P.sz};
  for (unsigned r = 0; r < n; ++r) {
    const std::int64_t c = cells[r];
    A.set_coef(r, r, double(p.diag[c]), true);
    for (std::int64_t o : offsets)
      if (number[c + o] >= 0) A.set_coef(r, unsigned(number[c + o]), -1.0, true);
    bv[r] = b[c];
    xv[r] = x[c];
  }
  if (r_bytes != nullptr)
    *r_bytes = std::uint64_t(n) * (7 * sizeof(OpenNL::SparseMatrix<double>::Coeff) +
                                   sizeof(OpenNL::SparseMatrix<double>::Row) + 6 * sizeof(double)) +
               number.size() * sizeof(int);
  number = {};
  int calls = 0;
  IterationHook counting = [&]() {
    ++calls;
    if (hook) hook();
  };
  CountingSparse counted{&A, &counting};
  OpenNL::Jacobi_Preconditioner<double> M(A);
  OpenNL::Solver_preconditioned_CG<CountingSparse, OpenNL::Jacobi_Preconditioner<double>,
                                   OpenNL::FullVector<double>>
      solver;
  solver.set_epsilon(tolerance);
  solver.set_max_iter(unsigned(max_iterations));
  CgResult r;
  r.converged = solver.solve(counted, M, bv, xv);
  r.iterations = std::max(0, calls - 1);
  std::fill(x.begin(), x.end(), 0.0);
  for (unsigned i = 0; i < n; ++i) x[cells[i]] = xv[i];
  return r;
}

}  // namespace coif::field::detail
