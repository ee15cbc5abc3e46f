// Process-wide start-up and shut-down of MPI and Kokkos (via Tpetra's ScopeGuard).
#pragma once

#include <mpi.h>

#include <memory>

namespace fempd {

class Runtime {
 public:
  Runtime(int* argc, char*** argv);
  ~Runtime();
  MPI_Comm comm() const { return MPI_COMM_WORLD; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fempd
