// What a scene will take before anything is allocated (docs/stability.md,
// "Adversarial use"): a run that cannot fit is refused with its numbers instead of
// dying in an allocation (or the kernel's out-of-memory killer) half-way.
// Counts are upper bounds (every PD node with a complete family); bytes follow the
// arrays fempd and Trilinos hold at the peak (docs/benchmarks.md, memory study).
#pragma once

#include <mpi.h>

#include <string>

#include "scene/scene.hpp"

namespace fempd {

struct ResourceEstimate {
  long long nodes = 0, pd_nodes = 0, dofs = 0, bonds = 0, nnz = 0;
  double bytes_per_rank = 0;  // the largest rank other than 0
  double bytes_rank0 = 0;     // rank 0 also gathers node results (and a direct solve)
  double bytes_host = 0;      // all ranks on this machine together
  double available = 0;       // this machine's memory available to the run
  std::string summary() const;  // one line for `validate` and for messages
};

// Bytes of memory available on this machine: MemAvailable of /proc/meminfo, or the
// cgroup limit if lower; FEMPD_MEMORY_LIMIT_MB (megabytes) overrides both.
double available_memory_bytes();

// The estimate for this scene on comm's ranks (collective: sums the ranks that
// share this machine). `writes_nodes`: results are gathered to rank 0 for files.
ResourceEstimate estimate_resources(const Scene& scene, MPI_Comm comm, bool writes_nodes);

// Throws Error on every rank when the ranks of some machine would need more than
// kMemoryFraction of its available memory.
inline constexpr double kMemoryFraction = 0.9;
void require_resources(const ResourceEstimate& estimate, MPI_Comm comm);

}  // namespace fempd
