// The bond state a rank's state-based rows read (pd::BondWindow, kokkos_kernels/
// bond_state.hpp): the factors of its own nodes' bonds and of the ghost nodes'
// within one horizon (lps_partner_range), which their owners hold. Bond-based rows
// read their own nodes' bonds only and need no window.
#pragma once

#include <mpi.h>

#include "kokkos_kernels/bond_state.hpp"
#include "model/model.hpp"

namespace fempd {

// The window of the model's state-based rows, filled from the families' factors,
// one entry per stencil offset; a cut-out's bonds are 0.
pd::BondWindow gather_bond_window(const Model& model, const pd::NeighborList& list,
                                  const DeviceView<pd::StencilEntry*>& stencil, MPI_Comm comm);

// Refills the window from the families' factors after bonds broke, in place, so that
// every copy of it (CoupledRowsInput::bond_window) sees the new state. Collective.
void refresh_bond_window(const Model& model, const pd::NeighborList& list, const pd::BondWindow& window,
                         MPI_Comm comm);

}  // namespace fempd
