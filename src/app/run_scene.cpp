#include "app/run_scene.hpp"

#include <chrono>
#include <sstream>

#include "bc/boundary_conditions.hpp"
#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/mpi_utils.hpp"
#include "model/model.hpp"
#include "output/console_report.hpp"
#include "output/node_table.hpp"
#include "output/summary_json.hpp"
#include "output/vtu_writer.hpp"
#include "ordered_apply.hpp"
#include "scene/expression.hpp"

namespace fempd {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// u(x, y) of the scene at the owned nodes (user expressions run on the host).
DeviceView<double*> imposed_displacement(const Scene& scene, const Model& model) {
  const int dim = model.dim();
  DeviceView<double*> u("fempd::u", model.owned_dofs());
  auto h = Kokkos::create_mirror_view(u);
  for (int c = 0; c < dim; ++c) {
    const Expression expr(scene.displacement[c], scene.parameters,
                          std::string("scene key 'job.displacement.") + (c == 0 ? "u" : "v") + "'");
    for (GO n = 0; n < model.owned.count; ++n) {
      const GO g = model.owned.first + n;
      h(n * dim + c) = expr(model.grid.x(g), model.grid.y(g));
    }
  }
  Kokkos::deep_copy(u, h);
  return u;
}

}  // namespace

RunResult run_scene(const Scene& scene, MPI_Comm comm, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  RunResult res;
  res.ranks = mpi_size(comm);

  const Model model = build_model(scene, comm);
  res.dim = model.dim();
  res.nodes = model.num_nodes();
  res.pd_nodes = model.pd_nodes;
  res.fem_nodes = model.fem_nodes;
  res.dofs = model.num_dofs();
  res.elements = model.elements;
  res.horizon = model.delta;
  res.m = model.m;
  res.micromodulus = model.micromodulus;

  const AssembledRows assembled = assemble_rows(model, comm);
  res.bonds = assembled.bonds;
  const LinearSystem system(comm, model.dim(), model.num_nodes(), assembled.rows);
  res.nnz = system.global_nnz();
  const LocalCsr& csr = assembled.rows.csr;
  res.matrix_bytes = sum_over_ranks((long long)(csr.row_ptr.extent(0) * sizeof(size_t) +
                                                csr.col.extent(0) * sizeof(LO) + csr.val.extent(0) * sizeof(double)),
                                    comm);
  res.timing.neighbors = assembled.neighbors_s;
  res.timing.assembly =
      assembled.rows_s + max_over_ranks(system.construction_seconds(), comm);

  const GO n_dofs = model.owned_dofs();
  DeviceView<double*> u, f("fempd::f", n_dofs), reactions("fempd::reactions", n_dofs);
  BoundaryConditions bc;
  if (scene.job == JobType::ImposedDisplacement) {
    u = imposed_displacement(scene, model);
  } else {
    bc = build_boundary_conditions(scene, model);
    u = DeviceView<double*>("fempd::u", n_dofs);
    const auto t0 = std::chrono::steady_clock::now();
    const SolveReport report = system.solve(scene.solver, bc.fixed, bc.value, bc.loads, u);
    res.timing.solve = max_over_ranks(seconds_since(t0), comm);
    if (!report.converged) {
      std::ostringstream os;
      os.precision(3);
      os << "the solve failed: " << report.method << " reached a true relative residual of "
         << report.relative_residual << " after " << report.iterations
         << " iteration(s), above the accepted " << scene.solver.residual_check << " ("
         << report.solver_status << "). Try another solver or preconditioner, more "
         << "solver.max_iterations, or check the constraints.";
      throw Error(os.str());
    }
    res.solve = report;
  }
  // f = K u in global column order: bitwise the same on any number of ranks.
  const DeviceView<double*> u_columns = system.to_columns(u);
  ordered_apply(assembled.rows, model.dim(), u_columns, f);
  if (scene.job == JobType::ImposedDisplacement) {
    res.equilibrium = imposed_equilibrium(f, model.dim(), comm);
  } else {
    res.equilibrium = static_equilibrium(f, bc, model, comm, reactions);
  }

  // Where the imbalance sits: o = -K_c u (zero unless both FEM and PD are present).
  DeviceView<double*> out_of_balance("fempd::out_of_balance", n_dofs);
  if (model.pd_nodes > 0 && model.fem_nodes > 0) {
    const CoupledRows complement = assemble_complement_rows(model);
    const LinearSystem complement_system(comm, model.dim(), model.num_nodes(), complement);
    ordered_apply(complement, model.dim(), complement_system.to_columns(u), out_of_balance);
    auto o = out_of_balance;
    Kokkos::parallel_for("fempd::negate", RangePolicy(0, n_dofs), KOKKOS_LAMBDA(const GO d) { o(d) = -o(d); });
  }
  res.out_of_balance = out_of_balance_sums(out_of_balance, model.owned_is_pd, model.dim(), comm);

  const std::vector<double> cuts = transition_cuts(scene, model);
  if (!cuts.empty())
    res.transitions = transition_forces(model, assembled.rows, u_columns, cuts, comm);
  res.timing.total = max_over_ranks(seconds_since(t_start), comm);
  {
    const double mine = peak_rss_mb();
    res.peak_rss_mb.resize(mpi_size(comm));
    MPI_Allgather(&mine, 1, MPI_DOUBLE, res.peak_rss_mb.data(), 1, MPI_DOUBLE, comm);
  }

  res.nodes_table = gather_node_table(model, u, f, bc.loads, reactions, out_of_balance, bc.fixed, comm);
  if (!options.out_dir.empty()) {
    write_summary_json(scene, res, options.out_dir, comm);
    if (scene.output.csv) write_node_csv(res, options.out_dir, comm);
    if (scene.output.vtu) write_vtu(model, res, options.out_dir, comm);
  }
  if (!options.quiet && mpi_rank(comm) == 0) print_report(scene, res, options.out_dir);
  return res;
}

}  // namespace fempd
