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
                                     const BoundaryConditions& bc, int dim, MPI_Comm comm,
                                     const DeviceView<double*>& reactions) {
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

std::vector<TransitionReport> transition_forces(const Model& model, const CoupledRows& rows,
                                                const DeviceView<const double*>& u_columns,
                                                const std::vector<double>& cuts, MPI_Comm comm) {
  std::vector<TransitionReport> out;
  for (double cut : cuts) {
    TransitionReport t;
    t.x = cut;
    t.fem_force = compensated_sum_over_ranks(
        crossing_force(model.grid, rows, model.owned_is_pd, false, u_columns, cut, 0), comm);
    t.pd_flux = compensated_sum_over_ranks(
        crossing_force(model.grid, rows, model.owned_is_pd, true, u_columns, cut, 0), comm);
    out.push_back(t);
  }
  return out;
}

}  // namespace fempd
