// Belos Krylov solve with an Ifpack2, MueLu or geometric multigrid preconditioner
// (right-preconditioned, so the residual Belos tests is the unpreconditioned one).
//
// The solve runs in chunks of whole restart cycles (about kChunkIterations
// iterations). Between chunks fempd prints its own progress line and checks the
// true residual: a chunk that does not lower it by kStagnation stops the solve
// (a preconditioner that no longer helps would otherwise iterate up to
// max_iterations: hours at 1e8), and so does one whose rate, kept up, would need
// kProjectionMargin times the iterations left (a smoother made unstable by a
// short eigenvalue estimate took the coupled plate at 1.6e5 dofs 264 s to reach
// max_iterations at a residual of 8e-3). A chunk that Belos ends early without
// convergence (its implicit residual met a tolerance the true one cannot: a
// tolerance below round-off) also ends the solve. Within the first chunk this is
// the single Belos solve of before. The caller judges the result by its true
// residual and backward error (linalg/linear_system.cpp).
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

using Teuchos::RCP;
using Teuchos::rcp;

namespace {

constexpr int kChunkIterations = 1000;
constexpr double kStagnation = 0.9;  // a chunk must reach below 0.9x the residual before it
// A solve whose last chunk's rate would need more than this many times the iterations
// left in its budget stops there: GMRES can speed up, but not by this much, and a
// 1e6-dof solve spends minutes per chunk.
constexpr double kProjectionMargin = 4.0;

double relative_residual(const Matrix& A, const MV& x, const MV& b) {
  MV r(b.getMap(), 1);
  A.apply(x, r);
  r.update(1.0, b, -1.0);
  const double bn = b.getVector(0)->norm2(), rn = r.getVector(0)->norm2();
  return bn > 0 ? rn / bn : rn;
}

std::string sci(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", v);
  return text;
}

// Belos' messages carry file names and line numbers of its sources; a user needs
// what happened. NaN means the residual was lost (a singular preconditioner, or
// entries beyond double precision, which the finite checks before the solve
// rule out for K and F).
std::string belos_failure(const std::string& method, const std::string& what) {
  if (what.find("NaN") != std::string::npos || what.find("nan") != std::string::npos)
    return method + " stopped: its residual became NaN (not a number). The preconditioner broke down "
                    "(a zero or tiny pivot) or the system is singular; try another solver.preconditioner "
                    "or solver.type: direct";
  return method + " failed inside Belos: " + brief(what, 200);
}

}  // namespace

void solve_iterative(const RCP<const Matrix>& A, const RCP<MV>& x, const RCP<const MV>& b,
                     const std::function<RCP<MV>()>& near_null_space, const GridDesc& grid, const SolverSpec& spec,
                     SolveReport& report,
                     RCP<Operator>* kept) {
  const int restart = std::max(1, std::min(spec.restart, spec.max_iterations));
  const int chunk = std::min(spec.max_iterations, std::max(restart, (kChunkIterations / restart) * restart));
  auto params = rcp(new Teuchos::ParameterList("belos"));
  params->set("Convergence Tolerance", spec.tolerance);
  params->set("Num Blocks", restart);
  // Belos' default restart cap (20) would stop GMRES early without saying so.
  params->set("Maximum Restarts", chunk / restart + 1);
  params->set("Implicit Residual Scaling", std::string("Norm of RHS"));
  params->set("Explicit Residual Scaling", std::string("Norm of RHS"));
  // Only errors from Belos itself: progress is fempd's (spec.progress).
  params->set("Verbosity", int(Belos::Errors));
  yaml_to_parameters(spec.belos, *params, "solver.belos");
  const int user_max = params->isType<int>("Maximum Iterations") ? params->get<int>("Maximum Iterations") : 0;
  const int max_iterations = user_max > 0 ? user_max : spec.max_iterations;

  auto problem = rcp(new Belos::LinearProblem<Scalar, MV, Operator>(A, x, b));
  std::string prec_name = spec.preconditioner;
  std::transform(prec_name.begin(), prec_name.end(), prec_name.begin(), ::toupper);
  report.method = spec.method;
  const auto setup_start = std::chrono::steady_clock::now();
  // fempd's names for the two multigrids; an Ifpack2 preconditioner is named as given.
  const std::string label = prec_name == "MUELU" ? "MueLu" : prec_name == "GEOMETRIC" ? "geometric multigrid" : prec_name;
  // A multigrid built here: Trilinos' own exceptions become "<label> setup failed".
  auto install = [&](auto&& make) {
    try {
      RCP<Operator> built = make();
      problem->setRightPrec(built);
      if (kept) *kept = built;
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(label + " setup failed: " + brief(e.what(), 200));
    }
    report.method += " + " + label;
  };
  if (kept && !kept->is_null()) {
    problem->setRightPrec(*kept);
    report.method += " + " + label;
    report.preconditioner_reused = true;
  } else if (prec_name == "MUELU") {
    install([&] { return make_muelu(A, near_null_space(), spec.muelu); });
  } else if (prec_name == "GEOMETRIC") {
    install([&] { return make_geometric_multigrid(A, grid, spec.multigrid); });
  } else if (prec_name != "NONE") {
    RCP<Ifpack2::Preconditioner<Scalar, LO, GO>> prec;
    try {
      prec = Ifpack2::Factory::create<RowMatrix>(prec_name, A);
    } catch (const std::exception& e) {
      throw Error("scene key 'solver.preconditioner': Ifpack2 has no preconditioner '" +
                  brief(spec.preconditioner) + "'");
    }
    Teuchos::ParameterList pl;
    const Teuchos::ParameterList valid = ifpack2_valid_parameters();
    yaml_to_parameters(spec.ifpack2, pl, "solver.ifpack2", &valid);
    try {
      prec->setParameters(pl);
      prec->initialize();
      prec->compute();
    } catch (const std::exception& e) {
      throw Error("Ifpack2 " + prec_name + " setup failed: " + brief(e.what(), 200));
    }
    problem->setRightPrec(prec);
    if (kept) *kept = prec;
    report.method += " + " + prec_name;
  }
  report.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();

  Belos::SolverFactory<Scalar, MV, Operator> factory;
  RCP<Belos::SolverManager<Scalar, MV, Operator>> solver;
  try {
    params->set("Maximum Iterations", std::min(chunk, max_iterations));
    solver = factory.create(spec.method, params);
  } catch (const std::exception& e) {
    throw Error("scene key 'solver.method': Belos has no solver '" + brief(spec.method) + "'");
  }

  double previous = relative_residual(*A, *x, *b);
  int done = 0;
  bool converged = false;
  std::string stop;
  while (true) {
    if (!problem->setProblem()) throw Error("Belos could not set up the linear problem");
    solver->setProblem(problem);
    const int budget = std::min(chunk, max_iterations - done);
    Belos::ReturnType ret = Belos::Unconverged;
    try {
      ret = solver->solve();
    } catch (const std::exception& e) {
      throw Error(belos_failure(report.method, e.what()));
    }
    const int used = solver->getNumIters();
    done += used;
    if (ret == Belos::Converged) {
      converged = true;
      break;
    }
    const double now = relative_residual(*A, *x, *b);
    if (!std::isfinite(now)) throw Error(belos_failure(report.method, "NaN"));
    if (used < budget) {
      // Belos stopped before its budget without converging: its own residual met
      // the tolerance but the true one did not (a loss of accuracy). More cycles
      // would restart from the same rounding; the caller judges the result.
      stop = "stopped by Belos after " + std::to_string(done) + " iterations at relative residual " + sci(now) +
             " (loss of accuracy: round-off limits the residual)";
      break;
    }
    if (spec.progress)
      spec.progress("solve: " + std::to_string(done) + " iterations, relative residual " + sci(now));
    if (done >= max_iterations) {
      stop = "reached solver.max_iterations = " + std::to_string(max_iterations);
      break;
    }
    if (now > kStagnation * previous) {
      stop = "stagnated: " + std::to_string(done) + " iterations left the relative residual at " + sci(now) +
             " (it fell by less than " + std::to_string(int(std::lround(100 * (1 - kStagnation)))) +
             " % over the last " + std::to_string(used) + ")";
      break;
    }
    // The iterations the tolerance still needs at the last chunk's rate (the residual
    // fell in it, or the test above would have stopped the solve).
    const double needed = std::log(spec.tolerance / now) / (std::log(now / previous) / used);
    const int left = max_iterations - done;
    if (needed > kProjectionMargin * left) {
      stop = "too slow: the last " + std::to_string(used) + " iterations lowered the relative residual from " +
             sci(previous) + " to " + sci(now) + "; at that rate solver.tolerance = " + sci(spec.tolerance) +
             " needs about " + std::to_string(std::llround(std::min(needed, 1e15))) + " more, beyond the " +
             std::to_string(left) + " left of solver.max_iterations = " + std::to_string(max_iterations);
      break;
    }
    previous = now;
    params->set("Maximum Iterations", std::min(chunk, max_iterations - done));
    solver->setParameters(params);
  }
  report.iterations = done;
  report.solver_status = converged ? "Belos: converged" : "Belos: not converged, " + stop;
}

}  // namespace fempd::tpetra
