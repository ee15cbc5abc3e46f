// Amesos2 direct solve. In this Trilinos build Amesos2 on a communicator of more
// than one rank returns a wrong x without an error (KLU2: x = b on a distributed
// matrix; still wrong when every row sits on rank 0). So on several ranks the
// system is gathered to rank 0, copied into a matrix on MPI_COMM_SELF, solved
// there and scattered back. The caller recomputes the true residual in any case.
#include <Amesos2.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Export.hpp>

#include <chrono>
#include <vector>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

using Teuchos::RCP;
using Teuchos::rcp;

namespace {

// Returns the seconds the factorisation took.
double amesos2_solve(const RCP<const Matrix>& A, const RCP<MV>& x, const RCP<const MV>& b,
                     const SolverSpec& spec) {
  double factorisation = 0;
  try {
    auto solver = Amesos2::create<Matrix, MV>(spec.direct, A, x, b);
    if (spec.amesos2.IsDefined() && !spec.amesos2.IsNull()) {
      auto pl = rcp(new Teuchos::ParameterList("Amesos2"));
      yaml_to_parameters(spec.amesos2, pl->sublist(spec.direct), "solver.amesos2");
      solver->setParameters(pl);
    }
    // A direct factorisation can take minutes on a wide PD operator: say so first.
    if (spec.progress)
      spec.progress("solve: " + spec.direct + " factorising " + std::to_string(A->getGlobalNumRows()) + " rows, " +
                    std::to_string(A->getGlobalNumEntries()) + " nonzeros");
    const auto t0 = std::chrono::steady_clock::now();
    solver->symbolicFactorization();
    solver->numericFactorization();
    factorisation = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (spec.progress) spec.progress("solve: " + spec.direct + " factorised");
    solver->solve();
    // Two steps of iterative refinement with the same factors: the out-of-balance
    // sums of a static run are as small as the residual at the free dofs.
    MV r(b->getMap(), 1), d(b->getMap(), 1);
    for (int step = 0; step < 2; ++step) {
      A->apply(*x, r);
      r.update(1.0, *b, -1.0);
      solver->solve(Teuchos::ptrFromRef(d), Teuchos::ptrFromRef(static_cast<const MV&>(r)));
      x->update(1.0, d, 1.0);
    }
  } catch (const std::exception& e) {
    throw Error("Amesos2 " + spec.direct + " failed (singular or unsupported matrix?): " + brief(e.what(), 200));
  }
  return factorisation;
}

}  // namespace

void solve_direct(const RCP<const Matrix>& A, const RCP<MV>& x, const RCP<const MV>& b,
                  const SolverSpec& spec, SolveReport& report) {
  if (!Amesos2::query(spec.direct))
    throw Error("scene key 'solver.direct': Amesos2 has no solver '" + spec.direct +
                "' in this Trilinos build");
  report.method = "Amesos2 " + spec.direct;
  report.iterations = 1;
  const auto comm = A->getRowMap()->getComm();
  if (comm->getSize() == 1) {
    report.setup_seconds = amesos2_solve(A, x, b, spec);
    report.solver_status = "Amesos2: solved";
    return;
  }
  const GO n = GO(A->getRowMap()->getGlobalNumElements());
  auto root_map = rcp(new Map(n, comm->getRank() == 0 ? size_t(n) : 0, 0, comm));
  Tpetra::Export<LO, GO> to_root(A->getRowMap(), root_map);
  RCP<Matrix> A0 = Tpetra::exportAndFillCompleteCrsMatrix<Matrix>(A, to_root, root_map, root_map);
  auto b0 = rcp(new MV(root_map, 1));
  auto x0 = rcp(new MV(root_map, 1));
  b0->doExport(*b, to_root, Tpetra::INSERT);
  x0->doExport(*x, to_root, Tpetra::INSERT);
  // Solve on rank 0 alone; any failure there is broadcast so every rank throws.
  std::string failure;
  if (comm->getRank() == 0) {
    try {
      auto self = rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
      auto rows = rcp(new Map(n, size_t(n), 0, self));
      const auto cols_view = A0->getColMap()->getNodeElementList();
      auto cols = rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(), cols_view, 0, self));
      auto local = A0->getLocalMatrixDevice();
      auto As = rcp(new Matrix(rows, cols, local.graph.row_map, local.graph.entries, local.values));
      As->expertStaticFillComplete(rows, rows);
      auto bs = rcp(new MV(rows, 1)), xs = rcp(new MV(rows, 1));
      Kokkos::deep_copy(bs->getLocalViewDevice(Tpetra::Access::OverwriteAll),
                        b0->getLocalViewDevice(Tpetra::Access::ReadOnly));
      Kokkos::deep_copy(xs->getLocalViewDevice(Tpetra::Access::OverwriteAll),
                        x0->getLocalViewDevice(Tpetra::Access::ReadOnly));
      report.setup_seconds = amesos2_solve(As, xs, bs, spec);
      Kokkos::deep_copy(x0->getLocalViewDevice(Tpetra::Access::OverwriteAll),
                        xs->getLocalViewDevice(Tpetra::Access::ReadOnly));
    } catch (const std::exception& e) {
      failure = e.what();
      if (failure.empty()) failure = "unknown failure";
    }
  }
  int length = int(failure.size());
  Teuchos::broadcast(*comm, 0, &length);
  if (length > 0) {
    std::vector<char> text(failure.begin(), failure.end());
    text.resize(length);
    Teuchos::broadcast(*comm, 0, length, text.data());
    throw Error(std::string(text.begin(), text.end()));
  }
  x->doImport(*x0, to_root, Tpetra::INSERT);  // reverse mode: back to the owners
  report.method += " (gathered on rank 0)";
  report.solver_status = "Amesos2: solved on rank 0";
}

}  // namespace fempd::tpetra
