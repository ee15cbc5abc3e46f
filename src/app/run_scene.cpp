#include "app/run_scene.hpp"

#include "app/fracture_output.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "bc/boundary_conditions.hpp"
#include "core/collective.hpp"
#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/mpi_utils.hpp"
#include "diagnostics/out_of_balance_force.hpp"
#include "model/finite_checks.hpp"
#include "model/model.hpp"
#include "model/resource_estimate.hpp"
#include "output/console_report.hpp"
#include "output/exodus_writer.hpp"
#include "output/node_piece.hpp"
#include "output/node_table.hpp"
#include "output/output_set.hpp"
#include "output/summary_json.hpp"
#include "output/vtu_writer.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/equilibrium_kernels.hpp"
#include "linalg/linear_system.hpp"
#include "kokkos_kernels/matrix_free.hpp"
#include "kokkos_kernels/ordered_apply.hpp"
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

// A solve that misses its true-residual check is an error, not a result.
void require_converged(const SolveReport& report, const SolverSpec& spec) {
  if (report.converged) return;
  std::ostringstream os;
  os.precision(3);
  if (std::isfinite(report.round_off_floor) && report.round_off_floor > kRoundOffLimit) {
    os << "the system is numerically singular: the force resolution of double-precision displacements, "
       << "eps ||K|| ||u|| / ||F|| = " << report.round_off_floor << ", exceeds " << kRoundOffLimit
       << " (" << report.method << ", backward error " << report.backward_error << "). A part of the model "
       << "is nearly free (too few constraints, or a zone far softer than the rest) or the modulus contrast "
       << "is beyond double precision (docs/stability.md).";
    throw Error(os.str());
  }
  os << "the solve failed: " << report.method << " reached a true relative residual of "
     << report.relative_residual << " (backward error " << report.backward_error << ") after "
     << report.iterations << " iteration(s), above the accepted "
     << spec.residual_check << " (" << report.solver_status << "). Try another solver or preconditioner, "
     << "more solver.max_iterations, or check the constraints.";
  throw Error(os.str());
}

}  // namespace

// "[  0.12 s] phase" lines on rank 0, for long runs.
class Progress {
 public:
  Progress(bool on, MPI_Comm comm) : on_(on && mpi_rank(comm) == 0), t0_(std::chrono::steady_clock::now()) {}
  void operator()(const std::string& what) const {
    if (!on_) return;
    std::printf("[%8.2f s] %s\n", seconds_since(t0_), what.c_str());
    std::fflush(stdout);
  }
  bool on() const { return on_; }

 private:
  bool on_;
  std::chrono::steady_clock::time_point t0_;
};

RunResult run_scene(const Scene& scene, MPI_Comm comm, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  const Progress progress(options.progress, comm);
  RunResult res;
  res.ranks = mpi_size(comm);
  // Before any work: the solver's parameter names, the memory the run needs, and
  // the output folder (checked, and a previous run's files removed).
  check_solver_parameters(scene.solver);
  // Only nodes.csv gathers every node on rank 0; the other writers write per rank.
  const bool gathers = options.gather_nodes || (!options.out_dir.empty() && scene.output.csv);
  require_resources(estimate_resources(scene, comm, gathers), comm);
  std::optional<OutputSet> output;
  if (!options.out_dir.empty()) output.emplace(options.out_dir, comm);

  const Model model = build_model(scene, comm);
  res.dim = model.dim();
  res.nodes = model.num_nodes();
  res.pd_nodes = model.pd_nodes;
  res.fem_nodes = model.fem_nodes;
  res.removed_nodes = model.removed_nodes;
  res.dofs = model.num_dofs();
  res.elements = model.elements;
  res.horizon = model.delta;
  res.m = model.m;
  res.micromodulus = model.micromodulus;

  progress("model: " + std::to_string(model.num_nodes()) + " nodes (" + std::to_string(model.pd_nodes) + " PD" +
           (model.removed_nodes > 0 ? ", " + std::to_string(model.removed_nodes) + " in cut-outs" : "") + ")");
  const Families families = build_families(model, comm);
  progress("neighbours: " + std::to_string(families.bonds) + " bonds");
  res.bonds = families.bonds;
  res.bonds_cut = families.bonds_cut;
  res.broken_bonds = families.broken_bonds;
  res.timing.neighbors = families.seconds;
  if (!scene.cracks.empty()) progress("cracks: " + std::to_string(families.broken_bonds) + " bonds broken");

  const GO n_dofs = model.owned_dofs();
  DeviceView<double*> u, u_columns, f("fempd::f", n_dofs), reactions("fempd::reactions", n_dofs);
  BoundaryConditions bc;
  // The force across a cut, from the stored matrix or from bonds and elements; rows
  // farther from the cut than their reach have no columns across it.
  const double reach = model.row_reach();
  std::function<DoubleDouble(bool, double)> crossing;
  std::optional<MatrixFreeRows> matrix_free;
  CoupledRows rows;
  std::unique_ptr<LinearSystem> system;
  std::optional<FractureOutput> fracture_output;
  std::vector<std::string> fracture_files;  // written during the load steps

  if (scene.job == JobType::ImposedDisplacement && scene.matrix_free) {
    // f = K u once, no solve: no matrix is stored.
    auto t0 = std::chrono::steady_clock::now();
    matrix_free = make_matrix_free_rows(rows_input(model, families, false));
    const ColumnImporter importer(comm, model.dim(), model.num_nodes(), matrix_free->columns);
    res.timing.assembly = max_over_ranks(seconds_since(t0), comm);
    res.nnz = -1;
    u = collectively(comm, [&] { return imposed_displacement(scene, model); });
    u_columns = importer.to_columns(u);
    matrix_free_apply(*matrix_free, u_columns, f);
    progress("f = K u, matrix-free");
    crossing = [&](bool pd_rows, double cut) {
      return matrix_free_crossing_force(*matrix_free, pd_rows, u_columns, cut, reach, 0);
    };
  } else {
    auto t0 = std::chrono::steady_clock::now();
    rows = assemble_coupled_rows(rows_input(model, families, false));
    system = std::make_unique<LinearSystem>(comm, model.dim(), model.num_nodes(), rows);
    res.timing.assembly = max_over_ranks(seconds_since(t0), comm);
    res.nnz = system->global_nnz();
    require_finite_matrix(rows.csr, rows, model, comm);
    progress("assembly: " + std::to_string(res.nnz) + " nonzeros");
    const LocalCsr& csr = rows.csr;
    res.matrix_bytes = sum_over_ranks((long long)(csr.row_ptr.extent(0) * sizeof(size_t) +
                                                  csr.col.extent(0) * sizeof(LO) + csr.val.extent(0) * sizeof(double)),
                                      comm);
    if (scene.job == JobType::ImposedDisplacement) {
      u = collectively(comm, [&] { return imposed_displacement(scene, model); });
    } else {
      bc = build_boundary_conditions(scene, model);
      require_finite(bc.loads, "applied nodal load", model, comm);
      u = DeviceView<double*>("fempd::u", n_dofs);
      t0 = std::chrono::steady_clock::now();
      SolverSpec spec = scene.solver;
      if (progress.on()) spec.progress = [&progress](const std::string& line) { progress(line); };
      progress("solve: " + (spec.kind == SolverSpec::Kind::Direct ? spec.direct : spec.method + " + " + spec.preconditioner));
      if (scene.fracture) {
        // Load steps with bond failure; history.csv and the Exodus series grow as they finish.
        fracture_output.emplace(scene, model, families, output ? output->staging() : std::string(), comm);
        const auto sink = [&](const LoadStep& s, const StepState& state) {
          progress("step " + std::to_string(s.step) + ": load factor " + std::to_string(s.load_factor) + ", " +
                   std::to_string(s.broken_step) + " bonds broken in " + std::to_string(s.rounds) + " round(s)");
          fracture_output->record(s, state);
        };
        res.fracture = run_load_steps(scene, model, families, rows, *system, bc, u, spec, sink, comm);
        fracture_files = fracture_output->finish();
        res.solve = res.fracture->last_solve;
        // The load of the last step is the one u balances.
        const double lambda = res.fracture->history.empty() ? 0.0 : res.fracture->history.back().load_factor;
        bc.value = scaled_copy(bc.value, lambda);
        bc.loads = scaled_copy(bc.loads, lambda);
        res.broken_bonds = families.broken_bonds + res.fracture->broken;
        res.timing.solve = max_over_ranks(seconds_since(t0), comm);
        if (res.fracture->history.empty()) require_converged(*res.solve, scene.solver);
      } else {
        res.solve = system->solve(spec, bc.fixed, bc.value, bc.loads, u);
        progress("solve: " + std::to_string(res.solve->iterations) + " iteration(s)");
        res.timing.solve = max_over_ranks(seconds_since(t0), comm);
        require_converged(*res.solve, scene.solver);
      }
    }
    // f = K u in global column order: bitwise the same on any number of ranks.
    u_columns = system->to_columns(u);
    ordered_apply(rows, model.dim(), u_columns, f);
    crossing = [&](bool pd_rows, double cut) {
      return crossing_force(model.grid, rows, model.owned_is_pd, pd_rows, u_columns, cut, reach, 0);
    };
  }
  // Node damage, zero everywhere unless bonds are broken (bond_state.hpp).
  const DeviceView<double*> damage = pd::node_damage(families.list, families.stencil);
  if (!scene.cracks.empty() || scene.fracture) {
    double local_max = 0;
    Kokkos::parallel_reduce(
        "fempd::max_damage", RangePolicy(0, damage.extent(0)),
        KOKKOS_LAMBDA(const GO n, double& m) { m = damage(n) > m ? damage(n) : m; }, Kokkos::Max<double>(local_max));
    res.max_damage = max_over_ranks(local_max, comm);
  }
  require_finite(u, "displacement", model, comm);
  require_finite(f, "nodal force K u", model, comm);
  res.equilibrium = scene.job == JobType::ImposedDisplacement
                        ? imposed_equilibrium(f, model.dim(), comm)
                        : static_equilibrium(f, bc, model, comm, reactions);

  // Where the imbalance sits: o = -K_c u (zero unless both FEM and PD are present).
  const DeviceView<double*> out_of_balance = OutOfBalanceForce(model, families, comm)(u);
  res.out_of_balance = out_of_balance_sums(out_of_balance, model.owned_is_pd, model.dim(), comm);

  progress("diagnostics");
  for (double cut : transition_cuts(scene, model)) {
    TransitionReport t;
    t.x = cut;
    t.fem_force = compensated_sum_over_ranks(crossing(false, cut), comm);
    t.pd_flux = compensated_sum_over_ranks(crossing(true, cut), comm);
    res.transitions.push_back(t);
  }
  // A static run's sums are as exact as its solve: the round-off floor, or the
  // residual the solver stopped at where that is larger.
  const double solve_accuracy =
      res.solve ? std::max(res.solve->round_off_floor, res.solve->relative_residual) : 0.0;
  res.verdict = equilibrium_verdict(res.equilibrium, res.transitions, solve_accuracy);
  res.timing.total = max_over_ranks(seconds_since(t_start), comm);
  {
    const double mine = peak_rss_mb();
    res.peak_rss_mb.resize(mpi_size(comm));
    MPI_Allgather(&mine, 1, MPI_DOUBLE, res.peak_rss_mb.data(), 1, MPI_DOUBLE, comm);
  }

  if (gathers)
    res.nodes_table = gather_node_table(model, u, f, bc.loads, reactions, out_of_balance, damage, bc.fixed, comm);
  if (output) {
    // Into the staging folder; moved in as a set, summary.json last (output_set.hpp).
    const auto t_output = std::chrono::steady_clock::now();
    std::vector<std::string> files;
    if (scene.output.csv) write_node_csv(res, output->staging(), comm), files.push_back("nodes.csv");
    if (scene.output.vtu || scene.output.exodus) {
      const NodePiece piece = make_node_piece(model, u, f, bc.loads, reactions, out_of_balance, damage, comm);
      if (scene.output.exodus && !(fracture_output && fracture_output->wrote_exodus())) {
        // A static solve or an imposed field is one step, at load factor 1.
        ExodusSeries series(output->staging(), model.grid, piece, comm);
        series.write_step(1.0, piece);
        series.close();
        for (const std::string& name : ExodusSeries::file_names(mpi_size(comm))) files.push_back(name);
      }
      if (scene.output.vtu) {
        write_vtu(model.grid, piece, output->staging(), comm);
        for (const std::string& name : vtu_file_names(mpi_size(comm))) files.push_back(name);
      }
    }
    files.insert(files.end(), fracture_files.begin(), fracture_files.end());
    if (scene.output.matrix && system && scene.job == JobType::Static) {
      system->write_system(output->staging(), bc.fixed, bc.value, bc.loads, u);
      for (const char* name : {"matrix.mtx", "rhs.mtx", "solution.mtx", "near_null_space.mtx"}) files.push_back(name);
    }
    res.timing.output = max_over_ranks(seconds_since(t_output), comm);
    res.timing.total = max_over_ranks(seconds_since(t_start), comm);
    write_summary_json(scene, res, output->staging(), comm);
    files.push_back("summary.json");
    output->commit(files);
  }
  progress("done");
  if (!options.quiet && mpi_rank(comm) == 0) print_report(scene, res, options.out_dir);
  return res;
}

}  // namespace fempd
