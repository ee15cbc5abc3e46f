// The distributed coupled operator (a Tpetra::CrsMatrix built from the local CSR
// without copies) behind a Trilinos-free interface, so that only the files in
// src/linalg/ pay for Trilinos headers. Vectors are owned dofs in node-major order.
#pragma once

#include <mpi.h>

#include <memory>
#include <string>

#include "kokkos_kernels/coupled_csr.hpp"
#include "linalg/node_ties.hpp"
#include "linalg/solver_spec.hpp"

namespace fempd {

struct SolveReport {
  std::string method;       // e.g. "GMRES + RILUK", "Amesos2 KLU2"
  int iterations = 0;
  double relative_residual = 0;  // true residual ||b - A x|| / ||b||, recomputed
  // Normwise backward error ||b - A x|| / (||A|| ||x|| + ||b||) (infinity norms):
  // the relative change of A and b that x solves exactly. A stiff part under a soft
  // one (a large modulus contrast) puts a floor of ~eps ||A|| ||x|| under the
  // residual that no double-precision x goes below; there this is ~eps.
  double backward_error = 0;
  // relative_residual <= the scene's residual_check, or x is backward stable
  // (backward_error <= kBackwardStable): as exact as double precision allows;
  // and round_off_floor <= kRoundOffLimit.
  bool converged = false;
  bool at_round_off = false;     // accepted on the backward error alone
  // eps ||A|| ||x|| / ||b||: the relative force resolution of a double-precision x,
  // so the order of magnitude below which e_r is round-off, not coupling error.
  double round_off_floor = 0;
  std::string solver_status;     // what the Trilinos solver itself said
  double setup_seconds = 0;      // preconditioner or factorisation setup, rank 0's
  bool preconditioner_reused = false;  // the last solve's preconditioner, not a new one
};

// How a solve may lean on the one before it (load steps, breaking rounds:
// src/app/load_stepping.cpp). The true-residual check judges the result either way.
struct SolveOptions {
  bool warm_start = false;            // start from the incoming u at the free dofs
  // Iterative solves: apply the preconditioner built by an earlier solve of this
  // system (its matrix values may have changed since: a nearby matrix's
  // preconditioner still preconditions) instead of building one.
  bool reuse_preconditioner = false;
  // Keep this solve's preconditioner for a later reuse (else it is freed with the
  // solve, as a one-off static run wants).
  bool keep_preconditioner = false;
};

inline constexpr double kBackwardStable = 1e-14;  // ~45 eps
// A round-off floor above this leaves e_r (and u) without a significant digit at
// the level the coupling error lives (1e-3 and below): numerically singular.
inline constexpr double kRoundOffLimit = 1e-3;

// Throws Error for a name in solver.belos / ifpack2 / muelu / amesos2 that the
// package does not know (Trilinos itself would ignore it). Local: every rank
// checks the same scene.
void check_solver_parameters(const SolverSpec& spec);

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

  // Solves K u = f with u prescribed on the dofs flagged in `fixed` (values in
  // `fixed_value`). Constrained rows are replaced on a copy of K; K stays whole
  // for the reactions. Never throws for non-convergence: the caller judges it.
  // MatrixMarket files of the constrained system (matrix.mtx, rhs.mtx), the
  // solution u (solution.mtx) and the rigid-body modes (near_null_space.mtx) in
  // dir, for trying other solvers on the very system fempd solved. Collective
  // (rank 0 writes); Error if a file cannot be written.
  void write_system(const std::string& dir, const DeviceView<const std::uint8_t*>& fixed,
                    const DeviceView<const double*>& fixed_value, const DeviceView<const double*>& loads,
                    const DeviceView<const double*>& u) const;

  // Tie nodes to masters (node_ties.hpp; empty ties untie): later solves solve
  // K_r u_r = T^T f on the masters and return u = T u_r; K keeps its fine rows, and
  // K_r takes K's new values at each solve (the rows a refill can change: every PD
  // row). Drops a kept preconditioner. Collective.
  void tie_nodes(const NodeTies& ties);
  TieCounts tie_counts() const;   // the last ties' (zero when none)
  long long solved_dofs() const;  // global: the masters' dofs when tied, else every dof
  long long solved_nnz() const;   // global: K_r's entries when tied, else K's
  // f (owned dofs, K u) <- the nodal forces of the tied model: T^T f at the masters,
  // 0 at tied nodes, which carry no load. Nothing when untied. Collective.
  void gather_tied_forces(const DeviceView<double*>& f) const;

  SolveReport solve(const SolverSpec& spec, const DeviceView<const std::uint8_t*>& fixed,
                    const DeviceView<const double*>& fixed_value,
                    const DeviceView<const double*>& loads, const DeviceView<double*>& u,
                    const SolveOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fempd
