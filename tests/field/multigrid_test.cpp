// The multigrid preconditioner's fused fine-level passes (restriction riding along the
// pre-smoothing pass, prolongation along the post-smoothing pass, src/field/multigrid.cpp)
// against the separate passes they replace, and the problem's one-pass residual norms against
// the residual computed component by component.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <omp.h>

#include "field/bench_scene.h"
#include "multigrid.h"
#include "problem.h"

namespace coif::field::detail {
namespace {

// A random vector that is 0 at non-unknowns (as every vector of the solve is).
std::vector<double> random_vector(const Problem& p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(size_t(p.grid.count), 0.0);
  for (std::int64_t i = 0; i < p.grid.count; ++i)
    if (p.diag[i]) v[size_t(i)] = u(rng);
  return v;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Odd and even sizes (odd axes end in half-empty coarse cells and ghost pairs), one or two
// smoothing sweeps, one or two threads (the thread chunks split the pipeline differently).
TEST(Multigrid, FusedPassesEqualTheSeparatePasses) {
  const int threads = omp_get_max_threads();
  for (int n : {27, 32}) {
    const volume::Volume v = test::bench_volume(n);
    const Problem p = build_problem(v);
    ASSERT_GT(p.unknowns, 0);
    for (int smoothing : {1, 2}) {
      MultigridOptions separate, fused;
      separate.smoothing = fused.smoothing = smoothing;
      separate.fused = false;
      fused.fused = true;
      separate.parallel_cells = fused.parallel_cells = 1;  // the parallel path at test sizes
      fused.parallel_fused_cells = 1;                       // coarse levels on threads too
      const Multigrid a(p, separate), b(p, fused);
      ASSERT_GT(a.levels(), 2);
      const std::vector<double> r = random_vector(p, unsigned(n * 10 + smoothing));
      std::vector<double> za(size_t(p.grid.count), 0.0);
      a.apply(r.data(), za.data());
      const double scale = max_abs(za);
      ASSERT_GT(scale, 0);
      std::vector<double> first_bits;
      for (int t : {1, 2}) {
        omp_set_num_threads(t);
        std::vector<double> zb(size_t(p.grid.count), 0.0);
        b.apply(r.data(), zb.data());
        // Thread chunks change the order of the passes' work, never the arithmetic.
        if (first_bits.empty()) first_bits = zb;
        else EXPECT_EQ(zb, first_bits) << "fused passes differ between 1 and 2 threads";
        double worst = 0;
        for (size_t i = 0; i < za.size(); ++i) {
          worst = std::max(worst, std::abs(za[i] - zb[i]));
          if (!p.diag[i]) {
            ASSERT_EQ(zb[i], 0.0) << "non-unknown cell " << i << " written";
          }
        }
        EXPECT_LE(worst, 1e-6 * scale) << n << "^3, " << smoothing << " sweeps, " << t
                                       << " threads";
      }
      omp_set_num_threads(threads);
    }
  }
}

// Thin and odd grids (one-cell axes, odd slab counts, chunks of three slabs): the fused passes
// still equal the separate ones.
TEST(Multigrid, FusedPassesOnThinAndOddGrids) {
  const int threads = omp_get_max_threads();
  for (const glm::ivec3 dims : {glm::ivec3(1, 7, 13), glm::ivec3(5, 1, 9), glm::ivec3(9, 6, 7),
                                glm::ivec3(3, 3, 6)}) {
    auto made = volume::make_volume({{0, 0, 0}, glm::dvec3(dims), 1.0}, nullptr);
    ASSERT_TRUE(made.has_value());
    volume::Volume v = std::move(*made);
    std::mt19937 rng(unsigned(dims.x * 100 + dims.y * 10 + dims.z));
    for (std::int64_t i = 0; i < v.grid.count(); ++i) {
      const unsigned pick = rng() % 10;
      if (pick == 0) {
        v.kind[size_t(i)] = volume::CellKind::Surface;
        v.direction[size_t(i)] = glm::vec3(0, 1, 0);
      } else if (pick == 1) {
        v.kind[size_t(i)] = volume::CellKind::Body;
      }
    }
    const Problem p = build_problem(v);
    if (p.unknowns == 0) continue;
    MultigridOptions separate, fused;
    separate.fused = false;
    separate.parallel_cells = fused.parallel_cells = 1;
    fused.parallel_fused_cells = 1;
    const Multigrid a(p, separate), b(p, fused);
    const std::vector<double> r = random_vector(p, 3);
    std::vector<double> za(size_t(p.grid.count), 0.0);
    a.apply(r.data(), za.data());
    for (int t : {1, 2}) {
      omp_set_num_threads(t);
      std::vector<double> zb(size_t(p.grid.count), 0.0);
      b.apply(r.data(), zb.data());
      double worst = 0;
      for (size_t i = 0; i < za.size(); ++i) worst = std::max(worst, std::abs(za[i] - zb[i]));
      EXPECT_LE(worst, 1e-6 * std::max(1.0, max_abs(za)))
          << dims.x << "x" << dims.y << "x" << dims.z << ", " << t << " threads";
    }
    omp_set_num_threads(threads);
  }
}

// CG's residual update and dot products riding along the V-cycle's passes (apply_fused) give
// the values of the separate operations.
TEST(Multigrid, UpdateAndDotProductsRidingAlongEqualSeparatePasses) {
  const volume::Volume v = test::bench_volume(30);
  const Problem p = build_problem(v);
  MultigridOptions o;
  o.parallel_cells = 1;
  const Multigrid mg(p, o);
  const std::vector<double> r0 = random_vector(p, 7), u = random_vector(p, 8);
  const double a = -0.37;
  // Separate: r = r0 + a u, z = M^-1 r, then the dot products.
  std::vector<double> r = r0, z(size_t(p.grid.count), 0.0);
  for (size_t i = 0; i < r.size(); ++i) r[i] += a * u[i];
  mg.apply(r.data(), z.data());
  double rz = 0, rr = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    rz += r[i] * z[i];
    rr += r[i] * r[i];
  }
  // Fused.
  std::vector<double> rf = r0, zf(size_t(p.grid.count), 0.0);
  std::vector<double> prz(size_t(p.grid.pdims.z)), prr(size_t(p.grid.pdims.z));
  ASSERT_TRUE(mg.apply_fused(rf.data(), u.data(), a, zf.data(), prz.data(), prr.data()));
  double frz = 0, frr = 0;
  for (size_t k = 0; k < prz.size(); ++k) {
    frz += prz[k];
    frr += prr[k];
  }
  EXPECT_EQ(rf, r) << "the update is the same arithmetic";
  double worst = 0;
  for (size_t i = 0; i < z.size(); ++i) worst = std::max(worst, std::abs(z[i] - zf[i]));
  EXPECT_LE(worst, 1e-6 * max_abs(z));
  EXPECT_NEAR(frz, rz, 1e-9 * std::abs(rz));
  EXPECT_NEAR(frr, rr, 1e-12 * rr);
}

TEST(Problem, ResidualNormsEqualTheResidualPerComponent) {
  const volume::Volume v = test::bench_volume(23);
  const Problem p = build_problem(v);
  std::vector<double> x[3];
  for (int c = 0; c < 3; ++c) x[c] = random_vector(p, unsigned(c + 1));
  const double* xs[3] = {x[0].data(), x[1].data(), x[2].data()};
  double rn[3], bn[3];
  residual_norms(p, xs, rn, bn);
  std::vector<double> r(size_t(p.grid.count));
  for (int c = 0; c < 3; ++c) {
    residual(p, p.rhs[c].data(), x[c].data(), r.data());
    double r2 = 0, b2 = 0;
    for (size_t i = 0; i < r.size(); ++i) {
      r2 += r[i] * r[i];
      b2 += p.rhs[c][i] * p.rhs[c][i];
    }
    EXPECT_NEAR(rn[c], std::sqrt(r2), 1e-12 * std::sqrt(r2)) << "component " << c;
    EXPECT_NEAR(bn[c], std::sqrt(b2), 1e-12 * std::sqrt(b2)) << "component " << c;
  }
  // A null x is x = 0: the residual is b.
  const double* zero[3] = {nullptr, nullptr, nullptr};
  residual_norms(p, zero, rn, bn);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(rn[c], bn[c]);
}

}  // namespace
}  // namespace coif::field::detail
