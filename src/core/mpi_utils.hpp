// Thin MPI helpers used by the library (communicators are always passed in).
#pragma once

#include <mpi.h>

#include <vector>

#include "kokkos_kernels/compensated_sum.hpp"

namespace fempd {

inline int mpi_rank(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}
inline int mpi_size(MPI_Comm comm) {
  int s = 1;
  MPI_Comm_size(comm, &s);
  return s;
}
inline double max_over_ranks(double v, MPI_Comm comm) {
  double out = v;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm);
  return out;
}
inline double min_over_ranks(double v, MPI_Comm comm) {
  double out = v;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MIN, comm);
  return out;
}
inline long long sum_over_ranks(long long v, MPI_Comm comm) {
  long long out = v;
  MPI_Allreduce(&v, &out, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return out;
}
// A double would silently become a count above; its sum depends on the rank count
// unless compensated (compensated_sum_over_ranks), so it is asked for by name.
long long sum_over_ranks(double v, MPI_Comm comm) = delete;
inline double plain_sum_over_ranks(double v, MPI_Comm comm) {
  double out = v;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_SUM, comm);
  return out;
}

// Rank-count independent global sum: every rank's double-double partial is
// gathered and added in rank order in double-double arithmetic.
inline double compensated_sum_over_ranks(const DoubleDouble& local, MPI_Comm comm) {
  const int size = mpi_size(comm);
  double mine[2] = {local.hi, local.lo};
  std::vector<double> all(2 * size);
  MPI_Allgather(mine, 2, MPI_DOUBLE, all.data(), 2, MPI_DOUBLE, comm);
  DoubleDouble total;
  for (int r = 0; r < size; ++r) total.add(DoubleDouble{all[2 * r], all[2 * r + 1]});
  return total.value();
}

// Contiguous block partition of n items: rank r owns [first, first + count).
struct BlockRange {
  long long first = 0, count = 0;
};
inline BlockRange block_partition(long long n, int rank, int size) {
  const long long base = n / size, extra = n % size;
  BlockRange r;
  r.count = base + (rank < extra ? 1 : 0);
  r.first = rank * base + (rank < extra ? rank : extra);
  return r;
}

// The rank whose block_partition range holds item g (0 <= g < n).
inline int block_owner(long long n, long long g, int size) {
  const long long base = n / size, extra = n % size;
  const long long long_part = extra * (base + 1);  // the first `extra` ranks own base + 1
  return int(g < long_part ? g / (base + 1) : extra + (g - long_part) / base);
}

}  // namespace fempd
