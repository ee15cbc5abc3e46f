// A run's results on this rank's owned nodes, as the writers take them (nodes.csv,
// VTU pieces, Exodus files: node_table.hpp, node_piece.hpp): dim values per node
// for the vectors, one per node for damage, one flag per dof for `fixed`.
#pragma once

#include <cstdint>

#include "kokkos_kernels/kokkos_types.hpp"

namespace fempd {

struct NodeFields {
  DeviceView<const double*> u, f;        // displacement, internal force K u
  DeviceView<const double*> loads;       // applied loads; empty in imposed-displacement runs
  DeviceView<const double*> reactions;   // at constrained dofs, zero elsewhere
  DeviceView<const double*> out_of_balance;  // o = -K_c u (diagnostics/out_of_balance_force.hpp)
  DeviceView<const double*> damage;      // phi per node (kokkos_kernels/bond_state.hpp)
  DeviceView<const std::uint8_t*> fixed;  // constrained dofs; empty in imposed-displacement runs
};

}  // namespace fempd
