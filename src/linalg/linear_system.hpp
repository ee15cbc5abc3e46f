// The distributed coupled operator (a Tpetra::CrsMatrix built from the local CSR
// without copies) behind a Trilinos-free interface, so that only the files in
// src/linalg/ pay for Trilinos headers. Vectors are owned dofs in node-major order.
#pragma once

#include <mpi.h>

#include <memory>
#include <string>

#include "coupled_csr.hpp"
#include "scene/scene.hpp"

namespace fempd {

struct SolveReport {
  std::string method;       // e.g. "GMRES + RILUK", "Amesos2 KLU2"
  int iterations = 0;
  double relative_residual = 0;  // true residual ||b - A x|| / ||b||, recomputed
  bool converged = false;        // relative_residual <= the scene's residual_check
  std::string solver_status;     // what the Trilinos solver itself said
};

// Ghost exchange alone (no matrix): owned dofs -> the rows' column layout.
class ColumnImporter {
 public:
  ColumnImporter(MPI_Comm comm, int dim, long long num_nodes, const ColumnLayout& layout);
  ~ColumnImporter();
  DeviceView<double*> to_columns(const DeviceView<const double*>& x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class LinearSystem {
 public:
  LinearSystem(MPI_Comm comm, int dim, long long num_nodes, const CoupledRows& rows);
  ~LinearSystem();
  LinearSystem(const LinearSystem&) = delete;
  LinearSystem& operator=(const LinearSystem&) = delete;

  // y = K x on owned dofs.
  void apply(const DeviceView<const double*>& x, const DeviceView<double*>& y) const;
  // x on the column layout (owned then ghosts), imported from owners.
  DeviceView<double*> to_columns(const DeviceView<const double*>& x) const;
  long long global_nnz() const;
  double construction_seconds() const;

  // Solves K u = f with u prescribed on the dofs flagged in `fixed` (values in
  // `fixed_value`). Constrained rows are replaced on a copy of K; K stays whole
  // for the reactions. Never throws for non-convergence: the caller judges it.
  SolveReport solve(const SolverSpec& spec, const DeviceView<const std::uint8_t*>& fixed,
                    const DeviceView<const double*>& fixed_value,
                    const DeviceView<const double*>& loads, const DeviceView<double*>& u) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fempd
