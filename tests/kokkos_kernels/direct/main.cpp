// The direct kernel tests' main: Kokkos alone (no MPI), so that the same tests run
// in the main build (Debian's Serial Kokkos) and against a threaded Kokkos
// (kokkos_kernels/standalone/). Kokkos takes its options first: --kokkos-threads=N.
#include <gtest/gtest.h>

#include <cstdio>

#include "digest.hpp"
#include "kokkos_kernels/kokkos_types.hpp"

int main(int argc, char** argv) {
  Kokkos::initialize(argc, argv);
  int status = 0;
  {
    ::testing::InitGoogleTest(&argc, argv);
    std::printf("direct kernel tests on %s, concurrency %d\n", fempd::ExecSpace::name(),
                int(fempd::ExecSpace().concurrency()));
    status = RUN_ALL_TESTS();
    if (status == 0) fempd::direct::write_digest();
  }
  Kokkos::finalize();
  return status;
}
