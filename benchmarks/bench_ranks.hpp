// Timing on MPI ranks, shared by the benchmark executables that run on them
// (fempd_bench_assembly, fempd_bench_resolve); bench_timing.hpp stays free of MPI for
// the kernels' own benchmark.
#pragma once

#include <mpi.h>

#include "bench_timing.hpp"
#include "core/mpi_utils.hpp"

namespace fempd::bench {

// The slowest rank's time, all ranks starting together.
template <class F>
double timed(MPI_Comm comm, F&& f) {
  MPI_Barrier(comm);
  return max_over_ranks(timed_here(f), comm);
}

}  // namespace fempd::bench
