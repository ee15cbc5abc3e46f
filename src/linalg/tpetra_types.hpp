// Tpetra/Belos type aliases for the src/linalg translation units only.
#pragma once

#include <functional>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Operator.hpp>
#include <Tpetra_Vector.hpp>
#include <yaml-cpp/yaml.h>

#include "linalg/linear_system.hpp"

namespace fempd::tpetra {

using Scalar = double;
using Map = Tpetra::Map<LO, GO>;
using Matrix = Tpetra::CrsMatrix<Scalar, LO, GO>;
using MV = Tpetra::MultiVector<Scalar, LO, GO>;
using Vector = Tpetra::Vector<Scalar, LO, GO>;
using Operator = Tpetra::Operator<Scalar, LO, GO>;
using RowMatrix = Tpetra::RowMatrix<Scalar, LO, GO>;

// Row map (owned dofs, contiguous) and column map (owned dofs, then ghost dofs,
// node-major) of a rank's rows.
struct DofMaps {
  Teuchos::RCP<const Map> rows, columns;
};
DofMaps make_dof_maps(MPI_Comm comm, int dim, long long num_nodes, const ColumnLayout& layout);

// An owned-dof View as a Tpetra vector on `map` (copied), and the first column of a
// multivector back into an owned-dof View.
Teuchos::RCP<Vector> wrap_vector(const Teuchos::RCP<const Map>& map, const DeviceView<const double*>& x);
void unwrap_vector(const MV& v, const DeviceView<double*>& x);

// Vector on `target` (a column map) from a vector on `source`; importer may be null.
void import_vector(const Vector& x, const Teuchos::RCP<const Map>& target,
                   const Teuchos::RCP<const Tpetra::Import<LO, GO>>& importer, const DeviceView<double*>& out);

// YAML map -> ParameterList: integers stay int, other numbers double, true/false
// bool, everything else string; nested maps become sublists. An integer becomes a
// double where `list` already holds the key as one (a default fempd set) or, if it
// does not, where `valid` (the package's valid parameters, may be null) does.
void yaml_to_parameters(const YAML::Node& node, Teuchos::ParameterList& list,
                        const std::string& where, const Teuchos::ParameterList* valid = nullptr);

// Every parameter Ifpack2's preconditioners take, with its type (for the name checks
// and for yaml_to_parameters' `valid`).
Teuchos::ParameterList ifpack2_valid_parameters();

// Iterative (Belos + Ifpack2) and direct (Amesos2) solves of A x = b; x holds the
// initial guess on entry. They fill method, iterations and solver_status.
// near_null_space: makes the rigid-body modes, called only when a new MueLu needs them.
// prec: where a preconditioner is kept between solves: used as it is when it holds
// one (report.preconditioner_reused), else the new one is stored there.
void solve_iterative(const Teuchos::RCP<const Matrix>& A, const Teuchos::RCP<MV>& x,
                     const Teuchos::RCP<const MV>& b, const std::function<Teuchos::RCP<MV>()>& near_null_space,
                     const GridDesc& grid,
                     const SolverSpec& spec, SolveReport& report, Teuchos::RCP<Operator>* prec = nullptr);

// MueLu smoothed aggregation for A (src/linalg/precond_muelu.cpp: MueLu's headers
// are slow to compile, so they live in one file).
Teuchos::RCP<Operator> make_muelu(const Teuchos::RCP<const Matrix>& A,
                                  const Teuchos::RCP<MV>& near_null_space, const YAML::Node& params);
// Geometric multigrid on A's grid (src/linalg/precond_geometric.cpp); params: solver.multigrid.
// Its coarsest level is a dense LU on every rank: at most this many dofs (128 MB).
inline constexpr long long kMaxMultigridCoarseDofs = 4000;
Teuchos::RCP<Operator> make_geometric_multigrid(const Teuchos::RCP<const Matrix>& A, const GridDesc& grid,
                                                const YAML::Node& params);
void solve_direct(const Teuchos::RCP<const Matrix>& A, const Teuchos::RCP<MV>& x,
                  const Teuchos::RCP<const MV>& b, const SolverSpec& spec, SolveReport& report);

}  // namespace fempd::tpetra
