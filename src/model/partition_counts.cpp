#include "model/partition_counts.hpp"

#include <set>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/host_vector.hpp"

namespace fempd {

PartitionCounts count_partition(const ColumnLayout& columns, GO num_nodes, MPI_Comm comm) {
  const int size = mpi_size(comm);
  const std::vector<GO> ghosts = to_host_vector(columns.ghosts);
  std::set<int> from;
  for (GO g : ghosts) from.insert(block_owner(num_nodes, g, size));
  const long long mine[2] = {columns.n_owned, (long long)ghosts.size()};
  std::vector<long long> all(2 * size_t(size));
  MPI_Allgather(mine, 2, MPI_LONG_LONG, all.data(), 2, MPI_LONG_LONG, comm);
  PartitionCounts out;
  out.neighbours.resize(size_t(size));
  const int n_from = int(from.size());
  MPI_Allgather(&n_from, 1, MPI_INT, out.neighbours.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) out.owned.push_back(all[2 * size_t(r)]), out.ghosts.push_back(all[2 * size_t(r) + 1]);
  return out;
}

}  // namespace fempd
