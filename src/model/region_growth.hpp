// The PD region follows the damage (`fracture.grow_pd`, docs/fracture.md, "A PD region
// that grows"): finite elements strained towards the critical stretch turn PD before
// a crack reaches them, so a run can start with PD only around the pre-crack and pay
// for PD only where the crack goes. Between solves the region flags change
// (grid.hpp's RegionMap), then the caller rebuilds the families (keeping every bond's
// state: build_families' `previous`), the rows and the linear system.
#pragma once

#include <mpi.h>

#include <vector>

#include "model/model.hpp"

namespace fempd {

// Owned FEM nodes of an uncut cell whose largest principal strain (at its centre,
// kokkos_kernels/element_strain.hpp) reaches `limit`, from u on the rows' columns
// (an owned FEM node's row reaches every corner of its cells). Global ids, ascending.
std::vector<long long> strained_fem_nodes(const Model& model, const ColumnLayout& columns,
                                          const DeviceView<const double*>& u_col, double limit);

// Every node within `radius` of a seed (any rank's) becomes PD, unless it lies in
// one of the `exclude` boxes (boundaries included, region_tolerance); the flags of
// every rank's window and the model's counts follow (classify_nodes). Returns the
// number of nodes that became PD, the same on every rank. Collective.
long long grow_pd_region(Model& model, const std::vector<long long>& seeds, double radius,
                         const std::vector<Box>& exclude, MPI_Comm comm);

}  // namespace fempd
