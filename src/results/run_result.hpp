// What one run of a scene produced (src/app/run_scene.hpp makes it; the writers in
// src/output/ and the tests read it), apart from the run itself, so that output does
// not include app.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diagnostics/equilibrium.hpp"
#include "linalg/linear_system.hpp"
#include "results/fracture_result.hpp"
#include "results/partition_counts.hpp"

namespace fempd {

// Seconds, the slowest rank's. `output`: the result files but summary.json; `total`:
// the whole run up to summary.json (output included).
struct Timings {
  double neighbors = 0, assembly = 0, solve = 0, output = 0, total = 0;
};

// Node data gathered on rank 0 (empty elsewhere), node-major dofs.
struct NodeTable {
  std::vector<double> x, y, z, u, f, external, reaction, out_of_balance;  // z in 3D only
  std::vector<double> damage;  // one per node (bond_state.hpp)
  std::vector<int> is_pd, fixed;
  std::vector<int> removed;  // 1 inside domain.cutouts (kokkos_kernels/cutouts.hpp)
};

struct RunResult {
  int ranks = 1;
  int dim = 1;
  long long nodes = 0, fem_nodes = 0, pd_nodes = 0, dofs = 0, elements = 0, bonds = 0, nnz = 0;
  long long removed_nodes = 0;  // inside domain.cutouts: in the grid's numbering, not in the body
  long long constrained_near_pd = 0;  // src/bc/boundary_conditions.hpp, constraint_warning
  // regions.fem_coarsening (src/model/fem_coarsening.hpp): blocks of k cells a side
  // that are one element, the nodes tied to their corners, and the system solved on
  // the rest.
  struct Coarsening {
    int k = 1;
    long long coarse_elements = 0, tied_nodes = 0, solved_dofs = 0, solved_nnz = 0;
  };
  std::optional<Coarsening> coarsening;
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
  // The resource estimate's peak (src/model/resource_estimate.hpp), MB: rank 0 and the others.
  double estimated_mb_rank0 = 0, estimated_mb_per_rank = 0;
  PartitionCounts partition;        // owned and ghost nodes per rank (every rank has it)
  NodeTable nodes_table;  // rank 0 only
};

}  // namespace fempd
