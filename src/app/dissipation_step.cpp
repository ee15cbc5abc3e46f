#include "app/dissipation_step.hpp"

#include <KokkosBlas1_axpby.hpp>
#include <KokkosBlas1_dot.hpp>
#include <KokkosBlas1_scal.hpp>
#include <KokkosBlas1_update.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

double dot(const DeviceView<const double*>& a, const DeviceView<const double*>& b, MPI_Comm comm) {
  return plain_sum_over_ranks(KokkosBlas::dot(a, b), comm);
}

// g^ . y at the prescribed dofs, y = K x: with coarse elements tied to masters the
// prescribed masters' forces are the tied model's (T^T y, LinearSystem::gather_tied_forces).
double prescribed_work(const SofteningModel& m, const LoadPattern& unit, const DeviceView<const double*>& y,
                       const DeviceView<double*>& scratch, MPI_Comm comm) {
  Kokkos::deep_copy(scratch, y);
  m.system.gather_tied_forces(scratch);
  return dot(unit.value, scratch, comm);
}

// A state's load factor and its two conjugates (the header).
struct LoadConjugates {
  double lambda = 0, q_force = 0, q_reaction = 0;
};
// The energy dissipated from state a to state b (the header).
double dissipation_between(const LoadConjugates& a, const LoadConjugates& b) {
  return 0.5 * (a.lambda * b.q_force - b.lambda * a.q_force + b.lambda * a.q_reaction - a.lambda * b.q_reaction);
}

// What an iterate is judged by: the free residual, the conjugates, D - tau.
struct Iterate {
  double residual = 0;
  LoadConjugates at;
  double excess = 0;  // D - tau
  double merit(double tau) const { return std::max(residual, std::fabs(excess) / tau); }
};

// The step's problem and its scratch: the start, tau, and the iterate's judgement.
struct Step {
  const SofteningModel& m;
  const SolverSpec& solver;
  const LoadPattern& unit;
  LoadConjugates start;
  double tau, tolerance;
  PreconditionerReuse& reuse;
  MPI_Comm comm;
  DissipationStepReport& out;
  double value_loads;  // g^ . f^ (0 unless a load sits on a prescribed dof)
  DeviceView<double*> loads, value, scratch;

  Step(const SofteningModel& m_, const SolverSpec& solver_, const LoadPattern& unit_, double tau_, double tolerance_,
       PreconditionerReuse& reuse_, MPI_Comm comm_, DissipationStepReport& out_, size_t n)
      : m(m_), solver(solver_), unit(unit_), tau(tau_), tolerance(tolerance_), reuse(reuse_), comm(comm_), out(out_),
        value_loads(dot(unit_.value, unit_.loads, comm_)), loads("fempd::dissipation::loads", n),
        value("fempd::dissipation::value", n), scratch("fempd::dissipation::scratch", n) {}

  // The conjugates of the state x at lambda, kx = K x with the rows' factors.
  LoadConjugates conjugates(const DeviceView<const double*>& x, double lambda, const DeviceView<const double*>& kx) {
    return {lambda, dot(unit.loads, x, comm), prescribed_work(m, unit, kx, scratch, comm) - lambda * value_loads};
  }
  // The conjugates of x with the rows' factors (kx: scratch for K x).
  LoadConjugates conjugates_at(const DeviceView<const double*>& x, double lambda, const DeviceView<double*>& kx) {
    m.system.apply(x, kx);
    return conjugates(x, lambda, kx);
  }
  // The iterate (x, lambda) with the secant of x's damage (left in the rows; kx = K_s x).
  Iterate judge(const DeviceView<const double*>& x, double lambda, const DeviceView<double*>& kx) {
    KokkosBlas::scal(loads, lambda, unit.loads);
    Iterate it;
    it.residual = softening_residual(m, x, kx, unit.fixed, loads, comm);
    it.at = conjugates(x, lambda, kx);
    it.excess = dissipation_between(start, it.at) - tau;
    return it;
  }
  // v: the response to a unit load factor with the rows' factors, K v = f^ at the free
  // dofs, v = g^ at the prescribed ones (warm-started from v's values).
  SolveReport unit_response(const DeviceView<double*>& v, bool warm, const DeviceView<double*>& fallback) {
    Kokkos::deep_copy(fallback, v);
    const SolveReport r = solve_reusing(m.system, solver, unit.fixed, unit.value, unit.loads, v, fallback, warm,
                                        reuse, out.step.iterations, out.step.setups);
    out.step.last_solve = r;
    return r;
  }
  // f^ . v - g^ . K v, with the rows' factors (kv: scratch for K v).
  double work_difference(const DeviceView<const double*>& v, const DeviceView<double*>& kv) {
    m.system.apply(v, kv);
    return dot(unit.loads, v, comm) - prescribed_work(m, unit, kv, scratch, comm);
  }
};

// Under dissipation control a step ends this far (relative) past the loading surface
// of the first bond it reaches when it starts inside every bond's (to_loading_surface).
constexpr double kSurfaceOvershoot = 1e-9;

// A state inside every bond's loading surface (a held step's can be: its rounds at a
// fixed load commit damage the state does not stretch to) dissipates nothing along any tangent, so no
// linearised D - tau fixes lambda. Such a state is elastic until a bond reaches its
// surface: it moves along the secant response v to a unit load factor, u + t v, to
// just past the first bond's surface, dissipating nothing (the secant is the state's).
// False (with the report's why) if no bond ever reaches one. Collective.
bool to_loading_surface(Step& s, const DeviceView<double*>& u, double& lambda, Iterate& now,
                        const DeviceView<double*>& y) {
  const SofteningModel& m = s.m;
  m.stretch.u_col = m.system.to_columns(u);
  if (sum_over_ranks(pd::loading_reach(m.stretch, {}, m.law, m.history, 0.0).loading, s.comm) > 0) return true;
  const size_t n = u.extent(0);
  DeviceView<double*> v("fempd::dissipation::v", n), v_last("fempd::dissipation::v_last", n);
  const SolveReport report = s.unit_response(v, false, v_last);
  if (!report.converged) {
    s.out.step.why = "the solve for the elastic response failed (" + report.solver_status + ")";
    return false;
  }
  const double t =
      min_over_ranks(pd::loading_reach(m.stretch, m.system.to_columns(v), m.law, m.history, kSurfaceOvershoot).reach,
                     s.comm);
  if (!(t < std::numeric_limits<double>::infinity())) {
    s.out.step.why = "no bond reaches its loading surface as the load grows, so no step dissipates anything";
    s.out.no_dissipation = true;
    return false;
  }
  KokkosBlas::axpy(t, v, u);
  lambda += t;
  now = s.judge(u, lambda, y);
  return true;
}

// Newton on (u, lambda) from the start (the header), until the merit is within the
// tolerance (true) or it stalls (false; u, lambda: the best iterate). Each iteration
// solves with the loading tangent twice: the correction at fixed lambda and the
// response to a unit lambda; the linearised D - tau gives lambda's correction.
bool newton(Step& s, const DeviceView<double*>& u, double& lambda, int max_iterations, Iterate& now) {
  // Half solve_softening_step's (src/app/softening_step.cpp): a step that stalls is
  // retried with half the dissipation, which on the centre-cracked plate (dx = 0.1,
  // k = 3) costs less than four more iterations of a cycle (178 s against 232 s with
  // 8; docs/fracture.md, "Dissipation control").
  constexpr int kStall = 4;
  const SofteningModel& m = s.m;
  const size_t n = u.extent(0);
  DeviceView<double*> y("fempd::dissipation::Ks_u", n), z("fempd::dissipation::Kt_u", n),
      b("fempd::dissipation::rhs", n), du("fempd::dissipation::du", n), v("fempd::dissipation::du_lambda", n),
      v_last("fempd::dissipation::du_lambda_last", n), w("fempd::dissipation::Kt_du", n),
      u_try("fempd::dissipation::u_try", n), y_try("fempd::dissipation::y_try", n),
      u_best("fempd::dissipation::u_best", n);
  SofteningStepReport& step = s.out.step;
  now = s.judge(u, lambda, y);
  if (!to_loading_surface(s, u, lambda, now, y)) return false;
  double best = now.merit(s.tau), lambda_best = lambda;
  Iterate at_best = now;
  Kokkos::deep_copy(u_best, u);
  const auto give_up = [&](const std::string& why) {
    step.why = why;
    Kokkos::deep_copy(u, u_best);
    lambda = lambda_best;
    now = at_best;
    return false;
  };
  for (int it = 0, halved_at = 0;; ++it) {
    const double merit = now.merit(s.tau);
    if (merit < best) {
      if (merit < 0.5 * best) halved_at = it;
      best = merit, lambda_best = lambda, at_best = now;
      Kokkos::deep_copy(u_best, u);
    }
    if (it >= max_iterations || it - halved_at >= kStall) {
      char why[240];
      std::snprintf(why, sizeof why,
                    "Newton under dissipation control stalled at a residual of %.3g and a dissipation error of %.3g "
                    "(fracture.softening.tolerance = %.3g)",
                    at_best.residual, at_best.excess / s.tau, s.tolerance);
      return give_up(why);
    }
    // Bonds at their largest stretch go on softening (a just-committed state would
    // otherwise be all secant, and no step along it dissipates anything).
    refill_softening_factors(m, u, pd::SofteningFactor::LoadingTangent, s.comm);
    // The correction at fixed lambda: K_t du = loads - K_s u at the free dofs, du = 0
    // at the prescribed ones (u already holds lambda g^ there).
    KokkosBlas::scal(s.loads, lambda, s.unit.loads);
    KokkosBlas::scal(s.value, lambda, s.unit.value);
    m.system.apply(u, z);
    KokkosBlas::update(1.0, s.loads, 1.0, z, 0.0, b);
    KokkosBlas::axpy(-1.0, y, b);  // b = loads + K_t u - K_s u: its solution is u + du
    Kokkos::deep_copy(du, u);
    SolveReport report = solve_reusing(m.system, s.solver, s.unit.fixed, s.value, b, du, u, true, s.reuse,
                                       step.iterations, step.setups);
    step.last_solve = report;
    ++step.newton_iterations;
    if (report.converged) {
      KokkosBlas::axpy(-1.0, u, du);
      report = s.unit_response(v, it > 0, v_last);
    }
    if (!report.converged) return give_up("a tangent solve failed (" + report.solver_status + ")");
    // D - tau, linearised along (du + dl v, dl): a + c dl = 0.
    const double a = now.excess + 0.5 * s.start.lambda * s.work_difference(du, w);
    const double c = 0.5 * (s.start.lambda * (s.work_difference(v, w) + s.value_loads) - s.start.q_force +
                            s.start.q_reaction);
    const double dl = -a / c;
    if (!std::isfinite(dl))
      return give_up("no bond softens along the tangent, so no load factor changes the step's dissipation "
                     "(dissipation control needs a softening zone)");
    KokkosBlas::axpy(dl, v, du);
    // Backtracking along (du, dl) on the merit, as solve_softening_step's line search:
    // halve while that does not lower it (at most four times), else the full step.
    Iterate trial;
    double alpha = 1.0;
    for (; alpha >= 1.0 / 16.0; alpha *= 0.5) {
      KokkosBlas::update(1.0, u, alpha, du, 0.0, u_try);
      trial = s.judge(u_try, lambda + alpha * dl, y_try);
      if (trial.merit(s.tau) < merit) break;
    }
    if (!(trial.merit(s.tau) < merit)) {
      alpha = 1.0;
      KokkosBlas::update(1.0, u, 1.0, du, 0.0, u_try);
      trial = s.judge(u_try, lambda + dl, y_try);
    }
    Kokkos::deep_copy(u, u_try);
    Kokkos::deep_copy(y, y_try);
    lambda += alpha * dl;
    now = trial;
    if (now.merit(s.tau) <= s.tolerance) return true;
  }
}

}  // namespace

DissipationStepReport solve_dissipation_step(const SofteningModel& m, const SolverSpec& solver,
                                             const LoadPattern& unit, const DeviceView<double*>& u, double lambda_0,
                                             double dissipation, int max_iterations, double tolerance,
                                             bool relax_on_stall, PreconditionerReuse& reuse, MPI_Comm comm) {
  DissipationStepReport out;
  Step s(m, solver, unit, dissipation, tolerance, reuse, comm, out, u.extent(0));
  DeviceView<double*> ku("fempd::dissipation::K_u", u.extent(0));
  s.start = s.conjugates_at(u, lambda_0, ku);  // the converged state: the rows hold its secant
  double lambda = lambda_0;
  Iterate now;
  DeviceView<double*> u_start("fempd::dissipation::u_start", relax_on_stall ? u.extent(0) : 0);
  if (relax_on_stall) Kokkos::deep_copy(u_start, u);
  bool converged = newton(s, u, lambda, max_iterations, now);
  if (!converged && relax_on_stall && !out.no_dissipation) {
    // Newton cycles between branch sets at the smallest dissipation: the step is then
    // the load-controlled one to Newton's best load factor (solve_softening_step, its
    // rounds at a fixed load included: src/app/softening_step.hpp), from the start.
    // It dissipates what it dissipates (near tau when Newton came near), and it needs
    // no nearby equilibrium beyond what load control needs.
    const std::string why = out.step.why;
    Kokkos::deep_copy(u, u_start);
    restore_softening_state(m, u, comm);
    const DeviceView<double*> loads("fempd::dissipation::fixed_loads", u.extent(0)),
        value("fempd::dissipation::fixed_value", u.extent(0));
    KokkosBlas::scal(loads, lambda, unit.loads);
    KokkosBlas::scal(value, lambda, unit.value);
    const SofteningStepReport fixed_load = solve_softening_step(m, solver, unit.fixed, value, loads, u, max_iterations,
                                                                tolerance, true, reuse, comm);
    // The held step's report, with the stalled Newton solve's work counted in.
    const SofteningStepReport stalled = out.step;
    out.step = fixed_load;
    out.step.newton_iterations += stalled.newton_iterations;
    out.step.iterations += stalled.iterations;
    out.step.setups += stalled.setups;
    out.step.relaxed = true;
    out.step.why = fixed_load.converged ? std::string()
                                        : why + "; then at the fixed load factor " + std::to_string(lambda) + ": " +
                                              fixed_load.why;
    out.load_factor = lambda;
    if (fixed_load.converged) {
      out.held_load = true;
      out.dissipated = dissipation_between(s.start, s.conjugates_at(u, lambda, ku));
    }
    return out;
  }
  out.step.residual = now.residual;
  out.load_factor = lambda;
  out.dissipated = now.excess + dissipation;
  if (converged) commit_softening(m, u, comm, out.step);
  return out;
}

}  // namespace fempd
