#include "diagnostics/equilibrium.hpp"

#include <cmath>
#include <limits>

#include "core/mpi_utils.hpp"
#include "equilibrium_kernels.hpp"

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
  for (int c = 0; c < dim; ++c) {
    const double ext = compensated_sum_over_ranks(component_sums(loads, dim, c).sum, comm);
    const double react =
        compensated_sum_over_ranks(masked_component_sums(reactions, fixed, dim, c).sum, comm);
    rep.sum_external.push_back(ext);
    rep.sum_reactions.push_back(react);
    rep.e_r[c] = ext != 0.0 ? (ext + react) / std::fabs(ext) : kNull;
  }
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

std::vector<double> transition_cuts(const Scene& scene, const Model& model) {
  std::vector<double> cuts;
  const GridDesc& g = model.grid;
  if (g.dim != 1 || model.pd_nodes == 0 || model.fem_nodes == 0) return cuts;
  auto is_pd = [&](GO i) {
    for (const Box& b : scene.pd_regions)
      if (box_contains(b, 1, g.x(i), 0.0, model.regions.tol)) return true;
    return false;
  };
  bool prev = is_pd(0);
  for (GO i = 1; i < g.nx; ++i) {
    const bool cur = is_pd(i);
    if (cur != prev) cuts.push_back(0.5 * (g.x(i - 1) + g.x(i)));
    prev = cur;
  }
  return cuts;
}

}  // namespace fempd
