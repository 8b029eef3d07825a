// How far can a warm start take the field solve? (issue 4: "a warm re-solve after moving one stroke
// at most 30% of a cold solve", at the same 1e-6 |b| residual as the cold solve.) This program
// measures the two quantities that decide it, on the field benchmark's scene at 100^3 and its
// one-stroke edit (tests/field/bench_scene.h, FieldWarm/100/1 in field_bench.cpp):
//
//  1. The spectrum of the multigrid-preconditioned operator M^-1 A, as Ritz values from the
//     coefficients of a textbook PCG run (Lanczos tridiagonal). A few outliers would make a
//     Krylov-recycling or deflated warm solve converge much faster than a cold one; a continuous
//     spectrum means every solve gains the same factor per iteration, warm or cold.
//  2. The residual that the best conceivable local repair leaves, relative to |b|. The exact
//     correction e = x_new - x_old (solved to 1e-11) is applied inside a box around the edit and
//     (a) nothing outside it, or (b) e itself restricted to a 2x or 4x coarser grid and
//     interpolated trilinearly outside the box: an upper bound on what a local solve plus a
//     coarse far-field solve (composite-grid / FAC) could leave, since those only approximate e.
//
// From these, the global CG iterations a warm solve still needs per component,
// ceil(log(start / tol) / log(1 / rate)), against ceil(log(1 / tol) / log(1 / rate)) cold.
// Run: build/tests/bench/field/coif_bench_field_floor (about 10 s on 2 cores).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "field/bench_scene.h"
#include "field/local_correction.h"
#include "field/multigrid.h"
#include "field/opennl_solve.h"
#include "field/problem.h"

namespace {

using namespace coif::field::detail;
using Vec = std::vector<double>;

double dot(const Vec& a, const Vec& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

void apply_operator(const Problem& p, const Vec& x, Vec& y) {
  const Vec zero(x.size(), 0.0);
  residual(p, zero.data(), x.data(), y.data());   // y = 0 - A x
  for (double& v : y) v = -v;
}

// Eigenvalues of the symmetric tridiagonal matrix (diagonal d, off-diagonal e), by Sturm bisection.
Vec tridiagonal_eigenvalues(const Vec& d, const Vec& e) {
  const int n = int(d.size());
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < n; ++i) {
    const double r = (i > 0 ? std::abs(e[i - 1]) : 0.0) + (i + 1 < n ? std::abs(e[i]) : 0.0);
    lo = std::min(lo, d[i] - r);
    hi = std::max(hi, d[i] + r);
  }
  auto below = [&](double x) {   // eigenvalues below x
    int count = 0;
    double q = 1;
    for (int i = 0; i < n; ++i) {
      q = d[i] - x - (i > 0 ? e[i - 1] * e[i - 1] / q : 0.0);
      if (q == 0) q = 1e-300;
      count += q < 0;
    }
    return count;
  };
  Vec out;
  for (int k = 0; k < n; ++k) {
    double a = lo, b = hi;
    for (int it = 0; it < 200; ++it) (below(0.5 * (a + b)) > k ? b : a) = 0.5 * (a + b);
    out.push_back(0.5 * (a + b));
  }
  return out;
}

// Textbook PCG from x = 0 for `iterations` steps; returns the Ritz values of M^-1 A and the
// relative residual after each step.
Vec ritz_values(const Problem& p, const Multigrid& mg, const Vec& b, int iterations, Vec& history) {
  Vec x(b.size(), 0.0), r = b, z(b.size(), 0.0), q(b.size());
  mg.apply(r.data(), z.data());
  Vec d = z;
  double rz = dot(r, z);
  const double bn = norm(b);
  Vec alpha, beta;
  for (int k = 0; k < iterations; ++k) {
    apply_operator(p, d, q);
    const double a = rz / dot(d, q);
    for (size_t i = 0; i < b.size(); ++i) {
      x[i] += a * d[i];
      r[i] -= a * q[i];
    }
    std::fill(z.begin(), z.end(), 0.0);
    mg.apply(r.data(), z.data());
    const double rz_next = dot(r, z), bt = rz_next / rz;
    rz = rz_next;
    for (size_t i = 0; i < b.size(); ++i) d[i] = z[i] + bt * d[i];
    alpha.push_back(a);
    beta.push_back(bt);
    history.push_back(norm(r) / bn);
  }
  const int n = int(alpha.size());
  Vec diag(static_cast<size_t>(n)), off(static_cast<size_t>(std::max(n - 1, 0)));
  for (int k = 0; k < n; ++k) diag[k] = 1 / alpha[k] + (k > 0 ? beta[k - 1] / alpha[k - 1] : 0.0);
  for (int k = 0; k + 1 < n; ++k) off[k] = std::sqrt(beta[k]) / alpha[k];
  return tridiagonal_eigenvalues(diag, off);
}

// e restricted to a grid `factor` times coarser (mean over unknown cells) and interpolated back
// trilinearly between coarse cell centres (over coarse cells holding unknowns).
Vec coarse_far_field(const Problem& p, const Vec& e, int factor) {
  const Padded& P = p.grid;
  const glm::ivec3 dims = P.dims, cd = (dims + factor - 1) / factor;
  auto cell = [&](int i, int j, int k) { return (size_t(k) * cd.y + j) * cd.x + i; };
  Vec sum(size_t(cd.x) * cd.y * cd.z, 0.0), weight(sum.size(), 0.0), out(e.size(), 0.0);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i)
        if (p.diag[P.at(i, j, k)]) {
          sum[cell(i / factor, j / factor, k / factor)] += e[P.at(i, j, k)];
          weight[cell(i / factor, j / factor, k / factor)] += 1;
        }
  for (size_t c = 0; c < sum.size(); ++c)
    if (weight[c] > 0) sum[c] /= weight[c];
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) {
        const std::int64_t pi = P.at(i, j, k);
        if (!p.diag[pi]) continue;
        const double u[3] = {(i + 0.5) / factor - 0.5, (j + 0.5) / factor - 0.5,
                             (k + 0.5) / factor - 0.5};
        int base[3];
        double t[3];
        for (int a = 0; a < 3; ++a) {
          base[a] = int(std::floor(u[a]));
          t[a] = u[a] - base[a];
        }
        double s = 0, w = 0;
        for (int c = 0; c < 8; ++c) {
          const int ci = base[0] + (c & 1), cj = base[1] + (c >> 1 & 1), ck = base[2] + (c >> 2);
          if (ci < 0 || cj < 0 || ck < 0 || ci >= cd.x || cj >= cd.y || ck >= cd.z) continue;
          if (weight[cell(ci, cj, ck)] == 0) continue;
          const double wc = ((c & 1) ? t[0] : 1 - t[0]) * ((c >> 1 & 1) ? t[1] : 1 - t[1]) *
                            ((c >> 2) ? t[2] : 1 - t[2]);
          s += wc * sum[cell(ci, cj, ck)];
          w += wc;
        }
        out[pi] = w > 0 ? s / w : 0.0;
      }
  return out;
}

int iterations_for(double start, double tolerance, double rate) {
  return start <= tolerance ? 0 : int(std::ceil(std::log(start / tolerance) / std::log(1 / rate)));
}

}  // namespace

int main() {
  constexpr int kN = 100;
  constexpr double kTolerance = 1e-6;
  const coif::volume::Volume before = coif::test::bench_volume(kN);
  const coif::volume::Volume after = coif::test::bench_volume(kN, {0.0, 0.0, 0.5, 10.0});
  // Not const: solve_multigrid_cg borrows the right-hand side's storage for the solve.
  Problem p0 = build_problem(before), p1 = build_problem(after);
  const MultigridOptions options;
  const Multigrid mg0(p0, options), mg1(p1, options);
  const Padded& P = p1.grid;

  // 1. Spectrum (x component; the operator is the same for all three).
  Vec history;
  const Vec ritz = ritz_values(p0, mg0, p0.rhs[0], 24, history);
  const double lmin = ritz.front(), lmax = ritz.back(), kappa = lmax / lmin;
  const double bound = (std::sqrt(kappa) - 1) / (std::sqrt(kappa) + 1);
  int cold_its = 0;
  while (cold_its < int(history.size()) && history[size_t(cold_its)] > kTolerance) ++cold_its;
  const double rate = std::pow(history[size_t(cold_its - 1)], 1.0 / cold_its);
  std::printf("multigrid-preconditioned operator, %d Ritz values from 24 PCG steps:\n ", int(ritz.size()));
  for (double v : ritz) std::printf(" %.3f", v);
  std::printf("\n  condition %.2f, CG bound %.3f per iteration; measured %.3f per iteration over "
              "the %d iterations to 1e-6 cold\n", kappa, bound, rate, cold_its);

  // 2. Residual floors after the best local repair, per component. The previous solution and the
  // new one, solved to 1e-11; the warm start is the one FieldSolver makes (freed cells start from
  // their old Dirichlet value, cells that stopped being unknowns are 0).
  const coif::volume::Grid& g = before.grid;
  Vec x_old[3], e[3];
  for (int comp = 0; comp < 3; ++comp) {
    x_old[comp].assign(size_t(P.count), 0.0);
    solve_multigrid_cg(p0, mg0, p0.rhs[comp], x_old[comp], 1e-11, 200, {});
    for (int k = 0; k < g.dims.z; ++k)
      for (int j = 0; j < g.dims.y; ++j)
        for (int i = 0; i < g.dims.x; ++i) {
          const std::int64_t idx = g.index(i, j, k), pi = P.at(i, j, k);
          if (before.constrained(idx)) x_old[comp][size_t(pi)] = before.direction[size_t(idx)][comp];
          if (!p1.diag[pi]) x_old[comp][size_t(pi)] = 0;
        }
    Vec x_new = x_old[comp];
    solve_multigrid_cg(p1, mg1, p1.rhs[comp], x_new, 1e-11, 200, {});
    e[comp].resize(x_new.size());
    for (size_t i = 0; i < x_new.size(); ++i) e[comp][i] = x_new[i] - x_old[comp][i];
  }
  Vec r(size_t(P.count));
  auto relative_residual = [&](int comp, const Vec& x) {
    residual(p1, p1.rhs[comp].data(), x.data(), r.data());
    return norm(r) / norm(p1.rhs[comp]);
  };
  double start[3];
  for (int comp = 0; comp < 3; ++comp) start[comp] = relative_residual(comp, x_old[comp]);
  // The changed cells' box, as correct_locally finds it (kind or Dirichlet data changed by more
  // than 1e-3 of the largest change).
  glm::ivec3 lo(1 << 30), hi(-1);
  {
    double top = 0;
    for (std::int64_t c = 0; c < P.count; ++c)
      for (int comp = 0; comp < 3; ++comp) top = std::max(top, std::abs(p1.rhs[comp][c] - p0.rhs[comp][c]));
    for (int k = 0; k < g.dims.z; ++k)
      for (int j = 0; j < g.dims.y; ++j)
        for (int i = 0; i < g.dims.x; ++i) {
          const std::int64_t c = P.at(i, j, k);
          double change = p1.diag[c] != p0.diag[c] ? 1e300 : 0.0;
          for (int comp = 0; comp < 3; ++comp)
            change = std::max(change, std::abs(p1.rhs[comp][c] - p0.rhs[comp][c]));
          if (change <= 1e-3 * top) continue;
          lo = glm::min(lo, glm::ivec3(i, j, k));
          hi = glm::max(hi, glm::ivec3(i, j, k));
        }
  }
  std::printf("\nrelative residual |b - A x| / |b| after repairing the one-stroke edit in a box "
              "around the changed cells, margin m cells (warm start: x %.2e, y %.2e, z %.2e):\n"
              "  box solve: FieldSolver's repair (src/field/local_correction.cpp);\n"
              "  exact + 2h / 4h: the exact correction inside the box and, outside it, the exact "
              "correction restricted to a 2x / 4x coarser grid and interpolated back\n",
              start[0], start[1], start[2]);
  std::printf("  %-4s %-10s %-5s %-12s %-12s %-12s\n", "m", "box cells", "comp", "box solve",
              "exact + 2h", "exact + 4h");
  double floor16[3] = {0, 0, 0};
  double box16_equivalent = 0;   // the margin-16 box solve, in iterations over the whole grid
  const Vec far2[3] = {coarse_far_field(p1, e[0], 2), coarse_far_field(p1, e[1], 2),
                       coarse_far_field(p1, e[2], 2)};
  const Vec far4[3] = {coarse_far_field(p1, e[0], 4), coarse_far_field(p1, e[1], 4),
                       coarse_far_field(p1, e[2], 4)};
  for (int m : {8, 16, 32}) {
    std::vector<double> repaired[3] = {x_old[0], x_old[1], x_old[2]};
    const LocalCorrection lc = correct_locally(p1, p0, repaired, options, m, 1.0, 1e-3, {});
    if (m == 16)
      box16_equivalent = double(lc.iterations) * double(lc.box_cells) /
                         (double(P.dims.x) * P.dims.y * P.dims.z);
    const glm::ivec3 b0 = glm::max(lo - m, glm::ivec3(0)), b1 = glm::min(hi + m, P.dims - 1);
    for (int comp = 0; comp < 3; ++comp) {
      double ideal[2];
      for (int v = 0; v < 2; ++v) {
        const Vec& far = v == 0 ? far2[comp] : far4[comp];
        Vec x = x_old[comp];
        for (int k = 0; k < g.dims.z; ++k)
          for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) {
              const std::int64_t pi = P.at(i, j, k);
              const bool in = glm::all(glm::greaterThanEqual(glm::ivec3(i, j, k), b0)) &&
                              glm::all(glm::lessThanEqual(glm::ivec3(i, j, k), b1));
              x[size_t(pi)] += in ? e[comp][size_t(pi)] : far[size_t(pi)];
            }
        ideal[v] = relative_residual(comp, x);
      }
      const double box = relative_residual(comp, repaired[comp]);
      if (m == 16) floor16[comp] = std::min({box, ideal[0], ideal[1]});
      std::printf("  %-4d %-10ld %-5c %-12.2e %-12.2e %-12.2e\n", m, long(lc.box_cells),
                  "xyz"[comp], box, ideal[0], ideal[1]);
    }
  }

  // 3. What that leaves for the global CG at the measured rate.
  const int cold_total = 3 * iterations_for(1.0, kTolerance, rate);
  int warm_total = 0;
  for (double s : floor16) warm_total += iterations_for(s, kTolerance, rate);
  std::printf("\nglobal CG iterations at %.3f per iteration: cold %d; warm from the best margin-16 "
              "residuals above at least %d = %.0f%% of cold; with the box solve that repairs the "
              "edit (%.1f whole-grid iterations' worth) %.0f%%, before the system's rebuild and "
              "the normalisation, which cold and warm solves both pay\n",
              rate, cold_total, warm_total, 100.0 * warm_total / cold_total, box16_equivalent,
              100.0 * (warm_total + box16_equivalent) / cold_total);
  return 0;
}
