// Finite elements coarser than the grid (scene key regions.fem_coarsening: k).
//
// The grid's cells are grouped into blocks k cells a side (k x k in 2D, k x k x k in
// 3D, k in 1D) on a lattice anchored at the grid's first node. A block becomes one
// element (a bar, a bilinear quadrilateral, a trilinear hexahedron) when nothing in
// it needs the fine grid: every node of the block (its boundary included) is a FEM
// node farther than a row's reach from any PD node, no cell of it is cut out,
// and no node other than its corners is prescribed or loaded. Its other nodes are
// then tied to the corners with the block's shape functions: inside, on a face
// (bilinearly, 3D) and along an edge (linearly), also where the block meets a fine
// one, which keeps the field continuous there (the hanging nodes of a refined mesh).
// The fine elements under a block then hold exactly the block's field, and
// K_r = T^T K T is the coarse element's stiffness
// (docs/theory.md, "Coarse finite elements"). No PD row reaches a tied node or a
// coarse block's corner, so PD rows, the only rows a broken bond changes, are the
// same rows in K_r as in K.
#pragma once

#include <mpi.h>

#include <cstdint>

#include "linalg/node_ties.hpp"
#include "model/model.hpp"

namespace fempd {

// The ties of the owned nodes for blocks of k = scene.fem_coarsening cells a side
// (1D, 2D, 3D), given which owned dofs are prescribed (`fixed`) and loaded (`loads`
// non-zero). Collective: a block is coarse on every rank or on none.
NodeTies tie_coarse_cells(const Model& model, const Scene& scene, const DeviceView<const std::uint8_t*>& fixed,
                          const DeviceView<const double*>& loads, MPI_Comm comm);

// The margin between a coarse block and the nearest PD node: a row's reach, so that
// no PD row has a tied column or a coarse block's corner; with a PD region that grows
// (fracture.grow_pd), the growth margin too. The region grows where finite elements
// strain towards s0, and those must be fine elements: a coarse one's strain is the
// block's, smeared over k cells, and with the reach alone the centre crack's region
// grew late, its peak 1.3 % low and three steps early (0.03 % with the growth margin:
// docs/fracture.md, "A PD region that grows").
double coarsening_margin(const Model& model, const Scene& scene);

}  // namespace fempd
