// Finite elements coarser than the grid (scene key regions.fem_coarsening: k).
//
// The grid's cells are grouped into k x k blocks on a lattice anchored at the grid's
// first node. A block becomes one bilinear element when nothing in it needs the
// fine grid: every node of the block (edges included) is a FEM node farther than a
// row's reach from any PD node, no cell of it is cut out,
// and no node other than its four corners is prescribed or loaded. Its other nodes
// are then tied to the corners: bilinearly inside, linearly along an edge (also the
// edge it shares with a fine block, which keeps the field continuous there: the
// hanging nodes of a refined mesh). The fine elements under a block then hold exactly
// the block's bilinear field, and K_r = T^T K T is the coarse element's stiffness
// (docs/theory.md, "Coarse finite elements"). No PD row reaches a tied node or a
// coarse block's corner, so PD rows, the only rows a broken bond changes, are the
// same rows in K_r as in K.
#pragma once

#include <mpi.h>

#include <cstdint>

#include "linalg/node_ties.hpp"
#include "model/model.hpp"

namespace fempd {

// The ties of the owned nodes for blocks of k x k cells (2D; k >= 2), given which
// owned dofs are prescribed (`fixed`) and loaded (`loads` non-zero). Collective: a
// block is coarse on every rank or on none.
NodeTies tie_coarse_cells(const Model& model, const DeviceView<const std::uint8_t*>& fixed,
                          const DeviceView<const double*>& loads, int k, MPI_Comm comm);

// The margin between a coarse block and the nearest PD node: a row's reach, so that
// no PD row has a tied column or a coarse block's corner.
inline double coarsening_margin(const Model& model) { return model.row_reach(); }

}  // namespace fempd
