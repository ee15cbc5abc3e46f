// solver.belos / solver.ifpack2 / solver.muelu / solver.amesos2 are handed to
// Trilinos, which ignores names it does not know: a misspelt key would change
// nothing without a word. Their top-level names are checked here against the
// packages' own lists of valid parameters, before any work.
#include <Amesos2.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <MueLu_MasterList.hpp>
#include <Teuchos_DefaultMpiComm.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"
#include "scene/scene_node.hpp"

namespace fempd {

namespace {

using namespace tpetra;
using Teuchos::RCP;
using Teuchos::rcp;

std::vector<std::string> names_of(const Teuchos::ParameterList& list) {
  std::vector<std::string> out;
  for (auto it = list.begin(); it != list.end(); ++it) out.push_back(list.name(it));
  return out;
}

void check_names(const YAML::Node& given, const std::vector<std::string>& valid, const std::string& where,
                 const std::string& package) {
  if (!given.IsDefined() || !given.IsMap()) return;
  for (const auto& kv : given) {
    const std::string key = kv.first.Scalar();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    std::string msg = "unknown scene key '" + where + "." + brief(key) + "': not a parameter of " + package;
    // Trilinos' names are long ("Convergence Tolerance"): allow a quarter of them.
    const std::string near = closest_name(key, valid, std::max<size_t>(3, key.size() / 4));
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    throw Error(msg);
  }
}

// A 1 x 1 identity on this process alone: enough for Amesos2 to name its parameters.
RCP<Matrix> tiny_matrix() {
  auto self = rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
  auto map = rcp(new Map(1, 1, 0, self));
  auto A = rcp(new Matrix(map, 1));
  const GO row = 0;
  const double one = 1.0;
  A->insertGlobalValues(row, Teuchos::ArrayView<const GO>(&row, 1), Teuchos::ArrayView<const double>(&one, 1));
  A->fillComplete();
  return A;
}

}  // namespace

void check_solver_parameters(const SolverSpec& spec) {
  if (spec.belos.IsDefined() && spec.belos.IsMap()) {
    Belos::SolverFactory<Scalar, MV, Operator> factory;
    RCP<Belos::SolverManager<Scalar, MV, Operator>> solver;
    try {
      solver = factory.create(spec.method, Teuchos::parameterList());
    } catch (const std::exception&) {
      throw Error("scene key 'solver.method': Belos has no solver '" + brief(spec.method) + "'");
    }
    check_names(spec.belos, names_of(*solver->getValidParameters()), "solver.belos", "Belos " + spec.method);
  }
  if (spec.ifpack2.IsDefined() && spec.ifpack2.IsMap()) {
    check_names(spec.ifpack2, names_of(ifpack2_valid_parameters()), "solver.ifpack2", "Ifpack2");
  }
  if (spec.muelu.IsDefined() && spec.muelu.IsMap()) {
    std::vector<std::string> valid = names_of(*MueLu::MasterList::List());
    for (const char* extra : {"user data", "level 0", "level 1", "level 2", "level 3", "level 4"}) valid.push_back(extra);
    check_names(spec.muelu, valid, "solver.muelu", "MueLu");
  }
  if (spec.multigrid.IsDefined() && spec.multigrid.IsMap()) {
    // fempd's own geometric multigrid (src/linalg/precond_geometric.cpp): MueLu's names
    // for the same choices; its smoother is an Ifpack2 preconditioner.
    check_names(spec.multigrid, {"smoother: type", "smoother: params", "smoother: pre or post", "coarse: max size"},
                "solver.multigrid", "fempd's geometric multigrid");
    const YAML::Node sides = spec.multigrid["smoother: pre or post"];
    if (sides.IsDefined() && !(sides.IsScalar() && (sides.Scalar() == "pre" || sides.Scalar() == "post" ||
                                                    sides.Scalar() == "both")))
      throw Error("scene key 'solver.multigrid.smoother: pre or post': expected pre, post or both");
    const YAML::Node type = spec.multigrid["smoother: type"];
    if (type.IsDefined() && !type.IsScalar())
      throw Error("scene key 'solver.multigrid.smoother: type': expected an Ifpack2 preconditioner name");
    const YAML::Node coarse = spec.multigrid["coarse: max size"];
    double size = 0;
    if (coarse.IsDefined() && !(coarse.IsScalar() && YAML::convert<double>::decode(coarse, size) && size >= 1 &&
                                size <= double(kMaxMultigridCoarseDofs) && size == std::floor(size)))
      throw Error("scene key 'solver.multigrid.coarse: max size': must be a whole number in [1, " +
                  std::to_string(kMaxMultigridCoarseDofs) + "] (the coarsest level is a dense LU on every rank)");
    const YAML::Node smoother = spec.multigrid["smoother: params"];
    if (smoother.IsDefined() && !smoother.IsMap())
      throw Error("scene key 'solver.multigrid.smoother: params': expected a map of Ifpack2 parameters");
    check_names(smoother, names_of(ifpack2_valid_parameters()), "solver.multigrid.smoother: params", "Ifpack2");
  }
  if (spec.amesos2.IsDefined() && spec.amesos2.IsMap()) {
    if (!Amesos2::query(spec.direct))
      throw Error("scene key 'solver.direct': Amesos2 has no solver '" + brief(spec.direct) + "' in this Trilinos build");
    auto A = tiny_matrix();
    auto x = rcp(new MV(A->getRowMap(), 1)), b = rcp(new MV(A->getRowMap(), 1));
    auto solver = Amesos2::create<Matrix, MV>(spec.direct, A, x, b);
    check_names(spec.amesos2, names_of(*solver->getValidParameters()), "solver.amesos2", "Amesos2 " + spec.direct);
  }
}

}  // namespace fempd
