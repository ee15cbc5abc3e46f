// Amesos2 direct solve. The caller recomputes the true residual: in this Trilinos
// build KLU2 on two ranks was seen to return x = b without an error.
#include <Amesos2.hpp>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

using Teuchos::RCP;

void solve_direct(const RCP<const Matrix>& A, const RCP<MV>& x, const RCP<const MV>& b,
                  const SolverSpec& spec, SolveReport& report) {
  if (!Amesos2::query(spec.direct))
    throw Error("scene key 'solver.direct': Amesos2 has no solver '" + spec.direct +
                "' in this Trilinos build");
  report.method = "Amesos2 " + spec.direct;
  try {
    auto solver = Amesos2::create<Matrix, MV>(spec.direct, A, x, b);
    if (spec.amesos2.IsDefined() && !spec.amesos2.IsNull()) {
      auto pl = Teuchos::rcp(new Teuchos::ParameterList("Amesos2"));
      yaml_to_parameters(spec.amesos2, pl->sublist(spec.direct), "solver.amesos2");
      solver->setParameters(pl);
    }
    solver->symbolicFactorization();
    solver->numericFactorization();
    solver->solve();
  } catch (const std::exception& e) {
    throw Error("Amesos2 " + spec.direct + " failed (singular or unsupported matrix?): " + e.what());
  }
  report.iterations = 1;
  report.solver_status = "Amesos2: solved";
}

}  // namespace fempd::tpetra
