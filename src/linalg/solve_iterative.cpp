// Belos Krylov solve with an Ifpack2 preconditioner (right-preconditioned, so the
// residual Belos tests is the unpreconditioned one).
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>

#include <algorithm>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

using Teuchos::RCP;
using Teuchos::rcp;

void solve_iterative(const RCP<const Matrix>& A, const RCP<MV>& x, const RCP<const MV>& b,
                     const RCP<MV>& near_null_space, const SolverSpec& spec, SolveReport& report) {
  auto params = rcp(new Teuchos::ParameterList("belos"));
  params->set("Convergence Tolerance", spec.tolerance);
  params->set("Maximum Iterations", spec.max_iterations);
  params->set("Num Blocks", std::min(spec.restart, spec.max_iterations));
  // Belos' default restart cap (20) would stop GMRES early without saying so.
  params->set("Maximum Restarts", spec.max_iterations / std::max(1, spec.restart) + 1);
  params->set("Implicit Residual Scaling", std::string("Norm of RHS"));
  params->set("Explicit Residual Scaling", std::string("Norm of RHS"));
  if (spec.progress_every > 0) {  // Belos prints on rank 0 only
    params->set("Verbosity", int(Belos::Errors + Belos::Warnings + Belos::StatusTestDetails));
    params->set("Output Frequency", spec.progress_every);
    params->set("Output Style", int(Belos::Brief));
  }
  yaml_to_parameters(spec.belos, *params, "solver.belos");

  auto problem = rcp(new Belos::LinearProblem<Scalar, MV, Operator>(A, x, b));
  std::string prec_name = spec.preconditioner;
  std::transform(prec_name.begin(), prec_name.end(), prec_name.begin(), ::toupper);
  report.method = spec.method;
  if (prec_name == "MUELU") {
    try {
      problem->setRightPrec(make_muelu(A, near_null_space, spec.muelu));
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error("MueLu setup failed: " + std::string(e.what()));
    }
    report.method += " + MueLu";
  } else if (prec_name != "NONE") {
    RCP<Ifpack2::Preconditioner<Scalar, LO, GO>> prec;
    try {
      prec = Ifpack2::Factory::create<RowMatrix>(prec_name, A);
    } catch (const std::exception& e) {
      throw Error("scene key 'solver.preconditioner': Ifpack2 has no preconditioner '" +
                  spec.preconditioner + "' (" + e.what() + ")");
    }
    Teuchos::ParameterList pl;
    yaml_to_parameters(spec.ifpack2, pl, "solver.ifpack2");
    try {
      prec->setParameters(pl);
      prec->initialize();
      prec->compute();
    } catch (const std::exception& e) {
      throw Error("Ifpack2 " + prec_name + " setup failed: " + e.what());
    }
    problem->setRightPrec(prec);
    report.method += " + " + prec_name;
  }
  if (!problem->setProblem()) throw Error("Belos could not set up the linear problem");

  Belos::SolverFactory<Scalar, MV, Operator> factory;
  RCP<Belos::SolverManager<Scalar, MV, Operator>> solver;
  try {
    solver = factory.create(spec.method, params);
  } catch (const std::exception& e) {
    throw Error("scene key 'solver.method' or 'solver.belos': Belos refused '" + spec.method +
                "': " + e.what());
  }
  solver->setProblem(problem);
  Belos::ReturnType ret = Belos::Unconverged;
  try {
    ret = solver->solve();
  } catch (const std::exception& e) {
    throw Error("Belos " + spec.method + " failed: " + e.what());
  }
  report.iterations = solver->getNumIters();
  report.solver_status = ret == Belos::Converged ? "Belos: converged" : "Belos: not converged";
}

}  // namespace fempd::tpetra
