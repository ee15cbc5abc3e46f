#include "bond_softening.hpp"

namespace fempd::pd {

BondHistory make_bond_history(NeighborList& families) {
  const size_t n = families.num_bonds();
  if (families.factor.extent(0) != n) {
    families.factor = DeviceView<double*>("fempd::pd::bond_factor", n);
    Kokkos::deep_copy(families.factor, 1.0);
  }
  BondHistory h;
  h.kappa = DeviceView<double*>("fempd::pd::bond_kappa", n);  // zeros: no stretch yet
  h.base = DeviceView<double*>("fempd::pd::bond_base_factor", n);
  Kokkos::deep_copy(h.base, families.factor);
  return h;
}

BondHistory carry_bond_history(const NeighborList& from, const BondHistory& history, NeighborList& to) {
  BondHistory h = make_bond_history(to);
  carry_bond_values(from, to, history.kappa, h.kappa);
  carry_bond_values(from, to, history.base, h.base);
  return h;
}

SofteningCounts set_softening_factors(const StretchInput& in, const SofteningLaw& law, const BondHistory& history,
                                      SofteningFactor what) {
  const GO n_owned = GO(in.families.offsets.extent(0)) - 1;
  const auto fam = in.families;
  const auto factor = fam.factor, kappa = history.kappa, base = history.base;
  const GridDesc grid = in.grid;
  const auto stencil = in.stencil;
  const auto columns = in.columns;
  const auto regions = in.regions;
  const auto u_col = in.u_col;
  const GO n0 = in.n0;
  long long softening = 0, broken = 0;
  Kokkos::parallel_reduce(
      "fempd::pd::softening_factors", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, long long& soft, long long& gone) {
        const LO own = columns.local(n0 + n);
        for (size_t q = fam.offsets(n); q < fam.offsets(n + 1); ++q) {
          if (base(q) == 0.0 || !regions.is_pd(fam.neighbor(q))) continue;
          const StencilEntry& e = stencil(fam.stencil(q));
          const double r = e.s * grid.dx;
          const double s = bond_stretch(grid, u_col, own, columns.local(fam.neighbor(q)), e, r);
          const double k = what == SofteningFactor::History ? kappa(q) : kappa(q) > s ? kappa(q) : s;
          if (what == SofteningFactor::Tangent) {
            factor(q) = base(q) * law.tangent(s, kappa(q));
          } else {
            if (what == SofteningFactor::Commit) {
              if (kappa(q) < law.s_final && k >= law.s_final) ++gone;
              kappa(q) = k;
            } else if (k >= law.s_final) {
              ++gone;
            }
            factor(q) = base(q) * law.secant(k);
          }
          if (k > law.s_peak && k < law.s_final) ++soft;
        }
      },
      softening, broken);
  return {softening, broken};
}

}  // namespace fempd::pd
