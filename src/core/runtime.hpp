// Process-wide start-up and shut-down of MPI and Kokkos (via Tpetra's ScopeGuard).
#pragma once

#include <mpi.h>

#include <memory>

namespace fempd {

// Re-executes the program once with glibc's transparent-huge-page tunable
// (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) unless FEMPD_MALLOC_TUNING=0. Fresh pages
// are slow to fault in on these virtual machines (~0.4 GB/s); huge pages make large
// first writes several times faster (docs/benchmarks.md). Call first thing in main,
// before MPI starts; on failure the program simply carries on.
void use_huge_pages(char** argv);

class Runtime {
 public:
  Runtime(int* argc, char*** argv);
  ~Runtime();
  MPI_Comm comm() const { return MPI_COMM_WORLD; }
  // A duplicate of comm() used only to agree on errors at exit (core/collective.hpp).
  MPI_Comm error_comm() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fempd
