// Nodes whose displacement is tied to other nodes': u_n = sum_k w_k u_{m_k}, the same
// weights for every component (src/model/fem_coarsening.hpp ties the nodes inside,
// on the faces and on the edges of coarse elements to their corners). A node that is not tied is
// its own master with weight 1. LinearSystem::tie_nodes then solves for the masters
// alone: K_r = T^T K T, u = T u_r (docs/theory.md, "Coarse finite elements").
#pragma once

#include <cstddef>
#include <vector>

#include "kokkos_kernels/kokkos_types.hpp"

namespace fempd {

// Global counts, for the summary.
struct TieCounts {
  int k = 1;                   // cells per coarse element side
  long long tied_nodes = 0;    // nodes that are not their own master
  long long coarse_cells = 0;  // blocks of k cells a side that are one element
};

struct NodeTies {
  // Owned node n (0-based from the rank's first) has masters ptr[n] .. ptr[n + 1] - 1.
  std::vector<std::size_t> ptr;
  std::vector<GO> master;      // global node ids
  std::vector<double> weight;  // sum to 1 per node (a partition of unity)
  TieCounts counts;
  bool empty() const { return counts.tied_nodes == 0; }
};

}  // namespace fempd
