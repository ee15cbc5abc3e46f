// Tpetra/Belos type aliases for the src/linalg translation units only.
#pragma once

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsMatrix.hpp>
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

// YAML map -> ParameterList: integers stay int, other numbers double, true/false
// bool, everything else string; nested maps become sublists.
void yaml_to_parameters(const YAML::Node& node, Teuchos::ParameterList& list,
                        const std::string& where);

// Iterative (Belos + Ifpack2) and direct (Amesos2) solves of A x = b; x holds the
// initial guess on entry. They fill method, iterations and solver_status.
// near_null_space: the rigid-body modes, used by MueLu.
void solve_iterative(const Teuchos::RCP<const Matrix>& A, const Teuchos::RCP<MV>& x,
                     const Teuchos::RCP<const MV>& b, const Teuchos::RCP<MV>& near_null_space,
                     const SolverSpec& spec, SolveReport& report);

// MueLu smoothed aggregation for A (src/linalg/precond_muelu.cpp: MueLu's headers
// are slow to compile, so they live in one file).
Teuchos::RCP<Operator> make_muelu(const Teuchos::RCP<const Matrix>& A,
                                  const Teuchos::RCP<MV>& near_null_space, const YAML::Node& params);
void solve_direct(const Teuchos::RCP<const Matrix>& A, const Teuchos::RCP<MV>& x,
                  const Teuchos::RCP<const MV>& b, const SolverSpec& spec, SolveReport& report);

}  // namespace fempd::tpetra
