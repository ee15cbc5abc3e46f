#include "column_layout.hpp"

#include <algorithm>

namespace fempd {

ColumnLayout make_column_window(GO n0, GO n_owned, GO num_nodes, GO reach) {
  ColumnLayout L;
  L.n0 = n0;
  L.n_owned = n_owned;
  L.lo = std::max<GO>(0, n0 - reach);
  L.hi = std::min<GO>(num_nodes, n0 + n_owned + reach);
  L.marks = DeviceView<int*>("fempd::column_marks", L.hi - L.lo);
  L.window_local = DeviceView<LO*>(
      Kokkos::view_alloc("fempd::column_window", Kokkos::WithoutInitializing), L.hi - L.lo);
  return L;
}

void finalize_column_layout(ColumnLayout& L) {
  auto window = L.window_local;
  auto marks = L.marks;
  const GO lo = L.lo, n0 = L.n0, n1 = L.n0 + L.n_owned, n_owned = L.n_owned;
  const GO width = L.hi - L.lo;
  // Marked ghosts get n_owned + (number of marked ghosts before them); the owned
  // range maps to g - n0; unmarked nodes to -1.
  GO num_ghosts = 0;
  Kokkos::parallel_scan(
      "fempd::column_number", RangePolicy(0, width),
      KOKKOS_LAMBDA(const GO k, GO& partial, const bool final) {
        const GO g = lo + k;
        const bool owned = g >= n0 && g < n1;
        const bool ghost = !owned && marks(k) != 0;
        if (final) window(k) = owned ? LO(g - n0) : (ghost ? LO(n_owned + partial) : -1);
        if (ghost) ++partial;
      },
      num_ghosts);
  L.ghosts = DeviceView<GO*>("fempd::column_ghosts", num_ghosts);
  auto ghosts = L.ghosts;
  Kokkos::parallel_for(
      "fempd::column_ghost_ids", RangePolicy(0, width), KOKKOS_LAMBDA(const GO k) {
        const LO l = window(k);
        if (l >= LO(n_owned)) ghosts(l - n_owned) = lo + k;
      });
  L.marks = DeviceView<int*>();  // release
}

}  // namespace fempd
