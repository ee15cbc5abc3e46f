// MueLu smoothed aggregation (the scalable default for 2D plates). fempd's
// defaults below; `solver.muelu` entries override them (a smoother of another type
// takes its own `smoother: params`).
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <MueLu_MasterList.hpp>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

Teuchos::RCP<Operator> make_muelu(const Teuchos::RCP<const Matrix>& A,
                                  const Teuchos::RCP<MV>& near_null_space, const YAML::Node& params) {
  Teuchos::ParameterList pl;
  pl.set("verbosity", std::string("none"));
  pl.set("multigrid algorithm", std::string("sa"));
  // Equations per node from the rigid-body modes: 1 (1D), 3 (2D: two dofs), 6 (3D: three).
  const size_t modes = near_null_space->getNumVectors();
  pl.set("number of equations", modes == 1 ? 1 : modes == 3 ? 2 : 3);
  // Chebyshev of degree 2: on the coupled plate 2-13 % (4e5 dofs) and 11-34 % (1e6
  // dofs) faster than one symmetric Gauss-Seidel sweep in two runs of the study, for
  // one to three more iterations (docs/benchmarks.md, "MueLu choices";
  // benchmarks/run_peer.sh).
  // A scene that names another smoother type gets that smoother's own defaults, not
  // Chebyshev's parameters (which Ifpack2's other smoothers reject).
  const bool own_smoother = params.IsMap() && params["smoother: type"].IsDefined();
  if (!own_smoother) {
    pl.set("smoother: type", std::string("CHEBYSHEV"));
    pl.sublist("smoother: params").set("chebyshev: degree", 2);
  }
  // Amesos2 on several ranks is unreliable in this Trilinos build (docs/theory.md):
  // the coarsest level is smoothed, not factored.
  pl.set("coarse: type", std::string("RELAXATION"));
  pl.sublist("coarse: params").set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
  pl.sublist("coarse: params").set("relaxation: sweeps", 4);
  pl.set("coarse: max size", 200);
  pl.set("aggregation: drop tol", 0.0);
  // Which entries Trilinos wants as real numbers: MueLu's master list, and for the
  // smoothers' and coarse solver's sublists (Ifpack2 parameters) Ifpack2's list.
  Teuchos::ParameterList valid(*MueLu::MasterList::List());
  const Teuchos::ParameterList ifpack2 = ifpack2_valid_parameters();
  for (const char* sub : {"smoother: params", "smoother: pre params", "smoother: post params", "coarse: params"})
    valid.set(sub, ifpack2);
  yaml_to_parameters(params, pl, "solver.muelu", &valid);
  pl.sublist("user data").set("Nullspace", near_null_space);
  auto op = Teuchos::rcp_const_cast<Matrix>(A);
  return MueLu::CreateTpetraPreconditioner<Scalar, LO, GO, Tpetra::Map<>::node_type>(
      Teuchos::rcp_implicit_cast<Operator>(op), pl);
}

}  // namespace fempd::tpetra
