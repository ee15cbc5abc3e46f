// How the nodes are split over the ranks, as summary.json reports it
// (src/model/partition_counts.hpp counts it): per rank, the nodes it owns, the ghost
// nodes its rows read from other ranks, and the ranks those ghosts come from (the
// messages of each import).
#pragma once

#include <algorithm>
#include <vector>

namespace fempd {

struct PartitionCounts {
  std::vector<long long> owned, ghosts;  // nodes, one entry per rank
  std::vector<int> neighbours;           // ranks each rank imports from
  // The largest ghosts / owned over the ranks (0 on one rank).
  double largest_ghost_ratio() const {
    double r = 0;
    for (size_t k = 0; k < owned.size(); ++k)
      if (owned[k] > 0) r = std::max(r, double(ghosts[k]) / double(owned[k]));
    return r;
  }
};

}  // namespace fempd
