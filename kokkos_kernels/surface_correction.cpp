#include "surface_correction.hpp"

namespace fempd::pd {

namespace {

// The fraction of the 2^dim cells around node g that are in the body: on the grid
// and not cut (the walk node_is_removed makes, cutouts.hpp).
KOKKOS_INLINE_FUNCTION double cell_fraction(const GridDesc& grid, const Cutouts& cutouts, GO g) {
  int in = 0;
  for_each_cell_around(grid, g, [&](GO ci, GO cj, GO ck) {
    in += cutouts.count() == 0 || !cutouts.cell_cut(grid, ci, cj, ck);
  });
  return double(in) / double(1 << grid.dim);
}

// sum_j w_j beta (n_a)^4 |xi| / dx over the offsets `weight` gives a w_j > 0, per axis
// (the stencil on the device, or its host copy for the bulk's sums).
template <class Stencil, class Weight>
KOKKOS_INLINE_FUNCTION void energy_moments(const Stencil& stencil, int dim, Weight&& weight, double D[3]) {
  D[0] = D[1] = D[2] = 0.0;
  for (size_t s = 0; s < stencil.extent(0); ++s) {
    const StencilEntry e = stencil(s);
    const double w = weight(e);
    if (w == 0.0) continue;
    const double d[3] = {double(e.di), double(e.dj), double(e.dk)};
    for (int x = 0; x < dim; ++x) {
      const double n2 = d[x] * d[x] / (e.s * e.s);
      D[x] += w * e.beta * n2 * n2 * e.s;
    }
  }
}

}  // namespace

SurfaceFactors surface_factors(const GridDesc& grid, const DeviceView<StencilEntry*>& stencil, const Cutouts& cutouts,
                               GO lo, GO hi) {
  SurfaceFactors out;
  out.lo = lo;
  out.g = DeviceView<double**>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "fempd::pd::surface_factors"),
                               size_t(hi - lo), 4);
  const int dim = grid.dim;
  GO R = 0;  // the farthest offset component
  double bulk[3];  // the whole stencil's sums
  {
    auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stencil);
    for (size_t s = 0; s < host.extent(0); ++s) {
      const GO c[3] = {GO(host(s).di), GO(host(s).dj), GO(host(s).dk)};
      for (GO v : c) R = v > R ? v : (-v > R ? -v : R);
    }
    energy_moments(host, dim, [](const StencilEntry&) { return 1.0; }, bulk);
  }
  const double reach = double(R) * grid.dx;
  const auto g = out.g;
  Kokkos::parallel_for(
      "fempd::pd::surface_factors", RangePolicy(0, hi - lo), KOKKOS_LAMBDA(const GO q) {
        const GO node = lo + q, i = grid.ix(node), j = grid.iy(node), k = grid.iz(node);
        const GO at[3] = {i, j, k}, n[3] = {grid.nx, grid.ny, grid.nz};
        bool whole = cutouts.count() == 0 || !cutouts.near(grid, node, reach);
        // Whole: every partner on the grid and off its faces (a partner on a face is a
        // part of a cell, w < 1).
        for (int x = 0; x < dim; ++x) whole = whole && at[x] > R && at[x] + R + 1 < n[x];
        if (whole) {
          for (int x = 0; x < 4; ++x) g(q, x) = 1.0;
          return;
        }
        g(q, 3) = cell_fraction(grid, cutouts, node);
        double D[3];
        energy_moments(
            stencil, dim,
            [&](const StencilEntry& e) {
              const GO ii = i + e.di, jj = j + e.dj, kk = k + e.dk;
              if (!grid.inside(ii, jj, kk)) return 0.0;
              const GO partner = grid.node(ii, jj, kk);
              if (cutouts.count() > 0 && cutouts.bond_cut(grid, node, partner)) return 0.0;
              return cell_fraction(grid, cutouts, partner);
            },
            D);
        // An axis along which the node has no bond (or a removed node, none at all):
        // no bond of it reads the factor.
        for (int x = 0; x < 3; ++x) g(q, x) = x < dim && D[x] > 0.0 ? bulk[x] / D[x] : 1.0;
      });
  return out;
}

void apply_surface_factors(const GridDesc& grid, GO n0, const NeighborList& list,
                           const DeviceView<StencilEntry*>& stencil, const SurfaceFactors& factors) {
  const auto off = list.offsets;
  const auto nbr = list.neighbor;
  const auto which = list.stencil;
  const auto factor = list.factor;
  const SurfaceFactors s = factors;
  const GO n_owned = GO(off.extent(0)) - 1;
  if (n_owned <= 0 || factor.extent(0) == 0) return;
  Kokkos::parallel_for(
      "fempd::pd::apply_surface_factors", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        for (size_t q = off(n); q < off(n + 1); ++q) factor(q) *= s.bond(grid, n0 + n, nbr(q), stencil(which(q)));
      });
}

}  // namespace fempd::pd
