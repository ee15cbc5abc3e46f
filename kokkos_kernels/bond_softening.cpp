#include "bond_softening.hpp"

#include <limits>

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

namespace {

// The bonds the softening kernels visit: this rank's between PD nodes whose base
// factor is not 0, each with its stretch at in.u_col (and its ends' columns, for a
// second field's stretch).
struct SofteningBonds {
  NeighborList fam;
  DeviceView<double*> base;
  GridDesc grid;
  DeviceView<StencilEntry*> stencil;
  ColumnLayout columns;
  RegionMap regions;
  DeviceView<const double*> u_col;
  GO n0;
  SofteningBonds(const StretchInput& in, const BondHistory& history)
      : fam(in.families), base(history.base), grid(in.grid), stencil(in.stencil), columns(in.columns),
        regions(in.regions), u_col(in.u_col), n0(in.n0) {}
  GO owned() const { return GO(fam.offsets.extent(0)) - 1; }
  // f(q, s, own, other, e, r) for each bond of owned node n.
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each(const GO n, const F& f) const {
    const LO own = columns.local(n0 + n);
    for (size_t q = fam.offsets(n); q < fam.offsets(n + 1); ++q) {
      if (base(q) == 0.0 || !regions.is_pd(fam.neighbor(q))) continue;
      const StencilEntry& e = stencil(fam.stencil(q));
      const double r = e.s * grid.dx;
      const LO other = columns.local(fam.neighbor(q));
      f(q, bond_stretch(grid, u_col, own, other, e, r), own, other, e, r);
    }
  }
};

}  // namespace

SofteningCounts set_softening_factors(const StretchInput& in, const SofteningLaw& law, const BondHistory& history,
                                      SofteningFactor what) {
  const SofteningBonds bonds(in, history);
  const auto factor = in.families.factor, kappa = history.kappa, base = history.base;
  long long softening = 0, broken = 0;
  Kokkos::parallel_reduce(
      "fempd::pd::softening_factors", RangePolicy(0, bonds.owned()),
      KOKKOS_LAMBDA(const GO n, long long& soft, long long& gone) {
        bonds.for_each(n, [&](size_t q, double s, LO, LO, const StencilEntry&, double) {
          const double k = what == SofteningFactor::History ? kappa(q) : kappa(q) > s ? kappa(q) : s;
          if (what == SofteningFactor::Tangent) {
            factor(q) = base(q) * law.tangent(s, kappa(q));
          } else if (what == SofteningFactor::LoadingTangent) {
            factor(q) = base(q) * law.loading_tangent(s, kappa(q));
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
        });
      },
      softening, broken);
  return {softening, broken};
}

LoadingReach loading_reach(const StretchInput& in, const DeviceView<const double*>& v_col, const SofteningLaw& law,
                           const BondHistory& history, double overshoot) {
  const SofteningBonds bonds(in, history);
  const auto kappa = history.kappa;
  const GridDesc grid = in.grid;
  const bool along = v_col.extent(0) > 0;
  const double s_peak = law.s_peak, s_final = law.s_final;
  long long loading = 0;
  double reach = 0;  // Kokkos::Min starts it at the largest double
  Kokkos::parallel_reduce(
      "fempd::pd::loading_reach", RangePolicy(0, bonds.owned()),
      KOKKOS_LAMBDA(const GO n, long long& count, double& t_min) {
        bonds.for_each(n, [&](size_t q, double s, LO own, LO other, const StencilEntry& e, double r) {
          if (kappa(q) >= s_final) return;  // broken: no surface
          const double surface = kappa(q) > s_peak ? kappa(q) : s_peak;
          if (s >= kappa(q) && s > s_peak) ++count;
          if (!along) return;
          const double sv = bond_stretch(grid, v_col, own, other, e, r);
          if (sv > 0) {
            const double t = ((1 + overshoot) * surface - s) / sv;
            t_min = t < t_min ? t : t_min;
          }
        });
      },
      loading, Kokkos::Min<double>(reach));
  if (!along || reach >= std::numeric_limits<double>::max()) reach = std::numeric_limits<double>::infinity();
  return {loading, reach};
}

}  // namespace fempd::pd
