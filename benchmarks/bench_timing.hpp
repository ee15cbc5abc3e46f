// Timing helpers shared by the benchmark executables (fempd_bench_assembly on ranks,
// fempd_bench_kernels on threads): a clock, a fenced timer, the median of repeats.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

#include "kokkos_kernels/kokkos_types.hpp"

namespace fempd::bench {

inline double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Seconds f takes, its kernels finished (Kokkos::fence) - on this process.
template <class F>
double timed_here(F&& f) {
  Kokkos::fence();
  const double t0 = now();
  f();
  Kokkos::fence();
  return now() - t0;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace fempd::bench
