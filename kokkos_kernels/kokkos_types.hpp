// Execution/memory spaces and index types shared by every fempd kernel.
//
// Kernels are written against Kokkos' default execution space. Debian's Trilinos
// only enables Serial; a Trilinos built with OpenMP or CUDA runs the same code.
// The ordinals match Tpetra's defaults in this build (LO = int, GO = long long)
// so that CSR arrays produced here are handed to Tpetra without copies.
#pragma once

#include <Kokkos_Core.hpp>

#include <cstddef>
#include <cstdint>

namespace fempd {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
using Device = Kokkos::Device<ExecSpace, MemSpace>;

using LO = int;        // local (per-rank) index
using GO = long long;  // global node / dof index

template <class T>
using DeviceView = Kokkos::View<T, Device>;

using RangePolicy = Kokkos::RangePolicy<ExecSpace>;

// Largest spatial dimension fempd handles; small fixed arrays in kernels use it.
inline constexpr int kMaxDim = 3;

}  // namespace fempd
