// PD families on a structured grid: an integer-offset stencil and the per-node
// neighbour list built from it by count -> scan -> fill kernels.
#pragma once

#include "cutouts.hpp"
#include "grid.hpp"
#include "partial_volume.hpp"

namespace fempd::pd {

// One offset of the horizon stencil: grid offset, |xi| / dx and beta.
struct StencilEntry {
  int di, dj;
  double s;     // |xi| / dx
  double beta;  // partial-volume factor, > 0
  int dk = 0;   // the third axis' offset (3D only)
};

// All offsets with beta > 0 (self excluded), ordered by (dk, dj, di) so that the
// neighbours of a node come out in increasing global id. moment: rescale the
// rule's factors to match the continuum moments (moment_weights.hpp). Throws
// KernelError for a rule the dimension does not have (partial_volume.hpp).
DeviceView<StencilEntry*> make_stencil(int dim, double m, PartialVolumeRule rule, bool moment = false);

// Families of the owned nodes [n0, n0 + n_owned). Only PD nodes have bonds; FEM
// nodes have empty families. offsets has n_owned + 1 entries.
struct NeighborList {
  DeviceView<size_t*> offsets;
  DeviceView<GO*> neighbor;   // global node id of family member
  DeviceView<int*> stencil;   // index into the stencil (geometry and beta)
  // The state of each bond (bond_state.hpp): its stiffness factor, 0 when broken,
  // a material zone's scale folded in. Empty when every bond is intact in one
  // material: the kernels then read nothing per bond.
  DeviceView<double*> factor;
  size_t num_bonds() const;
};

// recycle: arrays of an earlier list of the same size to write into. Bonds that
// cutouts cut (cutouts.hpp) are not in the families: a cut-out's edge is a free
// edge, as the domain's is.
NeighborList build_neighbor_list(const GridDesc& grid, GO n0, GO n_owned,
                                 const DeviceView<std::uint8_t*>& owned_is_pd,
                                 const DeviceView<StencilEntry*>& stencil,
                                 const NeighborList* recycle = nullptr, const Cutouts& cutouts = {});

}  // namespace fempd::pd
