// Allocation of large arrays that kernels fill once, front to back.
//
// On the virtual machines fempd runs on, the first write into fresh 4 KiB pages
// runs at ~0.4 GB/s: a cold 1.4 GB matrix costs seconds in page faults alone.
// Transparent huge pages (madvise mode here) cut that by an order of magnitude,
// so large host allocations ask for them. `recycle` reuses a previous array of the
// same length instead (repeated assemblies of one problem touch no new pages).
#pragma once

#include <string>

#include "kokkos_types.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fempd {

template <class T>
DeviceView<T*> streaming_alloc(const std::string& label, size_t n, const DeviceView<T*>& recycle = {}) {
  if (recycle.extent(0) == n && n > 0) return recycle;
  DeviceView<T*> v(Kokkos::view_alloc(label, Kokkos::WithoutInitializing), n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if constexpr (std::is_same_v<MemSpace, Kokkos::HostSpace>) {
    const size_t page = 2u << 20;  // 2 MiB
    const size_t bytes = n * sizeof(T);
    if (bytes >= 4 * page) {
      // Advise the 2 MiB-aligned interior of the block, before anything touches it.
      const auto start = (reinterpret_cast<uintptr_t>(v.data()) + page - 1) & ~(uintptr_t(page) - 1);
      const auto end = (reinterpret_cast<uintptr_t>(v.data()) + bytes) & ~(uintptr_t(page) - 1);
      if (end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
    }
  }
#endif
  return v;
}

}  // namespace fempd
