#include "neighbor_list.hpp"

#include "kernel_error.hpp"
#include "moment_weights.hpp"
#include "offsets.hpp"
#include "streaming_alloc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace fempd::pd {

DeviceView<StencilEntry*> make_stencil(int dim, double m, PartialVolumeRule rule, bool moment) {
  if (!partial_volume_rule_available(rule, dim))
    throw KernelError("partial-volume rule " + std::to_string(int(rule)) + " has no " + std::to_string(dim) +
                      "D form");
  const int R = stencil_radius(m);
  const int Rj = dim == 1 ? 0 : R, Rk = dim == 3 ? R : 0;
  std::vector<Offset> offsets;
  for (int dk = -Rk; dk <= Rk; ++dk)
    for (int dj = -Rj; dj <= Rj; ++dj)
      for (int di = -R; di <= R; ++di) {
        const double beta = partial_volume(rule, dim, di, dj, m, dk);
        if (beta > 0.0) offsets.push_back({di, dj, beta, dk});
      }
  if (moment) apply_moment_weights(dim, m, offsets);
  std::vector<StencilEntry> entries;
  for (const Offset& o : offsets)
    entries.push_back({o.di, o.dj, std::sqrt(double(o.di) * o.di + double(o.dj) * o.dj + double(o.dk) * o.dk), o.beta,
                       o.dk});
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
  // Nodes at least the stencil radius from every edge keep the whole stencil, each
  // bond at the global-id distance of its offset (gid_offset).
  int R = 0;
  DeviceView<GO*> gid_offset("fempd::pd::stencil_gid_offset", size_t(nst));
  {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stencil);
    auto hg = Kokkos::create_mirror_view(gid_offset);
    for (size_t k = 0; k < h.extent(0); ++k) {
      R = std::max({R, std::abs(h(k).di), std::abs(h(k).dj), std::abs(h(k).dk)});
      hg(k) = grid.offset(h(k).di, h(k).dj, h(k).dk);
    }
    Kokkos::deep_copy(gid_offset, hg);
  }
  const double reach = double(R) * grid.dx;
  const bool has_cutouts = !cutouts.empty();
  const bool three = grid.dim == 3;
  auto interior = KOKKOS_LAMBDA(GO g) {
    const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
    return i >= R && i < grid.nx - R && (grid.dim == 1 || (j >= R && j < grid.ny - R)) &&
           (!three || (k >= R && k < grid.nz - R)) && !(has_cutouts && cutouts.near(grid, g, reach));
  };
  // The family member of node g at stencil entry s, or -1: inside the grid, and not
  // cut off by a cut-out.
  auto member = KOKKOS_LAMBDA(GO g, int s) {
    const GO ii = grid.ix(g) + stencil(s).di, jj = grid.iy(g) + stencil(s).dj;
    GO col = -1;
    if (three) {
      const GO kk = grid.iz(g) + stencil(s).dk;
      if (!grid.inside(ii, jj, kk)) return GO(-1);
      col = grid.node(ii, jj, kk);
    } else {
      if (!grid.inside(ii, jj)) return GO(-1);
      col = grid.node(ii, jj);
    }
    return has_cutouts && cutouts.bond_cut(grid, g, col) ? GO(-1) : col;
  };
  // Count: stencil offsets that land inside the grid.
  Kokkos::parallel_for(
      "fempd::pd::neighbor_count", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        size_t count = 0;
        if (owned_is_pd(n)) {
          const GO g = n0 + n;
          if (interior(g)) {
            count = size_t(nst);
          } else {
            for (int s = 0; s < nst; ++s)
              if (member(g, s) >= 0) ++count;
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
        const GO g = n0 + n;
        size_t q = offsets(n);
        if (interior(g)) {
          for (int s = 0; s < nst; ++s) {
            neighbor(q + s) = g + gid_offset(s);
            which(q + s) = s;
          }
          return;
        }
        for (int s = 0; s < nst; ++s) {
          const GO col = member(g, s);
          if (col < 0) continue;
          neighbor(q) = col;
          which(q) = s;
          ++q;
        }
      });
  return list;
}

}  // namespace fempd::pd
