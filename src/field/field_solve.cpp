#include "coif/field/field_solve.h"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "coif/core/parallel.h"
#include "fill.h"
#include "local_correction.h"
#include "multigrid.h"
#include "opennl_solve.h"
#include "problem.h"

namespace coif::field {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct CancelledSolve {};

Status validate(const FieldOptions& o) {
  if (!(o.tolerance > 0 && o.tolerance < 1))
    return bad_input(fmt::format("field solve: tolerance {} is outside (0, 1); use a relative "
                                 "residual such as 1e-6", o.tolerance));
  if (o.max_iterations < 1)
    return bad_input(fmt::format("field solve: max_iterations {} must be at least 1",
                                 o.max_iterations));
  if (o.smoothing < 1 || o.smoothing > 8)
    return bad_input(fmt::format("field solve: smoothing {} is outside [1, 8]; 1 or 2 sweeps "
                                 "work best", o.smoothing));
  if (!(o.coarse_scale > 0 && o.coarse_scale <= 1))
    return bad_input(fmt::format("field solve: coarse_scale {} is outside (0, 1]; use 0.5",
                                 o.coarse_scale));
  if (o.local_margin < 0 || o.local_margin > 64)
    return bad_input(fmt::format("field solve: local_margin {} is outside [0, 64]; use 0 (off) "
                                 "or about 16 cells", o.local_margin));
  if (o.cycle_gamma < 1 || o.cycle_gamma > 3)
    return bad_input(fmt::format("field solve: cycle_gamma {} is outside [1, 3]; use 1 (V-cycle) "
                                 "or 2 (W-cycle)", o.cycle_gamma));
  return {};
}

detail::MultigridOptions multigrid_options(const FieldOptions& o) {
  detail::MultigridOptions mo;
  mo.smoothing = o.smoothing;
  mo.coarse_scale = o.coarse_scale;
  mo.gamma = o.cycle_gamma;
  return mo;
}

constexpr std::int64_t kZeroBlock = 65536;
// A box over a quarter of the grid costs about as much as the global iterations it saves.
constexpr double kMaxLocalFraction = 0.5;
// The box solve stops at this relative residual of its own system: beyond it the leak across the
// box faces dominates what the global CG still has to remove.
constexpr double kLocalTolerance = 1e-3;


}  // namespace

struct FieldSolver::Impl {
  FieldOptions options;
  FieldStats stats;
  detail::Problem problem;                       // the last system (its diag keys the hierarchy)
  std::unique_ptr<detail::Multigrid> multigrid;
  std::vector<double> solution[3];               // last padded solution, for warm starts
  glm::ivec3 solution_dims{-1};
  detail::CgWorkspace workspace;                 // OpenNL's work vectors between solves
  detail::Problem spare;                         // the system before the last, for its vectors

  Result<OrientationField> solve(const volume::Volume& volume, const SoftTargets* soft,
                                 Progress& progress);
};

Result<OrientationField> FieldSolver::Impl::solve(const volume::Volume& volume,
                                                  const SoftTargets* soft, Progress& progress) {
  COIF_TRY(validate(options));
  const auto t0 = Clock::now();
  ProgressStage stage(progress, "field: solving the orientation field");
  FieldStats st;
  const std::int64_t n = volume.grid.count();
  std::int64_t constrained = 0;
  for (std::int64_t i = 0; i < n; ++i) constrained += volume.constrained(i) ? 1 : 0;
  if (soft != nullptr) {
    if (soft->direction.size() != soft->cells.size() || soft->weight.size() != soft->cells.size())
      return internal_error(fmt::format("field solve: soft targets with {} cells, {} directions "
                                        "and {} weights", soft->cells.size(),
                                        soft->direction.size(), soft->weight.size()));
    for (size_t q = 0; q < soft->size(); ++q)
      if (!std::isfinite(soft->weight[q]) || soft->weight[q] < 0 ||
          !std::isfinite(soft->direction[q].x) || !std::isfinite(soft->direction[q].y) ||
          !std::isfinite(soft->direction[q].z))
        return internal_error(fmt::format("field solve: soft target {} is not finite or has a "
                                          "negative weight", q));
  }
  if (constrained == 0)
    return bad_input("field solve: the volume has no constrained cell, so there is nothing to "
                     "interpolate; draw a guide surface or give the volume a head (scalp "
                     "constraints)");

  detail::Problem next = detail::build_problem(volume, std::move(spare), soft);
  spare = detail::Problem{};
  const bool same_cells = multigrid && next.grid.dims == problem.grid.dims &&
                          next.diag == problem.diag && next.screen == problem.screen;
  if (!same_cells) multigrid.reset();
  // The previous system is kept until the warm start has compared it with the new one. The
  // hierarchy refers to `problem` by address, which the move keeps.
  detail::Problem previous = std::move(problem);
  problem = std::move(next);
  next = detail::Problem{};
  const detail::Problem& p = problem;
  st.unknowns = p.unknowns;
  st.unreached = p.unreached;
  for (double w : p.screen) st.soft_cells += w > 0 ? 1 : 0;
  if (options.preconditioner == Preconditioner::Multigrid && !multigrid && p.unknowns > 0) {
    multigrid = std::make_unique<detail::Multigrid>(p, multigrid_options(options));
  }
  st.reused_setup = same_cells && multigrid != nullptr;
  st.levels = options.preconditioner == Preconditioner::Multigrid && multigrid
                  ? multigrid->levels() : 1;
  st.setup_seconds = seconds_since(t0);

  const auto t1 = Clock::now();
  const bool warm = options.warm_start && solution_dims == volume.grid.dims;
  st.warm = warm && p.unknowns > 0;
  std::uint64_t jacobi_bytes = 0;
  st.converged = true;
  auto hook = [&]() {
    if (progress.cancelled()) throw CancelledSolve{};
  };
  if (warm && p.unknowns > 0) {
    // Every vector of the solve is 0 at non-unknowns (see problem.h); the previous solution
    // had values at cells that are no longer unknowns.
    for (auto& x : solution)
      parallel_for(0, p.grid.count / kZeroBlock + 1, [&](std::int64_t blk) {
        const std::int64_t end = std::min(p.grid.count, (blk + 1) * kZeroBlock);
        for (std::int64_t i = blk * kZeroBlock; i < end; ++i)
          if (!p.diag[i]) x[i] = 0.0;
      });
    // The box system (local_correction.h) has no screened term: with soft targets the global
    // CG starts from the previous solution directly.
    if (options.local_margin > 0 && options.preconditioner == Preconditioner::Multigrid &&
        p.screen.empty()) {
      try {
        const detail::LocalCorrection lc = detail::correct_locally(
            p, previous, solution, multigrid_options(options), options.local_margin,
            kMaxLocalFraction, kLocalTolerance, hook);
        st.local_cells = lc.applied ? lc.box_cells : 0;
        st.local_iterations = lc.iterations;
      } catch (const CancelledSolve&) {
        solution_dims = glm::ivec3(-1);
        return cancelled("field solve cancelled by the user");
      }
    }
  }
  // Kept for the next solve's system (same grid: its vectors are reused, not page-faulted in).
  spare = std::move(previous);
  previous = detail::Problem{};
  // OpenNL's work vectors, shared by the components and kept for the next solve on this grid.
  for (const auto& v : workspace.spare)
    if (v.size() != size_t(p.grid.count)) {
      workspace.spare.clear();
      break;
    }
  // Start residuals (warm) and |b| of the three components in one pass. The stopping rule is
  // OpenNL's |r| <= tolerance |b| with the |b| of the system, warm or cold: a warm solve
  // stops at the same absolute residual as a cold one, not at tolerance times its own
  // (smaller) starting residual.
  double bnorm[3], rnorm[3];
  {
    const double* x0[3] = {nullptr, nullptr, nullptr};
    if (st.warm)
      for (int c = 0; c < 3; ++c) x0[c] = solution[c].data();
    detail::residual_norms(p, x0, rnorm, bnorm);
  }
  for (int c = 0; c < 3; ++c) {
    std::vector<double>& x = solution[c];
    if (!warm) x.assign(size_t(p.grid.count), 0.0);
    if (p.unknowns == 0 || bnorm[c] == 0) {
      // x = 0 solves it exactly; CG's relative test could never be met from another guess.
      std::fill(x.begin(), x.end(), 0.0);
      continue;
    }
    st.start_residual[c] = st.warm ? rnorm[c] / bnorm[c] : 1.0;
    detail::CgResult r;
    try {
      if (options.preconditioner == Preconditioner::Multigrid)
        r = detail::solve_multigrid_cg(p, *multigrid, problem.rhs[c], x, options.tolerance,
                                       options.max_iterations, hook, &workspace);
      else
        r = detail::solve_jacobi_cg(p, p.rhs[c], x, options.tolerance, options.max_iterations,
                                    hook, &jacobi_bytes);
    } catch (const CancelledSolve&) {
      solution_dims = glm::ivec3(-1);
      return cancelled("field solve cancelled by the user");
    }
    st.iterations[c] = r.iterations;
    st.converged = st.converged && r.converged;
    stage.update((c + 1) / 3.0);
  }
  // The true residual of the result (not OpenNL's recursive one), all components in one pass.
  {
    const double* xs[3] = {solution[0].data(), solution[1].data(), solution[2].data()};
    detail::residual_norms(p, xs, rnorm, bnorm);
    for (int c = 0; c < 3; ++c) {
      st.residual[c] = bnorm[c] > 0 ? rnorm[c] / bnorm[c] : 0.0;
      // OpenNL stops on its recursive residual; accept a true residual a little above it.
      st.converged = st.converged && st.residual[c] <= 10 * options.tolerance;
    }
  }
  solution_dims = volume.grid.dims;
  st.solve_seconds = seconds_since(t1);

  // Accounted peak: the volume-sized system and solution, OpenNL's four work vectors, the
  // hierarchy (or Jacobi's sparse matrix).
  const std::uint64_t pc = std::uint64_t(p.grid.count);
  st.solver_bytes = pc * (1 + 3 * 8 + 3 * 8 + 4 * 8) +
                    (multigrid ? multigrid->memory_bytes() : 0) + jacobi_bytes;

  OrientationField field;
  field.grid = volume.grid;
  field.own.assign(size_t(n), 0);
  field.direction.assign(size_t(n), glm::vec3(0.0f));
  const volume::Grid& g = volume.grid;
  // Values are convex combinations of unit constraints: below 1e-4 the direction is noise, and
  // such cells are filled like holes.
  constexpr double kMinLength = 1e-4;
  parallel_for(0, g.dims.z, [&](std::int64_t kk) {
    const int k = int(kk);
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        const std::int64_t idx = g.index(i, j, k);
        glm::dvec3 value(0.0);
        if (volume.constrained(idx)) {
          value = glm::dvec3(volume.direction[idx]);
          // Kept for the next warm start: a cell this edit frees starts from its old
          // Dirichlet value instead of 0 (the solve zeroes non-unknowns before it starts).
          // Moving one stroke at 100^3 then starts at |r| = 0.039 |b| instead of 0.33 |b|.
          const std::int64_t pi = p.grid.at(i, j, k);
          for (int c = 0; c < 3; ++c) solution[c][size_t(pi)] = value[c];
        } else {
          const std::int64_t pi = p.grid.at(i, j, k);
          if (!p.diag[pi]) continue;
          value = {solution[0][pi], solution[1][pi], solution[2][pi]};
        }
        const double len = glm::length(value);
        if (!(len > kMinLength)) continue;
        field.direction[idx] = glm::vec3(value / len);
        field.own[idx] = 1;
      }
  });
  st.filled = detail::fill_from_nearest(field);
  st.total_seconds = seconds_since(t0);
  if (!st.converged)
    log::warning("field solve: stopped after {} iterations at relative residuals {:.2g}, {:.2g}, "
                 "{:.2g} (target {:.2g}); raise max_iterations or check the constraints",
                 options.max_iterations, st.residual[0], st.residual[1], st.residual[2],
                 options.tolerance);
  if (st.unreached > 0)
    log::info("field solve: {} free cells are sealed off from every constraint and take their "
              "neighbours' direction", st.unreached);
  stats = st;
  return field;
}

FieldSolver::FieldSolver(FieldOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}
FieldSolver::~FieldSolver() = default;
FieldSolver::FieldSolver(FieldSolver&&) noexcept = default;
FieldSolver& FieldSolver::operator=(FieldSolver&&) noexcept = default;

Result<OrientationField> FieldSolver::solve(const volume::Volume& volume, Progress& progress) {
  return impl_->solve(volume, nullptr, progress);
}
Result<OrientationField> FieldSolver::solve(const volume::Volume& volume, const SoftTargets* soft,
                                            Progress& progress) {
  return impl_->solve(volume, soft, progress);
}
std::vector<glm::dvec3> FieldSolver::unnormalised() const {
  const detail::Problem& p = impl_->problem;
  if (impl_->solution_dims != p.grid.dims || impl_->solution[0].empty()) return {};
  const glm::ivec3 d = p.grid.dims;
  std::vector<glm::dvec3> out(size_t(std::int64_t(d.x) * d.y * d.z), glm::dvec3(0.0));
  std::int64_t idx = 0;
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i, ++idx) {
        const std::int64_t pi = p.grid.at(i, j, k);
        if (p.diag[pi])
          out[idx] = {impl_->solution[0][pi], impl_->solution[1][pi], impl_->solution[2][pi]};
      }
  return out;
}

const FieldStats& FieldSolver::stats() const { return impl_->stats; }
const FieldOptions& FieldSolver::options() const { return impl_->options; }
void FieldSolver::set_options(const FieldOptions& options) {
  impl_->options = options;
  impl_->multigrid.reset();
}
void FieldSolver::clear() {
  impl_->multigrid.reset();
  impl_->problem = detail::Problem{};
  for (auto& s : impl_->solution) s = {};
  impl_->solution_dims = glm::ivec3(-1);
  impl_->workspace = {};
  impl_->spare = detail::Problem{};
}

Result<OrientationField> solve_field(const volume::Volume& volume, const FieldOptions& options,
                                     FieldStats* r_stats, Progress& progress) {
  return solve_field(volume, nullptr, options, r_stats, progress);
}

Result<OrientationField> solve_field(const volume::Volume& volume, const SoftTargets* soft,
                                     const FieldOptions& options, FieldStats* r_stats,
                                     Progress& progress) {
  FieldOptions o = options;
  o.warm_start = false;
  FieldSolver solver(o);
  auto result = solver.solve(volume, soft, progress);
  if (r_stats != nullptr) *r_stats = solver.stats();
  return result;
}

}  // namespace coif::field
