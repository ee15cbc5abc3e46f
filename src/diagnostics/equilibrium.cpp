#include "diagnostics/equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/equilibrium_kernels.hpp"

namespace fempd {

namespace {
const double kNull = std::numeric_limits<double>::quiet_NaN();
}

EquilibriumReport imposed_equilibrium(const DeviceView<const double*>& f, int dim, MPI_Comm comm) {
  EquilibriumReport rep;
  for (int c = 0; c < dim; ++c) {
    const ComponentSums s = component_sums(f, dim, c);
    const double sum = compensated_sum_over_ranks(s.sum, comm);
    const double sum_abs = compensated_sum_over_ranks(s.sum_abs, comm);
    rep.sum_f.push_back(sum);
    rep.sum_abs_f.push_back(sum_abs);
    rep.e_r.push_back(sum_abs > 0 ? sum / (0.5 * sum_abs) : kNull);
  }
  return rep;
}

EquilibriumReport static_equilibrium(const DeviceView<const double*>& f,
                                     const BoundaryConditions& bc, const Model& model,
                                     MPI_Comm comm, const DeviceView<double*>& reactions) {
  const int dim = model.dim();
  const auto fixed = bc.fixed;
  const auto loads = bc.loads;
  Kokkos::parallel_for(
      "fempd::diag::reactions", RangePolicy(0, GO(f.extent(0))), KOKKOS_LAMBDA(const GO d) {
        reactions(d) = fixed(d) ? f(d) - loads(d) : 0.0;
      });
  EquilibriumReport rep = imposed_equilibrium(f, dim, comm);
  rep.is_static = true;
  // The imbalance of every component is measured against the largest force scale
  // of any component: a direction with no load and round-off reactions (x on a
  // plate loaded in y) is then at round-off, not at 1.
  double scale = 0;
  for (int c = 0; c < dim; ++c) {
    const ComponentSums F = component_sums(loads, dim, c), R = masked_component_sums(reactions, fixed, dim, c);
    const double ext = compensated_sum_over_ranks(F.sum, comm), react = compensated_sum_over_ranks(R.sum, comm);
    const double ext_abs = compensated_sum_over_ranks(F.sum_abs, comm);
    const double react_abs = compensated_sum_over_ranks(R.sum_abs, comm);
    rep.sum_external.push_back(ext);
    rep.sum_reactions.push_back(react);
    rep.e_r[c] = ext != 0.0 ? (ext + react) / std::fabs(ext) : kNull;
    scale = std::max(scale, ext_abs + react_abs);
  }
  for (int c = 0; c < dim; ++c)
    rep.imbalance.push_back(scale > 0 ? (rep.sum_external[c] + rep.sum_reactions[c]) / scale : kNull);
  if (dim == 2) {
    const GridDesc& g = model.grid;
    const double xc = g.x0 + 0.5 * g.dx * double(g.nx - 1), yc = g.y0 + 0.5 * g.dx * double(g.ny - 1);
    const MomentSums ext = moment_sums(model, loads, {}, xc, yc, comm);
    const MomentSums react = moment_sums(model, reactions, fixed, xc, yc, comm);
    rep.has_moment = true;
    rep.moment_external = ext.moment;
    rep.moment_reactions = react.moment;
    rep.moment_e_r = ext.magnitude > 0 ? (ext.moment + react.moment) / ext.magnitude : kNull;
  }
  return rep;
}

namespace {
struct MomentFunctor : DoubleDoubleReduceBase {
  GridDesc grid;
  GO n0;
  DeviceView<const double*> v;
  DeviceView<const std::uint8_t*> mask;
  double xc, yc;
  bool magnitude;
  KOKKOS_INLINE_FUNCTION void operator()(const GO n, value_type& acc) const {
    const GO g = n0 + n;
    const bool use_x = mask.extent(0) == 0 || mask(2 * n), use_y = mask.extent(0) == 0 || mask(2 * n + 1);
    const double mx = use_y ? (grid.x(g) - xc) * v(2 * n + 1) : 0.0;
    const double my = use_x ? -(grid.y(g) - yc) * v(2 * n) : 0.0;
    if (magnitude) {
      acc.add(mx < 0 ? -mx : mx);
      acc.add(my < 0 ? -my : my);
    } else {
      acc.add(mx);
      acc.add(my);
    }
  }
};
}  // namespace

MomentSums moment_sums(const Model& model, const DeviceView<const double*>& v,
                       const DeviceView<const std::uint8_t*>& mask, double xc, double yc,
                       MPI_Comm comm) {
  MomentFunctor f;
  f.grid = model.grid;
  f.n0 = model.owned.first;
  f.v = v;
  f.mask = mask;
  f.xc = xc;
  f.yc = yc;
  MomentSums out;
  DoubleDouble m, mag;
  f.magnitude = false;
  Kokkos::parallel_reduce("fempd::diag::moment", RangePolicy(0, model.owned.count), f, m);
  f.magnitude = true;
  Kokkos::parallel_reduce("fempd::diag::moment_magnitude", RangePolicy(0, model.owned.count), f, mag);
  out.moment = compensated_sum_over_ranks(m, comm);
  out.magnitude = compensated_sum_over_ranks(mag, comm);
  return out;
}

OutOfBalanceReport out_of_balance_sums(const DeviceView<const double*>& o,
                                       const DeviceView<const std::uint8_t*>& owned_is_pd, int dim,
                                       MPI_Comm comm) {
  DeviceView<std::uint8_t*> fem_mask("fempd::fem_dofs", o.extent(0)), pd_mask("fempd::pd_dofs", o.extent(0));
  Kokkos::parallel_for(
      "fempd::diag::region_masks", RangePolicy(0, GO(o.extent(0))), KOKKOS_LAMBDA(const GO d) {
        pd_mask(d) = owned_is_pd(d / dim);
        fem_mask(d) = 1 - owned_is_pd(d / dim);
      });
  OutOfBalanceReport rep;
  for (int c = 0; c < dim; ++c) {
    rep.fem.push_back(compensated_sum_over_ranks(masked_component_sums(o, fem_mask, dim, c).sum, comm));
    rep.pd.push_back(compensated_sum_over_ranks(masked_component_sums(o, pd_mask, dim, c).sum, comm));
  }
  return rep;
}

double TransitionReport::mismatch() const {
  const double scale = std::max(std::fabs(fem_force), std::fabs(pd_flux));
  return scale > 0 ? std::fabs(fem_force - pd_flux) / scale : kNull;
}

Verdict equilibrium_verdict(const EquilibriumReport& eq, const std::vector<TransitionReport>& transitions,
                            double solve_accuracy) {
  Verdict v;
  const std::vector<double>& measure = eq.is_static ? eq.imbalance : eq.e_r;
  const double eps = std::numeric_limits<double>::epsilon();
  // Static: a hundred times the solve's accuracy (its round-off floor, or the
  // residual it stopped at); imposed displacements: 1e-10 (f = K u in difference
  // form, docs/theory.md, leaves ~1e-14).
  v.threshold = eq.is_static ? 100.0 * std::max(solve_accuracy, eps) : 1e-10;
  for (double e : measure)
    if (std::isfinite(e)) v.worst_e_r = std::max(v.worst_e_r, std::fabs(e));
  for (const TransitionReport& t : transitions)
    if (std::isfinite(t.mismatch())) v.worst_mismatch = std::max(v.worst_mismatch, t.mismatch());
  const bool sums_ok = v.worst_e_r <= v.threshold, transitions_ok = v.worst_mismatch <= kMismatchTolerance;
  v.balanced = sums_ok && transitions_ok;
  const std::string name = eq.is_static ? "imbalance" : "e_r";
  char sums[160], mismatch[96] = "";
  std::snprintf(mismatch, sizeof mismatch, "%.2g %%", 100.0 * v.worst_mismatch);
  if (v.balanced) {
    std::snprintf(sums, sizeof sums, "|%s| %.1e %s", name.c_str(), v.worst_e_r,
                  eq.is_static ? "within round-off and solver accuracy" : "at round-off");
    v.text = std::string("balanced: ") + sums + (transitions.empty() ? "" : ", FEM force = PD flux at every transition");
  } else if (sums_ok) {
    std::snprintf(sums, sizeof sums, "|%s| %.1e is at round-off", name.c_str(), v.worst_e_r);
    v.text = std::string("out of balance at the transitions: ") + sums +
             ", but the FEM force and the PD flux differ by up to " + mismatch +
             " (the FEM and PD regions are not the same material?)";
  } else {
    std::snprintf(sums, sizeof sums, "|%s| up to %.3e (round-off and solver accuracy: below %.0e)", name.c_str(),
                  v.worst_e_r, v.threshold);
    v.text = std::string("out of balance: ") + sums + (transitions_ok ? "" : std::string(", transitions differ by up to ") + mismatch);
  }
  return v;
}

std::vector<double> transition_cuts(const Scene& scene, const Model& model) {
  std::vector<double> cuts;
  const GridDesc& g = model.grid;
  if (g.dim != 1 || model.pd_nodes == 0 || model.fem_nodes == 0) return cuts;
  // Each box is a run of node indices [first, last] (found from its edges and then
  // checked node by node, with the regions' own test); the union of the runs, in
  // order, gives the transitions. O(boxes log boxes), not O(nodes x boxes).
  const double tol = region_tolerance(g);
  auto inside = [&](const Box& b, GO i) { return box_contains(b, 1, g.x(i), 0.0, tol); };
  std::vector<std::pair<GO, GO>> runs;
  for (const Box& b : scene.pd_regions) {
    const double lo = std::clamp(std::ceil((b.xmin - g.x0) / g.dx), 0.0, double(g.nx - 1));
    const double hi = std::clamp(std::floor((b.xmax - g.x0) / g.dx), 0.0, double(g.nx - 1));
    GO first = GO(lo), last = GO(hi);
    while (first > 0 && inside(b, first - 1)) --first;
    while (first < g.nx && !inside(b, first)) ++first;
    while (last + 1 < g.nx && inside(b, last + 1)) ++last;
    while (last >= 0 && !inside(b, last)) --last;
    if (first <= last) runs.emplace_back(first, last);
  }
  std::sort(runs.begin(), runs.end());
  std::vector<std::pair<GO, GO>> merged;
  for (const auto& r : runs) {
    if (!merged.empty() && r.first <= merged.back().second + 1) merged.back().second = std::max(merged.back().second, r.second);
    else merged.push_back(r);
  }
  for (const auto& [first, last] : merged) {
    if (first > 0) cuts.push_back(0.5 * (g.x(first - 1) + g.x(first)));
    if (last + 1 < g.nx) cuts.push_back(0.5 * (g.x(last) + g.x(last + 1)));
  }
  return cuts;
}

}  // namespace fempd
