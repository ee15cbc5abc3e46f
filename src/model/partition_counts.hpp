// The partition's counts for the summary (src/results/partition_counts.hpp): fempd
// splits the grid's nodes in contiguous ranges of node ids (block_partition,
// src/core/mpi_utils.hpp), bands of rows in 2D and of planes in 3D, and each rank's
// rows read the ghost nodes of its column layout. Collective.
#pragma once

#include <mpi.h>

#include "kokkos_kernels/column_layout.hpp"
#include "results/partition_counts.hpp"

namespace fempd {

PartitionCounts count_partition(const ColumnLayout& columns, GO num_nodes, MPI_Comm comm);

}  // namespace fempd
