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
///
/// The solve is bound by memory bandwidth, so the BLAS saves passes over the grid where OpenNL's
/// CG makes two in a row over the same vectors (its loop: Ad = A d; dot(d, Ad); ...;
/// rh = dot(r, h); scal(beta, d); axpy(1, h, d); rr = dot(r, r)):
///  - scal is lazy: the factor is kept and applied by the next axpy into the vector in the same
///    pass (d = beta d + h), or by any other access first;
///  - axpy into an unscaled vector is lazy too: y += a x is kept until y is read or x is about to
///    change, which in CG makes the solution update x -= alpha d ride along the pass that
///    rewrites d (every vector that changes first settles the one depending on it);
///  - the operator computes dot(d, Ad) while it writes Ad, and dot(r, h) computes dot(r, r) with
///    it; each is remembered with the versions of both operands (every write bumps a vector's
///    version) and used only if neither changed since.
/// The arithmetic is that of the plain operations; only the summation order of the fused dot
/// products differs (still fixed blocks in a fixed order: the same bits for any thread count).
// Work vectors of the solves in progress on this thread (see CgWorkspace).
thread_local CgWorkspace* t_workspace = nullptr;

class GridVector {
 public:
  typedef double CoeffType;
  // OpenNL makes its work vectors with this constructor and writes every interior cell before
  // reading it (r = A x - b, d = M r, h and Ad copies); only the ghost cells must be 0. A spare
  // vector is 0 there already (no operation of the solve writes a ghost: the stencils skip
  // them and axpy/scal keep 0 at 0), so it is not cleared again (4 vector writes per solve).
  explicit GridVector(unsigned int n) {
    if (!take(n)) v_.assign(n, 0.0);
  }
  GridVector(const GridVector& o) {
    o.settle();
    if (!take(o.dimension())) v_ = o.v_;
    else std::memcpy(v_.data(), o.v_.data(), sizeof(double) * v_.size());
  }
  GridVector& operator=(const GridVector&) = delete;
  ~GridVector() {
    release();                       // a vector still reading this one gets its update now
    if (pend_src != nullptr) pend_src->dependent = nullptr;
    if (t_workspace != nullptr && !v_.empty()) t_workspace->spare.push_back(std::move(v_));
  }
  unsigned int dimension() const { return unsigned(v_.size()); }
  double& operator[](unsigned int i) { return data()[i]; }
  const double& operator[](unsigned int i) const { return data()[i]; }
  double* data() {
    settle();
    release();
    ++version_;
    return v_.data();
  }
  const double* data() const {
    settle();
    return v_.data();
  }
  std::vector<double>& storage() {
    settle();
    release();
    ++version_;
    return v_;
  }
  // For the BLAS below.
  double* raw() { return v_.data(); }
  const double* raw() const { return v_.data(); }
  mutable double scale = 1.0;            // pending factor of a lazy scal
  mutable std::uint64_t version_ = 0;
  // A remembered dot product with `partner` (this == partner: the squared norm).
  mutable const GridVector* partner = nullptr;
  mutable std::uint64_t version_self = 0, version_partner = 0;
  mutable double cached = 0;
  // A lazy axpy: this += pend_a * (pend_src's stored values, unchanged since: a vector settles
  // its `dependent` before its stored values change). The logical value is
  // scale * (stored + pend_a * pend_src): deferral happens only at scale 1.
  mutable const GridVector* pend_src = nullptr;
  mutable double pend_a = 0;
  mutable const GridVector* dependent = nullptr;

  /// Settles the vector whose pending update reads this one (before this one's storage changes).
  void release() const {
    if (dependent != nullptr) dependent->apply_pending();
  }
  void apply_pending() const {
    if (pend_src == nullptr) return;
    release();
    const GridVector* src = pend_src;
    const double a = pend_a;
    pend_src = nullptr;
    src->dependent = nullptr;
    double* v = const_cast<double*>(v_.data());
    const double* sv = src->v_.data();
    parallel_for(0, std::int64_t(v_.size() + kChunk - 1) / kChunk, [&](std::int64_t b) {
      const std::int64_t end = std::min(std::int64_t(v_.size()), (b + 1) * kChunk);
      for (std::int64_t i = b * kChunk; i < end; ++i) v[i] += a * sv[i];
    });
    ++version_;
  }

  void settle() const {
    apply_pending();
    if (scale == 1.0) return;
    release();
    const double a = scale;
    scale = 1.0;
    double* v = const_cast<double*>(v_.data());
    parallel_for(0, std::int64_t(v_.size() + kChunk - 1) / kChunk, [&](std::int64_t b) {
      const std::int64_t end = std::min(std::int64_t(v_.size()), (b + 1) * kChunk);
      for (std::int64_t i = b * kChunk; i < end; ++i) v[i] *= a;
    });
    ++version_;
  }
  void remember(const GridVector& other, double value) const {
    partner = &other;
    version_self = version_;
    version_partner = other.version_;
    cached = value;
  }
  bool recall(const GridVector& other, double& value) const {
    if (partner != &other || version_self != version_ || version_partner != other.version_)
      return false;
    value = cached;
    return true;
  }
  static constexpr std::int64_t kChunk = 16384;

 private:
  std::vector<double> v_;

  // Reuses a spare vector of the right size: a fresh 8 MB vector costs its page faults and the
  // kernel's zeroing on every solve, about a tenth of a 100^3 solve.
  bool take(unsigned int n) {
    if (t_workspace == nullptr || n == 0) return false;
    auto& spare = t_workspace->spare;
    for (size_t i = spare.size(); i-- > 0;)
      if (spare[i].size() == n) {
        v_ = std::move(spare[i]);
        spare.erase(spare.begin() + std::ptrdiff_t(i));
        return true;
      }
    return false;
  }
};

/// sum x[i] y[i] over [0, n) with four interleaved partial sums (independent add chains), added
/// in a fixed order: the same bits for the same inputs.
inline double dot4(const double* x, const double* y, std::int64_t n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::int64_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += x[i] * y[i];
    s1 += x[i + 1] * y[i + 1];
    s2 += x[i + 2] * y[i + 2];
    s3 += x[i + 3] * y[i + 3];
  }
  for (; i < n; ++i) s0 += x[i] * y[i];
  return (s0 + s1) + (s2 + s3);
}

/// The matrix-free operator, with OpenNL's `dimension()` and `mult(A, x, y)` (below).
struct GridOperator {
  const Problem* problem;
  const IterationHook* hook;
  unsigned int dimension() const { return unsigned(problem->grid.count); }
};

struct MultigridPC {
  const Multigrid* mg;
  const Problem* problem;
};

void mult(const GridOperator& A, const GridVector& x, GridVector& y) {
  if (*A.hook) (*A.hook)();
  const Problem& p = *A.problem;
  const Padded& P = p.grid;
  const std::int64_t sy = P.sy, sz = P.sz;
  const double* xv = x.data();
  double* yv = y.data();
  const std::uint8_t* d = p.diag.data();
  const double* w = p.screen.empty() ? nullptr : p.screen.data();
  // dot(x, y) per slab, summed in slab order below (y is 0 outside the interior slabs).
  std::vector<double> partial(size_t(P.dims.z + 2), 0.0);
  parallel_for(1, P.dims.z + 1, [&](std::int64_t k) {
    double dot = 0;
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
      if (w != nullptr) {
        // The screened term (0 at cells without a target and at non-unknowns).
        const double* wr = w + row;
        for (std::int64_t i = 1; i <= P.dims.x; ++i) yr[i] += wr[i] * xr[i];
      }
      // The row's share of dot(x, y), from L1 and in a separate loop so the stencil loop above
      // vectorizes (an in-order reduction would keep it scalar).
      dot += dot4(xr + 1, yr + 1, P.dims.x);
    }
    partial[size_t(k)] = dot;
  });
  double dot = 0;
  for (double v : partial) dot += v;
  // Ghost rows and slabs of y are never written: 0 from construction (OpenNL's work vectors)
  // or from the caller's vector.
  y.remember(x, dot);
}

// h = M^-1 r. In OpenNL's loop r's update r -= alpha Ad is still pending here (lazy axpy) and
// dot(r, h), dot(r, r) come right after: the V-cycle applies the update in its first pass and
// computes both dot products in its last (two passes over r fewer per iteration; the values
// are those of the separate passes, the dot products summed per slab, in slab order).
void mult(const MultigridPC& M, const GridVector& x, GridVector& y) {
  const Padded& P = M.problem->grid;
  x.release();                                    // nothing reads r's old values after this
  const GridVector* src = x.pend_src;
  double a = 0;
  if (src != nullptr && x.scale == 1.0 && src->scale == 1.0 && src->pend_src == nullptr) {
    // src's stored values are its values (nothing pending on it): read them in the first pass.
    a = x.pend_a;
    x.pend_src = nullptr;
    src->dependent = nullptr;
  } else {
    src = nullptr;
    x.settle();
  }
  ++x.version_;
  double* rv = const_cast<double*>(x.raw());
  double* yv = y.data();
  std::vector<double> rz(size_t(P.pdims.z)), rr(size_t(P.pdims.z));
  if (M.mg->apply_fused(rv, src != nullptr ? src->raw() : nullptr, a, yv, rz.data(), rr.data())) {
    double s_rz = 0, s_rr = 0;
    for (size_t k = 0; k < rz.size(); ++k) {
      s_rz += rz[k];
      s_rr += rr[k];
    }
    y.remember(x, s_rz);
    x.remember(x, s_rr);
  }
}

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
    if (y.scale == 1.0) {
      // Deferred (see GridVector): y's stored values stay as they are until it is read.
      y.settle();
      y.release();
      x.release();
      y.pend_src = &x;
      y.pend_a = a;
      x.dependent = &y;
      ++y.version_;
      return;
    }
    // y = b y + a x in one pass, with the update that reads y's old values riding along.
    y.apply_pending();
    const double b = y.scale;
    y.scale = 1.0;
    const VectorType* dep = y.dependent;
    double da = 0;
    double* dv = nullptr;
    if (dep != nullptr) {
      dep->release();
      da = dep->pend_a;
      dv = const_cast<double*>(dep->raw());
      dep->pend_src = nullptr;
      ++dep->version_;
      y.dependent = nullptr;
    }
    ++y.version_;
    double* yv = y.raw();
    const std::int64_t n = x.dimension(), k = VectorType::kChunk;
    coif::parallel_for(0, (n + k - 1) / k, [&](std::int64_t c) {
      const std::int64_t end = std::min(n, (c + 1) * k);
      if (dv != nullptr)
        for (std::int64_t i = c * k; i < end; ++i) {
          dv[i] += da * yv[i];
          yv[i] = b * yv[i] + a * xv[i];
        }
      else
        for (std::int64_t i = c * k; i < end; ++i) yv[i] = b * yv[i] + a * xv[i];
    });
  }
  static void scal(double a, VectorType& x) {
    x.scale *= a;
    ++x.version_;
  }
  static void copy(const VectorType& x, VectorType& y) {
    std::memcpy(y.data(), x.data(), sizeof(double) * x.dimension());
  }
  static double dot(const VectorType& x, const VectorType& y) {
    using coif::field::detail::kBlock;
    double s = 0;
    if (y.recall(x, s) || x.recall(y, s)) return s;
    const std::int64_t n = x.dimension();
    const std::int64_t blocks = (n + kBlock - 1) / kBlock;
    const bool self = &x == &y;
    std::vector<double> partial(size_t(blocks), 0.0), partial_xx(size_t(blocks), 0.0);
    const double* xv = x.data();
    const double* yv = y.data();
    coif::parallel_for(0, blocks, [&](std::int64_t b) {
      const std::int64_t end = std::min(n, (b + 1) * kBlock);
      const std::int64_t i0 = b * kBlock;
      partial[size_t(b)] = coif::field::detail::dot4(xv + i0, yv + i0, end - i0);
      // The block is in L1/L2 now: the second product costs no memory traffic.
      partial_xx[size_t(b)] = self ? partial[size_t(b)]
                                   : coif::field::detail::dot4(xv + i0, xv + i0, end - i0);
    });
    double sxx = 0;
    for (size_t b = 0; b < partial.size(); ++b) {
      s += partial[b];
      sxx += partial_xx[b];
    }
    // CG asks for (r, r) right after (r, h): x's squared norm comes with the same pass.
    if (!self) x.remember(x, sxx);
    return s;
  }
};

}  // namespace OpenNL

namespace coif::field::detail {

CgResult solve_multigrid_cg(const Problem& p, const Multigrid& mg, std::vector<double>& b,
                            std::vector<double>& x, double tolerance, int max_iterations,
                            const IterationHook& hook, CgWorkspace* workspace) {
  const unsigned n = unsigned(p.grid.count);
  CgWorkspace* const outer = t_workspace;
  t_workspace = workspace;
  struct Restore {
    CgWorkspace* outer;
    ~Restore() { t_workspace = outer; }
  } restore{outer};
  // b and x are lent to OpenNL's vectors (no copy): b is only read, x is the solution.
  GridVector bv(0), xv(0);
  bv.storage().swap(b);
  xv.storage().swap(x);
  int calls = 0;
  IterationHook counting = [&]() {
    ++calls;
    if (hook) hook();
  };
  GridOperator A{&p, &counting};
  MultigridPC M{&mg, &p};
  OpenNL::Solver_preconditioned_CG<GridOperator, MultigridPC, GridVector> solver;
  solver.set_epsilon(tolerance);
  solver.set_max_iter(unsigned(max_iterations));
  (void)n;
  CgResult r;
  try {
    r.converged = solver.solve(A, M, bv, xv);
  } catch (...) {
    xv.storage().swap(x);
    bv.storage().swap(b);
    throw;
  }
  xv.storage().swap(x);
  bv.storage().swap(b);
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
    A.set_coef(r, r, double(p.diag[c]) + (p.screen.empty() ? 0.0 : p.screen[size_t(c)]), true);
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
