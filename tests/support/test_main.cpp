// GoogleTest main for MPI tests: MPI and Kokkos start once; only rank 0 prints.
// A failure on any rank makes that rank exit non-zero, so mpirun fails too.
#include <gtest/gtest.h>

#include "core/mpi_utils.hpp"
#include "core/runtime.hpp"

int main(int argc, char** argv) {
  fempd::Runtime runtime(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (fempd::mpi_rank(MPI_COMM_WORLD) != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
