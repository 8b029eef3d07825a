// The screened Poisson term of soft targets (field_solve.h SoftTargets): (L + W) x = W t with the
// Dirichlet cells still hard, solved by multigrid-preconditioned and Jacobi-preconditioned CG.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "coif/field/field_solve.h"
#include "field/bench_scene.h"

namespace coif::field {
namespace {

using volume::CellKind;
using volume::Volume;

// Every 5th unknown cell of the scene gets a target turned 90 degrees from gravity about z
// (sideways), weight cycling through 0.5, 1, 2.
SoftTargets scattered_targets(const Volume& v) {
  SoftTargets s;
  std::int64_t n = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    if (!v.unknown(i)) continue;
    if (n++ % 5 != 0) continue;
    s.cells.push_back(i);
    s.direction.push_back(glm::normalize(glm::vec3(1.0f, 0.2f, 0.1f)));
    s.weight.push_back(0.5f * float(1 << (n % 3)));
  }
  return s;
}

// (L + W) x - W t - Dirichlet terms, computed from the volume and the targets alone (not the
// solver's assembly); |residual| / |rhs| per component.
glm::dvec3 screened_residual(const Volume& v, const SoftTargets& s,
                             const std::vector<glm::dvec3>& x) {
  const volume::Grid& g = v.grid;
  std::vector<double> w(size_t(g.count()), 0.0);
  std::vector<glm::dvec3> wt(size_t(g.count()), glm::dvec3(0.0));
  for (size_t q = 0; q < s.size(); ++q) {
    w[size_t(s.cells[q])] += s.weight[q];
    wt[size_t(s.cells[q])] += double(s.weight[q]) * glm::dvec3(s.direction[q]);
  }
  glm::dvec3 r2(0.0), b2(0.0);
  const glm::ivec3 o[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::int64_t i = 0; i < g.count(); ++i) {
    if (!v.unknown(i)) continue;
    const glm::ivec3 c = g.coords(i);
    glm::dvec3 r = w[size_t(i)] * x[size_t(i)] - wt[size_t(i)], b = wt[size_t(i)];
    for (const glm::ivec3& d : o) {
      if (!g.contains(c + d)) continue;
      const std::int64_t j = g.index(c + d);
      if (v.removed(j)) continue;
      if (v.constrained(j)) {
        r += x[size_t(i)] - glm::dvec3(v.direction[j]);
        b += glm::dvec3(v.direction[j]);
      } else {
        r += x[size_t(i)] - x[size_t(j)];
      }
    }
    r2 += r * r;
    b2 += b * b;
  }
  return glm::sqrt(r2) / glm::sqrt(b2);
}

TEST(SoftTargets, ScreenedSolutionSatisfiesItsEquations) {
  const Volume v = test::bench_volume(24);
  const SoftTargets s = scattered_targets(v);
  ASSERT_GT(s.size(), 100u);
  FieldOptions o;
  o.tolerance = 1e-9;
  FieldSolver solver(o);
  ASSERT_TRUE(solver.solve(v, &s).has_value());
  EXPECT_TRUE(solver.stats().converged);
  EXPECT_EQ(solver.stats().soft_cells, std::int64_t(s.size()));
  const glm::dvec3 rel = screened_residual(v, s, solver.unnormalised());
  for (int c = 0; c < 3; ++c) EXPECT_LE(rel[c], 1e-8) << "component " << c;
  // Without the targets the same solution is not a solution: the check can tell them apart.
  FieldSolver plain(o);
  ASSERT_TRUE(plain.solve(v).has_value());
  const glm::dvec3 other = screened_residual(v, s, plain.unnormalised());
  EXPECT_GT(other.x, 1e-3);
}

TEST(SoftTargets, MultigridAndJacobiConvergeToTheSameScreenedSolution) {
  const Volume v = test::bench_volume(24);
  const SoftTargets s = scattered_targets(v);
  FieldOptions o;
  o.tolerance = 1e-10;
  FieldSolver mg(o);
  o.preconditioner = Preconditioner::Jacobi;
  FieldSolver jacobi(o);
  ASSERT_TRUE(mg.solve(v, &s).has_value());
  ASSERT_TRUE(jacobi.solve(v, &s).has_value());
  EXPECT_TRUE(mg.stats().converged);
  EXPECT_TRUE(jacobi.stats().converged);
  const auto a = mg.unnormalised(), b = jacobi.unnormalised();
  ASSERT_EQ(a.size(), b.size());
  double worst = 0, moved = 0;
  FieldSolver plain;
  ASSERT_TRUE(plain.solve(v).has_value());
  const auto c = plain.unnormalised();
  for (size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, glm::length(a[i] - b[i]));
    moved = std::max(moved, glm::length(a[i] - c[i]));
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(moved, 0.1) << "the targets should change the field";
}

// The multigrid hierarchy carries the screened diagonal on its smoother and coarse levels: with
// targets on a tenth of the hair's cells the iteration count stays near the unscreened one.
TEST(SoftTargets, PreconditionerKeepsItsRateWithTheScreenedTerm) {
  const Volume v = test::bench_volume(48);
  SoftTargets s;
  std::int64_t n = 0;
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    if (!v.unknown(i) || n++ % 10 != 0) continue;
    s.cells.push_back(i);
    s.direction.push_back(glm::vec3(0, -1, 0));
    s.weight.push_back(2.0f);
  }
  FieldSolver plain, screened;
  ASSERT_TRUE(plain.solve(v).has_value());
  ASSERT_TRUE(screened.solve(v, &s).has_value());
  EXPECT_TRUE(screened.stats().converged);
  for (int c = 0; c < 3; ++c) {
    if (plain.stats().iterations[c] == 0) continue;
    EXPECT_LE(screened.stats().iterations[c], plain.stats().iterations[c] + 3)
        << "component " << c << ": " << plain.stats().iterations[c] << " without targets";
  }
}

// A lone target cell in a field held at u by the box's Dirichlet walls: by Sherman-Morrison its
// value is x = (u + w G t) / (1 + w G), G the cell's entry of L^-1, so the part of the way it
// moves toward t, f = w G / (1 + w G), has f / (1 - f) = w G: proportional to the weight.
TEST(SoftTargets, ALoneTargetPullsItsCellInProportionToItsWeight) {
  const glm::ivec3 n(13, 13, 13);
  auto base = volume::make_volume({{0, 0, 0}, glm::dvec3(n), 1.0}, nullptr);
  ASSERT_TRUE(base.has_value());
  Volume v = std::move(*base);
  const glm::vec3 u(0, -1, 0), t(1, 0, 0);
  for (std::int64_t i = 0; i < v.grid.count(); ++i) {
    const glm::ivec3 c = v.grid.coords(i);
    if (c.x == 0 || c.y == 0 || c.z == 0 || c.x == n.x - 1 || c.y == n.y - 1 || c.z == n.z - 1) {
      v.kind[i] = CellKind::Surface;
      v.direction[i] = u;
    }
  }
  const std::int64_t centre = v.grid.index(6, 6, 6);
  double first = 0;
  for (float w : {0.05f, 0.5f, 5.0f, 50.0f}) {
    SoftTargets s;
    s.cells = {centre};
    s.direction = {t};
    s.weight = {w};
    FieldOptions o;
    o.tolerance = 1e-12;
    FieldSolver solver(o);
    ASSERT_TRUE(solver.solve(v, &s).has_value());
    const glm::dvec3 x = solver.unnormalised()[size_t(centre)];
    // x = (1 - f) u + f t.
    const double f = x.x;
    EXPECT_NEAR(x.y, -(1 - f), 1e-9);
    EXPECT_NEAR(x.z, 0.0, 1e-9);
    const double g = f / (1 - f) / w;
    if (first == 0) first = g;
    EXPECT_NEAR(g, first, 1e-6 * first) << "weight " << w;
    EXPECT_GT(f, 0);
    EXPECT_LT(f, 1);
  }
  // G of a 3D lattice cell far from the walls is about 0.25 (Watson's integral, 0.2527).
  EXPECT_GT(first, 0.2);
  EXPECT_LT(first, 0.26);
}

TEST(SoftTargets, TargetsOnNonUnknownCellsAreIgnoredAndMismatchedArraysRefused) {
  const Volume v = test::bench_volume(16);
  std::int64_t fixed = -1;
  for (std::int64_t i = 0; i < v.grid.count() && fixed < 0; ++i)
    if (v.constrained(i)) fixed = i;
  ASSERT_GE(fixed, 0);
  SoftTargets s;
  s.cells = {fixed};
  s.direction = {glm::vec3(1, 0, 0)};
  s.weight = {3.0f};
  FieldSolver a, b;
  ASSERT_TRUE(a.solve(v, &s).has_value());
  ASSERT_TRUE(b.solve(v).has_value());
  EXPECT_EQ(a.stats().soft_cells, 0);
  EXPECT_EQ(a.unnormalised(), b.unnormalised());
  s.weight.clear();
  EXPECT_FALSE(a.solve(v, &s).has_value());
}

}  // namespace
}  // namespace coif::field
