// One rank's share of the mesh for the parallel writers (VTU pieces, Exodus files):
// its owned nodes [first, owned_end) and the cells whose lower-left node it owns.
// Those cells reach one row (3D: one plane and a row) past the owned band, so the
// piece also carries the nodes [owned_end, last) owned by the next ranks, fetched
// from them (no gather to rank 0). They are duplicates of another piece's nodes: writers mark them.
#pragma once

#include <mpi.h>

#include <array>
#include <vector>

#include "model/model.hpp"
#include "output/node_fields.hpp"

namespace fempd {

struct NodePiece {
  int dim = 1;
  GO first = 0, owned_end = 0, last = 0;  // global node ids
  std::vector<double> x, y, z;  // z: 0 below 3D
  std::vector<int> is_pd;
  std::vector<double> damage;  // phi per node (kokkos_kernels/bond_state.hpp)
  // dim components per node, nodes first..last-1.
  std::vector<double> u, f, external, reaction, out_of_balance;
  std::vector<GO> cells;  // lower-left node of each cell

  // The vector fields in the order and under the names every writer uses.
  static constexpr int kFields = 5;
  static constexpr const char* kFieldNames[kFields] = {"displacement", "internal_force", "external_force",
                                                       "reaction", "out_of_balance"};
  std::array<const std::vector<double>*, kFields> fields() const {
    return {&u, &f, &external, &reaction, &out_of_balance};
  }
  std::array<std::vector<double>*, kFields> fields() { return {&u, &f, &external, &reaction, &out_of_balance}; }

  GO num_nodes() const { return last - first; }
  bool duplicate(GO local) const { return first + local >= owned_end; }
  // The cell's nodes as local indices, counter-clockwise from its lower-left node
  // (the order of VTK_QUAD and Exodus QUAD4; VTK_LINE and BAR2 in 1D); in 3D the
  // lower face so and then the upper one (VTK_HEXAHEDRON, Exodus HEX8). Returns the
  // count, cell_node_count().
  static constexpr int kMaxCellNodes = 8;
  int cell_node_count() const { return dim == 1 ? 2 : dim == 2 ? 4 : 8; }
  int cell_nodes(const GridDesc& grid, std::size_t cell, GO out[kMaxCellNodes]) const;
  // 1 where the cell is a finite element (some node is FEM), 0 where all are PD.
  int fem_element(const GridDesc& grid, std::size_t cell) const;
};

// Collective (`fields.fixed` is not read).
NodePiece make_node_piece(const Model& model, const NodeFields& fields, MPI_Comm comm);

}  // namespace fempd
