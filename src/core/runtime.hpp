// Process-wide start-up and shut-down of MPI and Kokkos (via Tpetra's ScopeGuard).
#pragma once

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace fempd {

// Re-executes the program once with glibc's transparent-huge-page tunable
// (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) unless FEMPD_MALLOC_TUNING=0. Fresh pages
// are slow to fault in on these virtual machines (~0.4 GB/s); huge pages make large
// first writes several times faster (docs/benchmarks.md). Call first thing in main,
// before MPI starts; on failure the program simply carries on.
void use_huge_pages(char** argv);

// "fempd X (Trilinos 13.2.0, Kokkos 3.4.1 Serial, Open MPI v4.1.4 ...)": what this
// build runs on, for --version. Needs MPI initialised (Runtime).
std::string build_description(const std::string& fempd_version);

// Kokkos reads --help from the command line and prints its own options: the
// arguments Kokkos should see (fempd's --help and -h removed; --kokkos-help kept).
std::vector<char*> arguments_for_kokkos(int argc, char** argv);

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
