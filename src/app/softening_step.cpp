#include "app/softening_step.hpp"

#include <KokkosBlas1_axpby.hpp>
#include <KokkosBlas1_update.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

pd::SofteningCounts refill_softening_factors(const SofteningModel& m, const DeviceView<const double*>& x,
                                pd::SofteningFactor what, MPI_Comm comm) {
  m.stretch.u_col = m.system.to_columns(x);
  const pd::SofteningCounts counts = pd::set_softening_factors(m.stretch, m.law, m.history, what);
  refill_after_breaking(m.model, m.families, m.rows, comm);
  return counts;
}

double softening_residual(const SofteningModel& m, const DeviceView<const double*>& x, const DeviceView<double*>& y,
                       const DeviceView<const std::uint8_t*>& fixed, const DeviceView<const double*>& loads,
                       MPI_Comm comm) {
  refill_softening_factors(m, x, pd::SofteningFactor::Secant, comm);
  m.system.apply(x, y);
  double rr = 0, yy = 0, ll = 0;
  Kokkos::parallel_reduce(
      "fempd::softening::residual", RangePolicy(0, x.extent(0)),
      KOKKOS_LAMBDA(const GO d, double& r2, double& y2, double& l2) {
        const double r = fixed(d) ? 0.0 : loads(d) - y(d);
        r2 += r * r;
        y2 += y(d) * y(d);
        l2 += loads(d) * loads(d);
      },
      rr, yy, ll);
  rr = plain_sum_over_ranks(rr, comm), yy = plain_sum_over_ranks(yy, comm), ll = plain_sum_over_ranks(ll, comm);
  const double ref = std::sqrt(std::max(yy, ll));
  return ref > 0 ? std::sqrt(rr) / ref : 0.0;
}

namespace {

// Newton iterations from u at the committed damage (the header), until the residual
// is within tolerance (true; the damage is not committed) or they stall: no halving
// of the best residual in kStall iterations, max_iterations reached, or a tangent
// solve failed (false; u is then the last iterate). Newton on a piecewise-linear law
// is an active-set method: it ends exactly once every bond's branch (elastic,
// softening, unloading) is right, and it can cycle between branch sets (seen on the
// tapered strip: a 3-cycle of residuals).
bool newton(const SofteningModel& m, const SolverSpec& solver, const DeviceView<const std::uint8_t*>& fixed,
            const DeviceView<const double*>& value, const DeviceView<const double*>& loads,
            const DeviceView<double*>& u, int max_iterations, double tolerance, PreconditionerReuse& reuse,
            MPI_Comm comm, SofteningStepReport& out) {
  constexpr int kStall = 8;
  const size_t n = u.extent(0);
  DeviceView<double*> y("fempd::softening::Ks_u", n), z("fempd::softening::Kt_u", n),
      b("fempd::softening::rhs", n), du("fempd::softening::du", n), u_try("fempd::softening::u_try", n),
      y_try("fempd::softening::y_try", n);
  // At the predictor the prescribed dofs may not hold their values yet (the first
  // step starts from 0), so at least one Newton solve is taken.
  double residual = softening_residual(m, u, y, fixed, loads, comm);
  double best_residual = residual;
  for (int it = 0, best_at = 0;; ++it) {
    if (residual < 0.5 * best_residual) best_residual = residual, best_at = it;
    if (it >= max_iterations || it - best_at >= kStall) {
      char why[200];
      std::snprintf(why, sizeof why, "Newton stalled at a residual of %.3g (fracture.softening.tolerance = %.3g)",
                    residual, tolerance);
      out.why = why;
      out.residual = residual;
      return false;
    }
    refill_softening_factors(m, u, pd::SofteningFactor::Tangent, comm);
    m.system.apply(u, z);
    KokkosBlas::update(1.0, loads, 1.0, z, 0.0, b);
    KokkosBlas::axpy(-1.0, y, b);  // b = loads + K_t u - K_s u
    Kokkos::deep_copy(du, u);
    const SolveReport report =
        solve_reusing(m.system, solver, fixed, value, b, du, u, true, reuse, out.iterations, out.setups);
    out.last_solve = report;
    ++out.newton_iterations;
    if (!report.converged) {
      // K_t is indefinite where bonds soften: a tangent solve that fails is a stalled
      // Newton solve (the rounds' secant solves decide whether the body came apart).
      out.why = "a tangent solve failed (" + report.solver_status + ")";
      out.residual = residual;
      return false;
    }
    // Backtracking along du = u_new - u: halve the step while that does not lower the
    // residual (at most four times); the full step when nothing lowers it.
    KokkosBlas::axpy(-1.0, u, du);
    double best = std::numeric_limits<double>::infinity();
    for (double alpha = 1.0; alpha >= 1.0 / 16.0; alpha *= 0.5) {
      KokkosBlas::update(1.0, u, alpha, du, 0.0, u_try);
      const double r = softening_residual(m, u_try, y_try, fixed, loads, comm);
      best = std::min(best, r);
      if (r < residual) break;
    }
    if (!(best < residual)) {
      KokkosBlas::update(1.0, u, 1.0, du, 0.0, u_try);
      best = softening_residual(m, u_try, y_try, fixed, loads, comm);
    }
    Kokkos::deep_copy(u, u_try);
    Kokkos::deep_copy(y, y_try);
    residual = best;
    if (residual <= tolerance) {
      out.residual = residual;
      return true;
    }
  }
}

}  // namespace

void commit_softening(const SofteningModel& m, const DeviceView<const double*>& u, MPI_Comm comm, SofteningStepReport& out) {
  const pd::SofteningCounts committed = refill_softening_factors(m, u, pd::SofteningFactor::Commit, comm);
  out.broken += sum_over_ranks(committed.broken, comm);
  out.softening = sum_over_ranks(committed.softening, comm);
  out.converged = true;
}

namespace {

// Rounds at a fixed load, as the brittle bonds' are (src/app/load_stepping.cpp):
// solve with the damage committed so far, commit each bond's largest stretch, repeat.
// Damage only grows from round to round, so the rounds cannot cycle; each state
// solved is in equilibrium with the damage of the one before. They converge
// linearly, so after 10, 20, 40, ... rounds Newton is tried again from the current
// state (kept if it converges, dropped if it stalls). The step where Newton stalls at
// the smallest increment is one where no nearby equilibrium exists (the crack runs).
void relax(const SofteningModel& m, const SolverSpec& solver, const DeviceView<const std::uint8_t*>& fixed,
           const DeviceView<const double*>& value, const DeviceView<const double*>& loads,
           const DeviceView<double*>& u, int max_rounds, double tolerance, PreconditionerReuse& reuse, MPI_Comm comm,
           SofteningStepReport& out) {
  DeviceView<double*> y("fempd::softening::Ks_u", u.extent(0)), last("fempd::softening::last", u.extent(0));
  out.relaxed = true;
  // The damage committed so far; after each round's commit the factors are these
  // again (the secant of the new kappa), so only a Newton retry that fails resets them.
  refill_softening_factors(m, u, pd::SofteningFactor::History, comm);
  for (int round = 1, next_newton = 10;; ++round) {
    if (round > max_rounds) {
      out.why = std::to_string(max_rounds) + " rounds at a fixed load (fracture.max_rounds) did not reach " +
                "fracture.softening.tolerance";
      return;
    }
    Kokkos::deep_copy(last, u);
    const SolveReport report =
        solve_reusing(m.system, solver, fixed, value, loads, u, last, true, reuse, out.iterations, out.setups);
    out.last_solve = report;
    ++out.relaxation_rounds;
    if (!report.converged) {
      out.linear_failure = true;
      out.why = "the solve of round " + std::to_string(round) + " at a fixed load failed (" + report.solver_status +
                "): the body has come apart or lost its supports";
      return;
    }
    out.residual = softening_residual(m, u, y, fixed, loads, comm);
    // An iterative solve that had nothing to do (its start met the solver's tolerance)
    // leaves the rounds at a fixed point: the residual is then the linear solves' floor
    // (seen at 2.4e-8 on the L-panel with solver.tolerance 1e-8), which no round lowers.
    // (A direct solve reports no iterations; its floor is round-off.)
    const bool at_floor = solver.kind == SolverSpec::Kind::Iterative && round > 1 && report.iterations == 0;
    if (out.residual <= tolerance || at_floor) return commit_softening(m, u, comm, out);
    const pd::SofteningCounts committed = refill_softening_factors(m, u, pd::SofteningFactor::Commit, comm);
    out.broken += sum_over_ranks(committed.broken, comm);
    if (round == next_newton) {
      next_newton *= 2;
      Kokkos::deep_copy(last, u);
      if (newton(m, solver, fixed, value, loads, u, max_rounds, tolerance, reuse, comm, out))
        return commit_softening(m, u, comm, out);
      Kokkos::deep_copy(u, last);
      refill_softening_factors(m, u, pd::SofteningFactor::History, comm);
    }
  }
}

}  // namespace

void restore_softening_state(const SofteningModel& m, const DeviceView<const double*>& u, MPI_Comm comm) {
  refill_softening_factors(m, u, pd::SofteningFactor::Secant, comm);
}

SofteningStepReport solve_softening_step(const SofteningModel& m, const SolverSpec& solver,
                                         const DeviceView<const std::uint8_t*>& fixed,
                                         const DeviceView<const double*>& value,
                                         const DeviceView<const double*>& loads, const DeviceView<double*>& u,
                                         int max_iterations, double tolerance, bool relax_on_stall,
                                         PreconditionerReuse& reuse, MPI_Comm comm) {
  SofteningStepReport out;
  DeviceView<double*> u_in("fempd::softening::u_in", u.extent(0));
  Kokkos::deep_copy(u_in, u);
  if (newton(m, solver, fixed, value, loads, u, max_iterations, tolerance, reuse, comm, out)) {
    commit_softening(m, u, comm, out);
  } else if (relax_on_stall) {
    Kokkos::deep_copy(u, u_in);
    relax(m, solver, fixed, value, loads, u, max_iterations, tolerance, reuse, comm, out);
  }
  return out;
}

}  // namespace fempd
