// One run of a scene, the way the method reads (cf. deal.II step-8):
//   build_model -> assemble_rows -> operator -> (impose u | solve) -> diagnostics -> output.
#pragma once

#include <mpi.h>

#include <optional>
#include <string>
#include <vector>

#include "app/load_stepping.hpp"
#include "diagnostics/equilibrium.hpp"
#include "linalg/linear_system.hpp"
#include "scene/scene.hpp"

namespace fempd {

struct RunOptions {
  std::string out_dir;   // empty: write nothing
  bool quiet = false;    // no report on stdout
  bool progress = false; // phase lines with elapsed time, solver iterations (rank 0)
  // Gather every node's results to rank 0 (RunResult::nodes_table) even when no
  // file needs them (tests read them; the command line turns this off).
  bool gather_nodes = true;
};

// Seconds, the slowest rank's. `output`: the result files but summary.json; `total`:
// the whole run up to summary.json (output included).
struct Timings {
  double neighbors = 0, assembly = 0, solve = 0, output = 0, total = 0;
};

// Node data gathered on rank 0 (empty elsewhere), node-major dofs.
struct NodeTable {
  std::vector<double> x, y, u, f, external, reaction, out_of_balance;
  std::vector<double> damage;  // one per node (bond_state.hpp)
  std::vector<int> is_pd, fixed;
};

struct RunResult {
  int ranks = 1;
  int dim = 1;
  long long nodes = 0, fem_nodes = 0, pd_nodes = 0, dofs = 0, elements = 0, bonds = 0, nnz = 0;
  double horizon = 0, m = 0, micromodulus = 0;
  // Pre-cracks: the bonds each cuts and all broken bonds ((PD node, member) pairs,
  // as `bonds`), and the largest node damage phi.
  std::vector<long long> bonds_cut;
  long long broken_bonds = 0;
  double max_damage = 0;
  EquilibriumReport equilibrium;
  OutOfBalanceReport out_of_balance;  // where the imbalance sits (per region)
  std::vector<TransitionReport> transitions;
  Verdict verdict;  // overall equilibrium, from e_r and the transitions
  std::optional<SolveReport> solve;
  std::optional<FractureResult> fracture;  // scenes with fracture: the load steps
  Timings timing;
  std::vector<double> peak_rss_mb;  // per rank, at the end of the run
  long long matrix_bytes = 0;       // global: row pointers + column indices + values
  NodeTable nodes_table;  // rank 0 only
};

// Runs the scene; throws Error (on every rank) for a solve that fails its
// true-residual check.
RunResult run_scene(const Scene& scene, MPI_Comm comm, const RunOptions& options = {});

}  // namespace fempd
