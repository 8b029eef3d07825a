#include "coif/field/field_solve.h"

#include <gtest/gtest.h>

#include <cmath>

#include <omp.h>

#include <glm/geometric.hpp>

#include "field/bench_scene.h"

namespace coif::field {
namespace {

using volume::CellKind;
using volume::Volume;

Volume empty_volume(glm::ivec3 n) {
  auto v = volume::make_volume({{0, 0, 0}, glm::dvec3(n), 1.0}, nullptr);
  EXPECT_TRUE(v.has_value());
  return std::move(*v);
}

void constrain(Volume& v, glm::ivec3 c, glm::vec3 value) {
  const std::int64_t i = v.grid.index(c);
  v.kind[i] = CellKind::Surface;
  v.direction[i] = value;
}

// The discrete equations, computed from the volume alone (independently of the solver's own
// assembly): for every free cell, sum over its non-removed in-box neighbours of (x_i - x_j) = 0,
// with x_j the Dirichlet value at constrained neighbours. Returns |residual| / |rhs| per component.
glm::dvec3 relative_residual(const Volume& v, const std::vector<glm::dvec3>& x) {
  const volume::Grid& g = v.grid;
  glm::dvec3 r2(0.0), b2(0.0);
  const glm::ivec3 o[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::int64_t i = 0; i < g.count(); ++i) {
    if (!v.unknown(i)) continue;
    const glm::ivec3 c = g.coords(i);
    glm::dvec3 r(0.0), b(0.0);
    for (const glm::ivec3& d : o) {
      if (!g.contains(c + d)) continue;
      const std::int64_t j = g.index(c + d);
      if (v.removed(j)) continue;
      if (v.constrained(j)) {
        r += x[i] - glm::dvec3(v.direction[j]);
        b += glm::dvec3(v.direction[j]);
      } else {
        r += x[i] - x[j];
      }
    }
    r2 += r * r;
    b2 += b * b;
  }
  return glm::sqrt(r2) / glm::sqrt(b2);
}

TEST(FieldSolve, SolutionSatisfiesTheDiscreteEquationsAndKeepsDirichletCells) {
  const Volume v = test::bench_volume(40);
  FieldSolver solver;
  auto f = solver.solve(v);
  ASSERT_TRUE(f.has_value()) << f.error().message;
  const FieldStats& st = solver.stats();
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(st.unreached, 0);
  EXPECT_GT(st.levels, 2);
  const glm::dvec3 rel = relative_residual(v, solver.unnormalised());
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(rel[c], 2e-6) << "component " << c;
    EXPECT_NEAR(rel[c], st.residual[c], 1e-9) << "reported residual differs from the true one";
    EXPECT_GT(st.iterations[c], 0);
  }
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    ASSERT_NEAR(glm::length(f->direction[i]), 1.0f, 1e-5f) << "cell " << i << " not unit";
    if (v.constrained(i)) {
      ASSERT_TRUE(f->own[i]);
      ASSERT_NEAR(glm::dot(f->direction[i], v.direction[i]), 1.0f, 1e-6f) << "cell " << i;
    }
  }
}

TEST(FieldSolve, MultigridAndJacobiAgree) {
  const Volume v = test::bench_volume(24);
  FieldOptions o;
  o.tolerance = 1e-10;
  FieldSolver mg(o);
  o.preconditioner = Preconditioner::Jacobi;
  FieldSolver jacobi(o);
  ASSERT_TRUE(mg.solve(v).has_value());
  ASSERT_TRUE(jacobi.solve(v).has_value());
  EXPECT_TRUE(mg.stats().converged);
  EXPECT_TRUE(jacobi.stats().converged);
  EXPECT_EQ(jacobi.stats().levels, 1);
  const auto a = mg.unnormalised(), b = jacobi.unnormalised();
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, glm::length(a[i] - b[i]));
  EXPECT_LT(worst, 1e-7);
  // The preconditioner earns its keep.
  EXPECT_LT(mg.stats().iterations[0] * 5, jacobi.stats().iterations[0]);
}

// A linear function is discretely harmonic: with it as Dirichlet data on the whole box boundary
// the solve must reproduce it inside (values chosen exact in float).
TEST(FieldSolve, ReproducesALinearFieldExactly) {
  const glm::ivec3 n(12, 10, 9);
  Volume v = empty_volume(n);
  auto linear = [](glm::ivec3 c) {
    return glm::dvec3(0.25 * c.x - 0.5 * c.y + 0.125 * c.z + 1.0, 0.5 * c.y - 2.0,
                      -0.25 * c.x + 0.375 * c.z + 0.5);
  };
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      for (int i = 0; i < n.x; ++i)
        if (i == 0 || j == 0 || k == 0 || i == n.x - 1 || j == n.y - 1 || k == n.z - 1)
          constrain(v, {i, j, k}, glm::vec3(linear({i, j, k})));
  FieldOptions o;
  o.tolerance = 1e-13;
  FieldSolver solver(o);
  auto f = solver.solve(v);
  ASSERT_TRUE(f.has_value());
  const auto x = solver.unnormalised();
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    if (!v.unknown(i)) continue;
    const glm::dvec3 want = linear(v.grid.coords(i));
    ASSERT_LT(glm::length(x[i] - want), 1e-9) << "cell " << i;
    if (glm::length(want) > 1e-3) {
      ASSERT_NEAR(glm::dot(glm::dvec3(f->direction[i]), glm::normalize(want)), 1.0, 1e-6);
    }
  }
}

// Removed cells and the box walls are no-flux: Dirichlet data on two opposite faces only gives the
// 1D linear profile between them, whatever the walls and an obstacle aligned with the flow.
TEST(FieldSolve, WallsAndRemovedCellsAreNoFlux) {
  const glm::ivec3 n(9, 6, 5);
  Volume v = empty_volume(n);
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j) {
      constrain(v, {0, j, k}, {1, 0, 0});
      constrain(v, {n.x - 1, j, k}, {1, 1, 0});
    }
  // A slab of removed cells parallel to the gradient (normal along y) changes nothing.
  for (int i = 1; i < n.x - 1; ++i)
    for (int k = 0; k < n.z; ++k) v.kind[v.grid.index(i, 2, k)] = CellKind::Body;
  FieldOptions o;
  o.tolerance = 1e-12;
  FieldSolver solver(o);
  ASSERT_TRUE(solver.solve(v).has_value());
  const auto x = solver.unnormalised();
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    if (!v.unknown(i)) continue;
    const double t = v.grid.coords(i).x / double(n.x - 1);
    ASSERT_NEAR(x[i].x, 1.0, 1e-9);
    ASSERT_NEAR(x[i].y, t, 1e-9) << "cell " << i;
    ASSERT_NEAR(x[i].z, 0.0, 1e-12);
  }
}

TEST(FieldSolve, NearZeroCellsAndHolesTakeTheNearestValidDirection) {
  const glm::ivec3 n(9, 3, 3);
  Volume v = empty_volume(n);
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j) {
      constrain(v, {0, j, k}, {1, 0, 0});
      constrain(v, {8, j, k}, {-1, 0, 0});
    }
  // Removed cells next to each wall (symmetric, so the mid plane stays at 0), and below a free
  // pocket sealed off by removed cells.
  Volume sealed = v;
  v.kind[v.grid.index(1, 1, 1)] = CellKind::Body;
  v.kind[v.grid.index(7, 1, 1)] = CellKind::Body;
  FieldSolver solver;
  auto f = solver.solve(v);
  ASSERT_TRUE(f.has_value());
  // The mid plane x = 4 solves to ~0 (opposite constraints meet): filled from a neighbour.
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j) {
      const std::int64_t mid = v.grid.index(4, j, k);
      EXPECT_FALSE(f->own[mid]);
      EXPECT_NEAR(std::abs(f->direction[mid].x), 1.0f, 1e-6f);
      EXPECT_TRUE(f->own[v.grid.index(3, j, k)]);
      EXPECT_NEAR(f->direction[v.grid.index(3, j, k)].x, 1.0f, 1e-6f);
      EXPECT_NEAR(f->direction[v.grid.index(5, j, k)].x, -1.0f, 1e-6f);
    }
  EXPECT_EQ(f->direction[v.grid.index(1, 1, 1)], glm::vec3(1, 0, 0));
  EXPECT_EQ(f->direction[v.grid.index(7, 1, 1)], glm::vec3(-1, 0, 0));
  EXPECT_FALSE(f->own[v.grid.index(1, 1, 1)]);
  EXPECT_EQ(solver.stats().filled, 9 + 2);

  // Seal cells x = 6, 7 off behind a removed wall at x = 5 and drop the -x constraint.
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j) {
      sealed.kind[sealed.grid.index(5, j, k)] = CellKind::Body;
      sealed.kind[sealed.grid.index(8, j, k)] = CellKind::Free;
    }
  auto g = solver.solve(sealed);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(solver.stats().unreached, 3 * 9);
  for (int i = 5; i < 9; ++i)
    EXPECT_EQ(g->direction[sealed.grid.index(i, 1, 1)], glm::vec3(1, 0, 0)) << i;
}

TEST(FieldSolve, WarmStartAfterAStrokeEditTakesFewerIterations) {
  const Volume before = test::bench_volume(32);
  const Volume moved = test::bench_volume(32, {0.1, 3.0});   // the curtain moved and turned
  const Volume turned = test::bench_volume(32, {0.1, 5.0});  // then only its flow turned
  FieldSolver solver;
  ASSERT_TRUE(solver.solve(before).has_value());
  const FieldStats cold = solver.stats();
  EXPECT_FALSE(cold.warm);
  ASSERT_TRUE(solver.solve(moved).has_value());
  const FieldStats warm = solver.stats();
  EXPECT_TRUE(warm.warm);
  EXPECT_TRUE(warm.converged);
  const int cold_total = cold.iterations[0] + cold.iterations[1] + cold.iterations[2];
  const int warm_total = warm.iterations[0] + warm.iterations[1] + warm.iterations[2];
  EXPECT_LT(warm_total, cold_total);
  // Same cells, new flows: the hierarchy is reused as well.
  ASSERT_TRUE(solver.solve(turned).has_value());
  EXPECT_TRUE(solver.stats().reused_setup);
  // A fresh solver (or the one-off function) is cold and gives the same field to tolerance.
  FieldStats fresh;
  auto f = solve_field(turned, {}, &fresh);
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(fresh.warm);
  EXPECT_TRUE(fresh.converged);
}

// The warm start's local box solve (src/field/local_correction.h) must leave the stopping rule
// as it was: the final true residual at tolerance on every component, the same field as a solve
// without it, and a smaller residual for the global CG to start from.
TEST(FieldSolve, LocalCorrectionAfterAStrokeEditKeepsTheToleranceAndHelps) {
  const Volume before = test::bench_volume(48);
  const Volume moved = test::bench_volume(48, {0.0, 0.0, 0.5, 10.0});  // one stroke moved
  FieldOptions plain_options, local_options;
  plain_options.local_margin = 0;
  local_options.local_margin = 6;   // the default 16 is sized for 100^3: at 48^3 the box would
                                    // exceed half the grid and be skipped
  FieldSolver local(local_options), plain(plain_options);
  ASSERT_TRUE(local.solve(before).has_value());
  ASSERT_TRUE(plain.solve(before).has_value());
  EXPECT_EQ(local.stats().local_cells, 0);   // a cold solve has nothing to repair
  ASSERT_TRUE(local.solve(moved).has_value());
  ASSERT_TRUE(plain.solve(moved).has_value());
  const FieldStats& a = local.stats();
  const FieldStats& b = plain.stats();
  ASSERT_TRUE(a.warm && b.warm);
  EXPECT_TRUE(a.converged);
  EXPECT_GT(a.local_cells, 0);
  EXPECT_LT(a.local_cells, moved.grid.count() / 2) << "the box should cover the edit, not the grid";
  EXPECT_GT(a.local_iterations, 0);
  EXPECT_EQ(b.local_cells, 0);
  const std::vector<glm::dvec3> xa = local.unnormalised(), xb = plain.unnormalised();
  const glm::dvec3 rel = relative_residual(moved, xa);
  double worst = 0;
  for (size_t i = 0; i < xa.size(); ++i) worst = std::max(worst, glm::length(xa[i] - xb[i]));
  EXPECT_LT(worst, 1e-4);
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(rel[c], 2e-6) << "component " << c;
    EXPECT_NEAR(rel[c], a.residual[c], 1e-9);
    EXPECT_LT(a.start_residual[c] * 10, b.start_residual[c]) << "component " << c;
    EXPECT_LE(a.iterations[c], b.iterations[c]) << "component " << c;
  }
}

// A warm re-solve after a real edit (one stroke moved: cells change kind in a band, Dirichlet
// data changes) must stop at the cold solve's absolute target, |b - A x| <= tolerance |b| with
// the system's |b| (not tolerance times its own smaller starting residual), checked with the
// residual computed from the volume alone; cells the edit freed start from their old Dirichlet
// values, so the CG starts well below |b|.
TEST(FieldSolve, WarmSolveAfterMovingAStrokeReachesTheColdResidual) {
  const Volume before = test::bench_volume(40);
  const Volume moved = test::bench_volume(40, {0.0, 0.0, 0.5, 10.0});
  std::int64_t changed_kind = 0;
  for (std::int64_t i = 0; i < moved.grid.count(); ++i)
    changed_kind += before.constrained(i) != moved.constrained(i);
  ASSERT_GT(changed_kind, 20) << "the edit should move constraints, not only their data";
  FieldOptions o;
  o.local_margin = 0;   // the global CG alone does the work
  FieldSolver warm(o);
  ASSERT_TRUE(warm.solve(before).has_value());
  ASSERT_TRUE(warm.solve(moved).has_value());
  const FieldStats& w = warm.stats();
  ASSERT_TRUE(w.warm);
  EXPECT_TRUE(w.converged);
  FieldSolver cold(o);
  ASSERT_TRUE(cold.solve(moved).has_value());
  const FieldStats& c = cold.stats();
  const glm::dvec3 rw = relative_residual(moved, warm.unnormalised());
  const glm::dvec3 rc = relative_residual(moved, cold.unnormalised());
  const std::vector<glm::dvec3> xw = warm.unnormalised(), xc = cold.unnormalised();
  double worst = 0;
  for (size_t i = 0; i < xw.size(); ++i) worst = std::max(worst, glm::length(xw[i] - xc[i]));
  EXPECT_LT(worst, 1e-4);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(rw[k], 2e-6) << "component " << k;
    EXPECT_LE(rc[k], 2e-6) << "component " << k;
    EXPECT_NEAR(rw[k], w.residual[k], 1e-9) << "reported residual differs from the true one";
    EXPECT_LT(w.start_residual[k], 0.1) << "component " << k;
    EXPECT_LT(w.iterations[k], c.iterations[k]) << "component " << k;
  }
}

TEST(FieldSolve, RefusesAVolumeWithoutConstraintsAndBadOptions) {
  const Volume v = empty_volume({4, 4, 4});
  auto f = solve_field(v);
  ASSERT_FALSE(f.has_value());
  EXPECT_EQ(f.error().kind, ErrorKind::BadInput);
  EXPECT_NE(f.error().message.find("no constrained cell"), std::string::npos);
  Volume c = v;
  constrain(c, {0, 0, 0}, {0, 1, 0});
  FieldOptions o;
  o.tolerance = 0;
  EXPECT_FALSE(solve_field(c, o).has_value());
  o = {};
  o.coarse_scale = 2;
  EXPECT_FALSE(solve_field(c, o).has_value());
  o = {};
  o.smoothing = 0;
  EXPECT_FALSE(solve_field(c, o).has_value());
  o = {};
  o.local_margin = -1;
  auto bad = solve_field(c, o);
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("local_margin"), std::string::npos);
  // A single constraint in an otherwise free box gives its direction everywhere.
  auto g = solve_field(c);
  ASSERT_TRUE(g.has_value());
  for (const glm::vec3& d : g->direction) ASSERT_NEAR(d.y, 1.0f, 1e-5f);
}

// Dot products are summed in fixed blocks and every sweep's result is independent of how the
// slabs are split among threads, so the field is the same bits on 1 or 2 threads.
TEST(FieldSolve, SameBitsForAnyThreadCount) {
  const Volume v = test::bench_volume(28);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  FieldSolver one;
  ASSERT_TRUE(one.solve(v).has_value());
  omp_set_num_threads(2);
  FieldSolver two;
  ASSERT_TRUE(two.solve(v).has_value());
  omp_set_num_threads(threads);
  EXPECT_EQ(one.unnormalised(), two.unnormalised());
  EXPECT_EQ(one.stats().iterations[1], two.stats().iterations[1]);
}

TEST(FieldSolve, CancellingStopsTheSolve) {
  const Volume v = test::bench_volume(24);
  NullProgress progress;
  progress.request_cancel();
  auto f = solve_field(v, {}, nullptr, progress);
  ASSERT_FALSE(f.has_value());
  EXPECT_EQ(f.error().kind, ErrorKind::Cancelled);
}

}  // namespace
}  // namespace coif::field
