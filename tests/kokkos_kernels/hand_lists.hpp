// Families written out by hand for the kernels' tests: offsets, neighbours and
// factors of a few nodes (tests of carrying bond state when the region grows).
#pragma once

#include <vector>

#include "kokkos_kernels/host_vector.hpp"
#include "kokkos_kernels/neighbor_list.hpp"

namespace fempd::testkit {

inline pd::NeighborList hand_list(const std::vector<size_t>& offsets, const std::vector<GO>& neighbors,
                                  const std::vector<double>& factors) {
  pd::NeighborList l;
  l.offsets = to_device("test::offsets", offsets);
  l.neighbor = to_device("test::neighbor", neighbors);
  l.factor = to_device("test::factor", factors);
  return l;
}

}  // namespace fempd::testkit
