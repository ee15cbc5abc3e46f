// Whether a scene's pre-cracks fit its model. A crack breaks PD bonds only: the
// finite elements cannot break, and a bond with a FEM end must stay intact because
// the out-of-balance diagnostics (the complement rows, kokkos_kernels/
// coupled_rows_detail.hpp) read those bonds from the FEM side, where no state is
// kept. Decided from global numbers, so every rank throws the same Error.
#pragma once

#include <mpi.h>

#include <vector>

#include "kokkos_kernels/bond_state.hpp"
#include "model/model.hpp"

namespace fempd {

// Throws Error naming the crack's scene key when a crack runs through a finite
// element, breaks a bond with a FEM end, or breaks no bond at all, and when the
// cracks leave a PD node without any intact bond (its displacement undetermined).
// Returns the bonds (PD node, family member pairs, as Families::bonds) each crack cuts.
std::vector<long long> check_cracks(const Model& model, const pd::NeighborList& families, MPI_Comm comm);

}  // namespace fempd
