// A device View copied into a std::vector on the host (for writers and gathers).
#pragma once

#include <vector>

#include "kokkos_types.hpp"

namespace fempd {

template <class T>
std::vector<T> to_host_vector(const DeviceView<const T*>& v) {
  std::vector<T> out(v.extent(0));
  if (!out.empty()) {
    Kokkos::View<T*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged> h(out.data(), out.size());
    Kokkos::deep_copy(h, v);
  }
  return out;
}

}  // namespace fempd
