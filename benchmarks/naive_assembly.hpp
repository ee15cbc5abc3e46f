// The textbook Tpetra fill, for comparison only: insertGlobalValues row by row
// into a CrsMatrix with a row map, then fillComplete (which builds the column map,
// sorts, merges and makes the import). fempd never does this on its hot path.
#pragma once

#include <mpi.h>

#include "kokkos_kernels/coupled_csr.hpp"

namespace fempd::bench {

// Inserts every row of `rows` (global ids from its column layout); returns seconds.
double naive_insert_assembly(MPI_Comm comm, const CoupledRows& rows, int dim, long long num_nodes);

}  // namespace fempd::bench
