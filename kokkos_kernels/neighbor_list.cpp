#include "neighbor_list.hpp"

#include "moment_weights.hpp"
#include "offsets.hpp"
#include "streaming_alloc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace fempd::pd {

DeviceView<StencilEntry*> make_stencil(int dim, double m, PartialVolumeRule rule, bool moment) {
  const int R = stencil_radius(m);
  const int Rj = dim == 1 ? 0 : R;
  std::vector<Offset> offsets;
  for (int dj = -Rj; dj <= Rj; ++dj)
    for (int di = -R; di <= R; ++di) {
      const double beta = partial_volume(rule, dim, di, dj, m);
      if (beta > 0.0) offsets.push_back({di, dj, beta});
    }
  if (moment) apply_moment_weights(dim, m, offsets);
  std::vector<StencilEntry> entries;
  for (const Offset& o : offsets)
    entries.push_back({o.di, o.dj, std::sqrt(double(o.di) * o.di + double(o.dj) * o.dj), o.beta});
  DeviceView<StencilEntry*> view("fempd::pd::stencil", entries.size());
  auto host = Kokkos::create_mirror_view(view);
  for (size_t k = 0; k < entries.size(); ++k) host(k) = entries[k];
  Kokkos::deep_copy(view, host);
  return view;
}

size_t NeighborList::num_bonds() const {
  if (offsets.extent(0) == 0) return 0;
  size_t last = 0;
  Kokkos::deep_copy(last, Kokkos::subview(offsets, offsets.extent(0) - 1));
  return last;
}

NeighborList build_neighbor_list(const GridDesc& grid, GO n0, GO n_owned,
                                 const DeviceView<std::uint8_t*>& owned_is_pd,
                                 const DeviceView<StencilEntry*>& stencil, const NeighborList* recycle,
                                 const Cutouts& cutouts) {
  NeighborList list;
  list.offsets = DeviceView<size_t*>("fempd::pd::neighbor_offsets", n_owned + 1);
  auto offsets = list.offsets;
  const int nst = int(stencil.extent(0));
  // Nodes at least the stencil radius from every edge keep the whole stencil.
  int R = 0;
  {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stencil);
    for (size_t k = 0; k < h.extent(0); ++k) R = std::max({R, std::abs(h(k).di), std::abs(h(k).dj)});
  }
  const double reach = double(R) * grid.dx;
  const bool has_cutouts = !cutouts.empty();
  auto interior = KOKKOS_LAMBDA(GO i, GO j) {
    return i >= R && i < grid.nx - R && (grid.dim == 1 || (j >= R && j < grid.ny - R)) &&
           !(has_cutouts && cutouts.near(grid, grid.node(i, j), reach));
  };
  // A family member: inside the grid, and not cut off by a cut-out.
  auto member = KOKKOS_LAMBDA(GO g, GO ii, GO jj) {
    return grid.inside(ii, jj) && !(has_cutouts && cutouts.bond_cut(grid, g, grid.node(ii, jj)));
  };

  // Count: stencil offsets that land inside the grid.
  Kokkos::parallel_for(
      "fempd::pd::neighbor_count", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        size_t count = 0;
        if (owned_is_pd(n)) {
          const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g);
          if (interior(i, j)) {
            count = size_t(nst);
          } else {
            for (int s = 0; s < nst; ++s)
              if (member(g, i + stencil(s).di, j + stencil(s).dj)) ++count;
          }
        }
        offsets(n + 1) = count;
      });
  const size_t total = counts_to_offsets(offsets, "fempd::pd::neighbor_scan");

  list.neighbor = streaming_alloc<GO>("fempd::pd::neighbors", total, recycle ? recycle->neighbor : DeviceView<GO*>());
  list.stencil = streaming_alloc<int>("fempd::pd::neighbor_stencil", total, recycle ? recycle->stencil : DeviceView<int*>());
  auto neighbor = list.neighbor;
  auto which = list.stencil;
  // Fill, in stencil order (increasing global id).
  Kokkos::parallel_for(
      "fempd::pd::neighbor_fill", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        if (!owned_is_pd(n)) return;
        const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g);
        size_t q = offsets(n);
        if (interior(i, j)) {
          for (int s = 0; s < nst; ++s) {
            neighbor(q + s) = g + stencil(s).di + grid.nx * stencil(s).dj;
            which(q + s) = s;
          }
          return;
        }
        for (int s = 0; s < nst; ++s) {
          const GO ii = i + stencil(s).di, jj = j + stencil(s).dj;
          if (!member(g, ii, jj)) continue;
          neighbor(q) = grid.node(ii, jj);
          which(q) = s;
          ++q;
        }
      });
  return list;
}

}  // namespace fempd::pd
