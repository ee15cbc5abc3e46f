// What the direct kernel tests computed, recorded for the comparison of builds
// (tests/kokkos_kernels/direct/compare_digests.py, run by scripts/kokkos_threads.sh):
// the Serial build's results against OpenMP and Threads at 1, 2 and 4 threads.
//   exact: a hash of the bytes - results each thread computes alone in a fixed
//          order (CSR arrays, ordered products, families, bond factors): promised
//          bit for bit whatever the thread count.
//   close: a value and a tolerance - reductions whose order of combination
//          depends on the schedule (compensated sums): equal to round-off.
// Nothing is written unless FEMPD_KERNEL_DIGEST names a file.
#pragma once

#include <cstdint>
#include <string>

#include "kokkos_kernels/kokkos_types.hpp"

namespace fempd::direct {

void record_exact_bytes(const std::string& name, const void* data, size_t bytes);

template <class View>
void record_exact(const std::string& name, const View& v) {
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  record_exact_bytes(name, h.data(), h.span() * sizeof(typename View::value_type));
}

// |a - b| <= tol * scale between builds; why says what reorders the value.
void record_close(const std::string& name, double value, double scale, double tol, const std::string& why);

// Writes the records to FEMPD_KERNEL_DIGEST (if set), one line each, in test order.
void write_digest();

}  // namespace fempd::direct
