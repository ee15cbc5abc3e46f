// ParaView output for small runs: fempd.pvtu and one binary (raw appended) VTU
// piece per rank, each written by its own rank from its NodePiece. Point data:
// region, vtkGhostType (the duplicated next row), displacement, internal force K u,
// external force, reaction, out-of-balance force; cell data: fem_element.
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

#include "output/node_piece.hpp"

namespace fempd {

// fempd.pvtu, then fempd_R.vtu for R = 0 .. ranks - 1.
std::vector<std::string> vtu_file_names(int ranks);

// Collective; every rank throws the same Error if any piece cannot be written.
void write_vtu(const GridDesc& grid, const NodePiece& piece, const std::string& dir, MPI_Comm comm);

}  // namespace fempd
