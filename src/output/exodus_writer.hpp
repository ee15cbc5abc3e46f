// Exodus II results (docs/output.md): one file per rank, written by that rank from
// its NodePiece - fempd.e on one rank, fempd.e.N.r on N ranks (the Nemesis
// "spread" naming, which ParaView opens as one dataset). The mesh is written once;
// each step appends a time value and the nodal fields, so a load history is one
// file series. Element blocks: 1 "fem_elements" (cells with a FEM node), 2
// "pd_cells" (cells whose nodes are all PD: drawn, not elements of the model).
// Nodal variables: displacement_x/_y, internal_force_*, external_force_*,
// reaction_*, out_of_balance_*, region (1 PD), duplicate (1 on the next row that
// this file repeats from the next rank's; node_num_map holds global ids).
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

#include "output/node_piece.hpp"

namespace fempd {

class ExodusSeries {
 public:
  // Collective: creates every rank's file in dir and writes its mesh.
  ExodusSeries(const std::string& dir, const GridDesc& grid, const NodePiece& piece, MPI_Comm comm);
  ~ExodusSeries();  // closes without a collective (use close() to learn of errors)
  ExodusSeries(const ExodusSeries&) = delete;
  ExodusSeries& operator=(const ExodusSeries&) = delete;

  // Collective: appends step (time, fields of `piece`, which has the mesh's nodes).
  void write_step(double time, const NodePiece& piece);
  // Collective: closes the files; throws Error on every rank if any failed.
  void close();
  int steps() const { return steps_; }

  // The file names a run on `ranks` ranks writes, rank order.
  static std::vector<std::string> file_names(int ranks);

 private:
  MPI_Comm comm_;
  std::string path_;
  int exoid_ = -1;
  int steps_ = 0;
  int dim_ = 1;
  std::vector<GO> fem_cells_, pd_cells_;  // cell indices of the piece, per block
};

}  // namespace fempd
