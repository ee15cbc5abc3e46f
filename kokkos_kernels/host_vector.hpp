// Small arrays between std::vector on the host and device Views: for writers and
// gathers (src/output/), for the model's boxes, scales and cracks (src/model/), and for
// the kernel tests' references (tests/kokkos_kernels/direct/).
#pragma once

#include <string>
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

template <class T>
std::vector<T> to_host_vector(const DeviceView<T*>& v) {
  return to_host_vector<T>(DeviceView<const T*>(v));
}

template <class T>
DeviceView<T*> to_device(const std::string& label, const std::vector<T>& values) {
  DeviceView<T*> view(label, values.size());
  auto host = Kokkos::create_mirror_view(view);
  for (size_t k = 0; k < values.size(); ++k) host(k) = values[k];
  Kokkos::deep_copy(view, host);
  return view;
}

}  // namespace fempd
