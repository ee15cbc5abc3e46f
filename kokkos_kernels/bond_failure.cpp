#include "bond_failure.hpp"

#include <algorithm>

namespace fempd::pd {

namespace {

// s / s0 of each intact bond q of owned node n; calls f(q, ratio, partner is PD,
// ratio under `other` (another displacement on the columns; 0 when it is empty)).
template <class F>
KOKKOS_INLINE_FUNCTION void for_each_intact_bond(const StretchInput& in, GO n, double inv_s0, F&& f,
                                                 const DeviceView<const double*>& other = {}) {
  const GridDesc& grid = in.grid;
  const GO g = in.n0 + n;
  const auto& fam = in.families;
  const LO own = in.columns.local(g);
  for (size_t q = fam.offsets(n); q < fam.offsets(n + 1); ++q) {
    if (fam.factor.extent(0) > 0 && fam.factor(q) == 0.0) continue;
    const GO col = fam.neighbor(q);
    const StencilEntry& e = in.stencil(fam.stencil(q));
    const double r = e.s * grid.dx;
    const LO lc = in.columns.local(col);
    const double ratio = bond_stretch(grid, in.u_col, own, lc, e, r) * inv_s0;
    const double ratio_other = other.extent(0) > 0 ? bond_stretch(grid, other, own, lc, e, r) * inv_s0 : 0.0;
    f(q, ratio, in.regions.is_pd(col), ratio_other);
  }
}

}  // namespace

StretchPeak peak_stretch_ratio(const StretchInput& in, double s0) {
  const GO n_owned = GO(in.families.offsets.extent(0)) - 1;
  const double inv = 1.0 / s0;
  double breakable = 0, fem_end = 0;
  Kokkos::parallel_reduce(
      "fempd::pd::peak_stretch", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, double& b, double& f) {
        for_each_intact_bond(in, n, inv, [&](size_t, double ratio, bool pd, double) {
          if (pd) b = ratio > b ? ratio : b;
          else f = ratio > f ? ratio : f;
        });
      },
      Kokkos::Max<double>(breakable), Kokkos::Max<double>(fem_end));
  return {breakable, fem_end};
}

long long count_stretch_ratios_near_one(const StretchInput& in, double s0, double margin) {
  const GO n_owned = GO(in.families.offsets.extent(0)) - 1;
  const double inv = 1.0 / s0;
  long long near = 0;
  Kokkos::parallel_reduce(
      "fempd::pd::near_critical", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, long long& count) {
        for_each_intact_bond(in, n, inv, [&](size_t, double ratio, bool pd, double) {
          if (pd && Kokkos::Experimental::fabs(ratio - 1.0) < margin) ++count;
        });
      },
      near);
  return near;
}

double peak_stretch_ratio_change(const StretchInput& in, const DeviceView<const double*>& change_col, double s0) {
  const GO n_owned = GO(in.families.offsets.extent(0)) - 1;
  const double inv = 1.0 / s0;
  double peak = 0;
  Kokkos::parallel_reduce(
      "fempd::pd::peak_ratio_change", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, double& m) {
        for_each_intact_bond(
            in, n, inv,
            [&](size_t, double ratio, bool pd, double change) {
              const double scale = Kokkos::Experimental::fabs(ratio) > 1.0 ? Kokkos::Experimental::fabs(ratio) : 1.0;
              const double c = Kokkos::Experimental::fabs(change) / scale;
              if (pd) m = c > m ? c : m;
            },
            change_col);
      },
      Kokkos::Max<double>(peak));
  return peak;
}

long long break_stretched_bonds(const StretchInput& in, double s0, double ratio_floor) {
  const GO n_owned = GO(in.families.offsets.extent(0)) - 1;
  const double inv = 1.0 / s0;
  const auto factor = in.families.factor;
  long long broken = 0;
  Kokkos::parallel_reduce(
      "fempd::pd::break_bonds", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, long long& count) {
        for_each_intact_bond(in, n, inv, [&](size_t q, double ratio, bool pd, double) {
          if (!pd || !(ratio >= ratio_floor)) return;
          factor(q) = 0.0;
          ++count;
        });
      },
      broken);
  return broken;
}

double cut_energy_2d(const DeviceView<StencilEntry*>& stencil, double c, double s0, double thickness, double dx) {
  return 0.5 * c * s0 * s0 * thickness * dx * dx * dx * dx * cut_crossing_sum(stencil, 2);
}

double cut_energy_3d(const DeviceView<StencilEntry*>& stencil, double c, double s0, double dx) {
  return 0.5 * c * s0 * s0 * dx * dx * dx * dx * dx * cut_crossing_sum(stencil, 3);
}

double lps_cut_energy(const DeviceView<StencilEntry*>& stencil, const LpsMaterial& mat, int dim, double s0,
                      double node_volume, double cut_area, double dx) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stencil);
  const double V = node_volume;
  // across(e): how many node rows (planes) the offset spans across the cut: di in 1D,
  // dj in 2D, dk in 3D.
  auto across = [&](const StencilEntry& e) { return dim == 1 ? e.di : dim == 2 ? e.dj : e.dk; };
  double m = 0;
  int rows = 0;
  for (size_t k = 0; k < h.extent(0); ++k) {
    const double r = h(k).s * dx;
    m += lps_influence(r) * h(k).beta * V * r * r;
    rows = std::max(rows, across(h(k)));
  }
  // Pair energy: each crossing bond stores (B / m) w (s0 r)^2 beta V^2 (half at each
  // end), a bond-based bond's with c = 2 B / m (none in 1D, where B = 0).
  double energy = dim == 2   ? cut_energy_2d(stencil, 2.0 * mat.B / m, s0, cut_area / dx, dx) * cut_area
                  : dim == 3 ? cut_energy_3d(stencil, 2.0 * mat.B / m, s0, dx) * cut_area
                             : 0.0;
  // Dilatation energy of the nodes k rows from the cut, on both sides:
  // theta_k = (d / m) sum_{across > k} w beta V r (s0 r).
  for (int k = 0; k < rows; ++k) {
    double sum = 0;
    for (size_t q = 0; q < h.extent(0); ++q)
      if (across(h(q)) > k) sum += h(q).beta * V * h(q).s * dx;
    const double theta = double(mat.theta_factor) / m * s0 * sum;
    energy += 2.0 * V * mat.A / (2.0 * mat.theta_factor) * theta * theta;
  }
  return energy / cut_area;
}

}  // namespace fempd::pd
