#include "bond_state.hpp"

namespace fempd::pd {

DeviceView<double*> bond_factors(const GridDesc& grid, GO n0, const NeighborList& list,
                                 const MaterialZones& zones, double reach,
                                 const DeviceView<CrackSegment*>& cracks, bool stateful) {
  if (!stateful && zones.empty() && cracks.extent(0) == 0) return {};
  const size_t n_bonds = list.neighbor.extent(0);
  DeviceView<double*> factor(Kokkos::view_alloc(Kokkos::WithoutInitializing, "fempd::pd::bond_factor"), n_bonds);
  const auto off = list.offsets;
  const auto nbr = list.neighbor;
  const GO n_owned = GO(off.extent(0)) - 1;
  const bool zoned = !zones.empty();
  Kokkos::parallel_for(
      "fempd::pd::bond_factors", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        const double xa = grid.x(g), ya = grid.y(g);
        // One zone test per row spares the bulk of a zoned grid per-bond clipping;
        // the values are those the row traversal computed per bond before factors.
        const double row_s = zoned ? zones.row_scale(grid, g, reach) : 1.0;
        for (size_t q = off(n); q < off(n + 1); ++q) {
          const GO col = nbr(q);
          double s = row_s >= 0.0 ? row_s : zones.bond_scale(grid, g, col);
          for (size_t k = 0; k < cracks.extent(0); ++k)
            if (bond_crosses(cracks(k), xa, ya, grid.x(col), grid.y(col))) s = 0.0;
          factor(q) = s;
        }
      });
  return factor;
}

DeviceView<double*> node_damage(const NeighborList& list, const DeviceView<StencilEntry*>& stencil) {
  const auto off = list.offsets;
  const GO n_owned = GO(off.extent(0)) - 1;
  DeviceView<double*> phi("fempd::pd::damage", n_owned);
  if (list.factor.extent(0) == 0) return phi;
  const auto factor = list.factor;
  const auto which = list.stencil;
  Kokkos::parallel_for(
      "fempd::pd::node_damage", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        double all = 0.0, intact = 0.0;
        for (size_t q = off(n); q < off(n + 1); ++q) {
          const double w = stencil(which(q)).beta;  // V is the same for every node
          all += w;
          if (factor(q) != 0.0) intact += w;
        }
        phi(n) = all > 0.0 ? 1.0 - intact / all : 0.0;
      });
  return phi;
}

namespace {
struct BrokenMeasure : DoubleDoubleReduceBase {
  DeviceView<double*> factor;
  DeviceView<int*> which;
  DeviceView<StencilEntry*> stencil;
  KOKKOS_INLINE_FUNCTION void operator()(const size_t q, value_type& acc) const {
    if (factor(q) == 0.0) acc.add(stencil(which(q)).s * stencil(which(q)).beta);
  }
};
}  // namespace

DoubleDouble broken_bond_measure(const NeighborList& list, const DeviceView<StencilEntry*>& stencil) {
  DoubleDouble sum;
  if (list.factor.extent(0) == 0) return sum;
  BrokenMeasure f;
  f.factor = list.factor;
  f.which = list.stencil;
  f.stencil = stencil;
  Kokkos::parallel_reduce("fempd::pd::broken_bond_measure", RangePolicy(0, list.factor.extent(0)), f, sum);
  return sum;
}

double cut_crossing_sum(const DeviceView<StencilEntry*>& stencil, int dim) {
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stencil);
  double sum = 0.0;
  for (size_t k = 0; k < h.extent(0); ++k) {
    const int across = dim == 1 ? h(k).di : dim == 2 ? h(k).dj : h(k).dk;
    if (across > 0) sum += double(across) * h(k).s * h(k).beta;
  }
  return sum;
}

double cut_bond_measure(const DeviceView<StencilEntry*>& stencil, int dim, double dx) {
  return 2.0 * cut_crossing_sum(stencil, dim) / (dim == 1 ? 1.0 : dim == 2 ? dx : dx * dx);
}

long long carry_bond_factors(const NeighborList& from, const NeighborList& to) {
  if (from.factor.extent(0) == 0) return 0;  // every bond intact in one material
  return carry_bond_values(from, to, from.factor, to.factor);
}

long long carry_bond_values(const NeighborList& from, const NeighborList& to,
                            const DeviceView<const double*>& from_values, const DeviceView<double*>& to_values) {
  const auto off_a = from.offsets, off_b = to.offsets;
  const auto nbr_a = from.neighbor, nbr_b = to.neighbor;
  const auto fa = from_values;
  const auto fb = to_values;
  long long differ = 0;
  Kokkos::parallel_reduce(
      "fempd::pd::carry_bond_values", RangePolicy(0, GO(off_a.extent(0)) - 1),
      KOKKOS_LAMBDA(const GO n, long long& bad) {
        const size_t a0 = off_a(n), len = off_a(n + 1) - a0, b0 = off_b(n);
        if (len == 0) return;
        if (off_b(n + 1) - b0 != len) {
          ++bad;
          return;
        }
        for (size_t k = 0; k < len; ++k)
          if (nbr_a(a0 + k) != nbr_b(b0 + k)) {
            ++bad;
            return;
          }
        for (size_t k = 0; k < len; ++k) fb(b0 + k) = fa(a0 + k);
      },
      differ);
  return differ;
}

BondWindow make_bond_window(GO lo, GO hi, int width) {
  BondWindow w;
  w.lo = lo;
  w.hi = hi;
  w.width = width;
  w.factor = DeviceView<double*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "fempd::pd::bond_window"),
                                 size_t(hi - lo) * size_t(width));
  Kokkos::deep_copy(w.factor, 1.0);
  return w;
}

void cut_bonds_in_window(const BondWindow& window, const GridDesc& grid, const DeviceView<StencilEntry*>& stencil,
                         double reach, const Cutouts& cutouts) {
  if (cutouts.empty() || window.empty()) return;
  const BondWindow w = window;
  const int n_off = int(stencil.extent(0));
  Kokkos::parallel_for(
      "fempd::pd::cut_bonds_in_window", RangePolicy(0, w.hi - w.lo), KOKKOS_LAMBDA(const GO q) {
        const GO g = w.lo + q, i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
        if (!cutouts.near(grid, g, reach)) return;
        for (int s = 0; s < n_off; ++s) {
          const GO ii = i + stencil(s).di, jj = j + stencil(s).dj, kk = k + stencil(s).dk;
          if (grid.inside(ii, jj, kk) && cutouts.bond_cut(grid, g, grid.node(ii, jj, kk))) w.factor(q * w.width + s) = 0.0;
        }
      });
}

void copy_owned_bonds(const NeighborList& list, GO n0, const BondWindow& window) {
  const auto off = list.offsets;
  const auto factor = list.factor;
  const auto which = list.stencil;
  const GO n_owned = GO(off.extent(0)) - 1;
  if (factor.extent(0) == 0 || n_owned == 0) return;
  const BondWindow w = window;
  Kokkos::parallel_for(
      "fempd::pd::copy_owned_bonds", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        if (!w.holds(g)) return;
        for (size_t q = off(n); q < off(n + 1); ++q) w.factor((g - w.lo) * w.width + which(q)) = factor(q);
      });
}

}  // namespace fempd::pd
