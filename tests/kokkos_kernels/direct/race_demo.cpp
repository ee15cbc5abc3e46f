// A kernel that races on purpose: every iteration adds into one of four bins with
// a plain +=, no atomic. scripts/kokkos_threads.sh runs it under ThreadSanitizer
// and requires a data-race report, so that the race check of the real kernels is
// known to be able to fail. Not a test of fempd's code; never linked into it.
#include <cstdio>

#include "kokkos_kernels/kokkos_types.hpp"

int main(int argc, char** argv) {
  Kokkos::initialize(argc, argv);
  {
    fempd::DeviceView<long*> bins("race_demo::bins", 4);
    Kokkos::parallel_for(
        "race_demo::scatter", fempd::RangePolicy(0, 100000), KOKKOS_LAMBDA(const long k) { bins(k % 4) += 1; });
    long total = 0;
    Kokkos::parallel_reduce(
        "race_demo::total", fempd::RangePolicy(0, 4), KOKKOS_LAMBDA(const long b, long& t) { t += bins(b); }, total);
    std::printf("race_demo: %ld of 100000 increments kept on %s\n", total, fempd::ExecSpace::name());
  }
  Kokkos::finalize();
  return 0;
}
