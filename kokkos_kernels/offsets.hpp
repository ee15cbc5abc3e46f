// The "scan" of count -> scan -> fill: turns per-item counts into CSR offsets.
#pragma once

#include <string>

#include "kokkos_types.hpp"

namespace fempd {

// offsets has n + 1 entries with offsets(0) = 0 and offsets(k + 1) = count of item
// k; afterwards offsets(k) is where item k starts. Returns the total.
inline size_t counts_to_offsets(const DeviceView<size_t*>& offsets, const std::string& label) {
  const GO n = GO(offsets.extent(0));
  Kokkos::parallel_scan(
      label, RangePolicy(0, n), KOKKOS_LAMBDA(const GO k, size_t& partial, const bool final) {
        partial += offsets(k);
        if (final) offsets(k) = partial;
      });
  size_t total = 0;
  Kokkos::deep_copy(total, Kokkos::subview(offsets, n - 1));
  return total;
}

}  // namespace fempd
