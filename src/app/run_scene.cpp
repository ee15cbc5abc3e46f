#include "app/run_scene.hpp"

#include "app/fracture_output.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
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
#include "model/fem_coarsening.hpp"
#include "model/finite_checks.hpp"
#include "model/model.hpp"
#include "model/partition_counts.hpp"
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

// u(x, y, z) of the scene at the owned nodes (user expressions run on the host).
DeviceView<double*> imposed_displacement(const Scene& scene, const Model& model) {
  const int dim = model.dim();
  DeviceView<double*> u("fempd::u", model.owned_dofs());
  auto h = Kokkos::create_mirror_view(u);
  for (int c = 0; c < dim; ++c) {
    const Expression expr(scene.displacement[c], scene.parameters,
                          std::string("scene key 'job.displacement.") + "uvw"[c] + "'");
    for (GO n = 0; n < model.owned.count; ++n) {
      const GO g = model.owned.first + n;
      h(n * dim + c) = expr(model.grid.x(g), model.grid.y(g), model.grid.z(g));
    }
  }
  Kokkos::deep_copy(u, h);
  return u;
}

// The bytes of the stored rows (row pointers, columns, values), over all ranks.
long long stored_matrix_bytes(const CoupledRows& rows, MPI_Comm comm) {
  const LocalCsr& csr = rows.csr;
  return sum_over_ranks((long long)(csr.row_ptr.extent(0) * sizeof(size_t) + csr.col.extent(0) * sizeof(LO) +
                                    csr.val.extent(0) * sizeof(double)),
                        comm);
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

// One run of a scene as a sequence of phases (deal.II step-8's run() is the model):
// check -> model -> operator -> (impose u | solve) -> diagnose -> write -> report.
// Each phase reads the state the earlier ones left in the members below.
class SceneRun {
 public:
  SceneRun(const Scene& scene, MPI_Comm comm, const RunOptions& options)
      : scene_(scene), comm_(comm), options_(options), progress_(options.progress, comm),
        t_start_(std::chrono::steady_clock::now()) {}

  RunResult run() {
    check_before_work();
    build_model_and_families();
    if (scene_.job == JobType::ImposedDisplacement && scene_.matrix_free) {
      apply_matrix_free();
    } else {
      assemble();
      if (scene_.job == JobType::ImposedDisplacement)
        u_ = collectively(comm_, [&] { return imposed_displacement(scene_, model()); });
      else
        solve();
      // f = K u in global column order: bitwise the same on any number of ranks.
      u_columns_ = system_->to_columns(u_);
      ordered_apply(rows_, model().dim(), u_columns_, f_);
      // Coarse elements: the forces of the model whose nodes are the masters.
      system_->gather_tied_forces(f_);
    }
    diagnose();
    res_.timing.total = max_over_ranks(seconds_since(t_start_), comm_);
    record_peak_memory();
    if (gathers_) res_.nodes_table = gather_node_table(model(), fields(), comm_);
    if (output_) write_output();
    progress_("done");
    if (!options_.quiet && mpi_rank(comm_) == 0) print_report(scene_, res_, options_.out_dir);
    return std::move(res_);
  }

 private:
  const Model& model() const { return *model_; }
  NodeFields fields() const { return {u_, f_, bc_.loads, reactions_, out_of_balance_, damage_, bc_.fixed}; }

  // Before any work: the solver's parameter names, the memory the run needs, and
  // the output folder (checked, and a previous run's files removed).
  void check_before_work() {
    res_.ranks = mpi_size(comm_);
    check_solver_parameters(scene_.solver);
    // Only nodes.csv gathers every node on rank 0; the other writers write per rank.
    gathers_ = options_.gather_nodes || (!options_.out_dir.empty() && scene_.output.csv);
    const ResourceEstimate estimate = estimate_resources(scene_, comm_, gathers_);
    require_resources(estimate, comm_);
    res_.estimated_mb_rank0 = estimate.bytes_rank0 / 1e6;
    res_.estimated_mb_per_rank = estimate.bytes_per_rank / 1e6;
    if (!options_.out_dir.empty()) output_.emplace(options_.out_dir, comm_);
  }

  void build_model_and_families() {
    model_.emplace(build_model(scene_, comm_));
    const Model& m = model();
    res_.dim = m.dim();
    res_.nodes = m.num_nodes();
    res_.removed_nodes = m.removed_nodes;
    res_.dofs = m.num_dofs();
    res_.horizon = m.delta;
    res_.m = m.m;
    res_.micromodulus = m.micromodulus;
    progress_("model: " + std::to_string(m.num_nodes()) + " nodes (" + std::to_string(m.pd_nodes) + " PD" +
              (m.removed_nodes > 0 ? ", " + std::to_string(m.removed_nodes) + " in cut-outs" : "") + ")");
    families_.emplace(build_families(m, comm_));
    progress_("neighbours: " + std::to_string(families_->bonds) + " bonds");
    record_regions();
    res_.bonds_cut = families_->bonds_cut;
    res_.broken_bonds = families_->broken_bonds;
    res_.timing.neighbors = families_->seconds;
    if (!scene_.cracks.empty()) progress_("cracks: " + std::to_string(families_->broken_bonds) + " bonds broken");
    f_ = DeviceView<double*>("fempd::f", m.owned_dofs());
    reactions_ = DeviceView<double*>("fempd::reactions", m.owned_dofs());
  }

  // An imposed field without a stored matrix: f = K u once, row by row.
  void apply_matrix_free() {
    const auto t0 = std::chrono::steady_clock::now();
    matrix_free_ = make_matrix_free_rows(rows_input(model(), *families_));
    const ColumnImporter importer(comm_, model().dim(), model().num_nodes(), matrix_free_->columns);
    res_.timing.assembly = max_over_ranks(seconds_since(t0), comm_);
    res_.nnz = -1;
    u_ = collectively(comm_, [&] { return imposed_displacement(scene_, model()); });
    u_columns_ = importer.to_columns(u_);
    res_.partition = count_partition(matrix_free_->columns, model().num_nodes(), comm_);
    matrix_free_apply(*matrix_free_, u_columns_, f_);
    progress_("f = K u, matrix-free");
  }

  void assemble() {
    const auto t0 = std::chrono::steady_clock::now();
    rows_ = assemble_coupled_rows(rows_input(model(), *families_));
    system_ = std::make_unique<LinearSystem>(comm_, model().dim(), model().num_nodes(), rows_);
    res_.timing.assembly = max_over_ranks(seconds_since(t0), comm_);
    record_matrix();
    require_finite_matrix(rows_.csr, rows_, model(), comm_);
    progress_("assembly: " + std::to_string(res_.nnz) + " nonzeros");
  }

  // What depends on the regions, for the summary: the model's, and after a PD region
  // grew during the load steps, the one the run ended on.
  void record_regions() {
    res_.pd_nodes = model().pd_nodes;
    res_.fem_nodes = model().fem_nodes;
    res_.elements = model().elements;
    res_.bonds = families_->bonds;
  }
  void record_matrix() {
    res_.nnz = system_->global_nnz();
    res_.matrix_bytes = stored_matrix_bytes(rows_, comm_);
    res_.partition = count_partition(rows_.columns, model().num_nodes(), comm_);
  }

  void solve() {
    bc_ = build_boundary_conditions(scene_, model());
    res_.constrained_near_pd = constrained_nodes_near_pd(model(), bc_, comm_);
    if (const std::string w = constraint_warning(res_.constrained_near_pd); !w.empty() && mpi_rank(comm_) == 0)
      std::fprintf(stderr, "fempd: warning: %s\n", w.c_str());
    require_finite(bc_.loads, "applied nodal load", model(), comm_);
    if (scene_.fem_coarsening > 1) tie_coarse_elements();
    u_ = DeviceView<double*>("fempd::u", model().owned_dofs());
    const auto t0 = std::chrono::steady_clock::now();
    SolverSpec spec = scene_.solver;
    if (progress_.on()) spec.progress = [this](const std::string& line) { progress_(line); };
    progress_("solve: " + (spec.kind == SolverSpec::Kind::Direct ? spec.direct : spec.method + " + " + spec.preconditioner));
    if (scene_.fracture) {
      solve_load_steps(spec);
    } else {
      res_.solve = system_->solve(spec, bc_.fixed, bc_.value, bc_.loads, u_);
      progress_("solve: " + std::to_string(res_.solve->iterations) + " iteration(s)");
    }
    res_.timing.solve = max_over_ranks(seconds_since(t0), comm_);
    if (!scene_.fracture || res_.fracture->history.empty()) require_converged(*res_.solve, scene_.solver);
  }

  // regions.fem_coarsening: blocks of cells far from PD, loads and constraints become
  // one element each; the solves then solve for the nodes left untied.
  void tie_coarse_elements() {
    system_->tie_nodes(tie_coarse_cells(model(), scene_, bc_.fixed, bc_.loads, comm_));
    record_coarsening();
    progress_("coarse elements: " + std::to_string(res_.coarsening->coarse_elements) + ", " +
              std::to_string(res_.coarsening->tied_nodes) + " nodes tied, " +
              std::to_string(res_.coarsening->solved_dofs) + " dofs solved");
  }
  // The summary's counts, of the system the run ends on (a PD region that grew ties anew).
  void record_coarsening() {
    const TieCounts t = system_->tie_counts();
    RunResult::Coarsening c;
    c.k = t.k;
    c.coarse_elements = t.coarse_cells;
    c.tied_nodes = t.tied_nodes;
    c.solved_dofs = system_->solved_dofs();
    c.solved_nnz = system_->solved_nnz();
    res_.coarsening = c;
  }

  // Load steps with bond failure; history.csv and the Exodus series grow as they finish.
  void solve_load_steps(const SolverSpec& spec) {
    fracture_output_.emplace(scene_, model(), *families_, output_ ? output_->staging() : std::string(), comm_);
    const char* rounds = scene_.fracture->softening ? " Newton iteration(s)" : " round(s)";
    const auto sink = [&](const LoadStep& s, const StepState& state) {
      progress_("step " + std::to_string(s.step) + ": load factor " + std::to_string(s.load_factor) + ", " +
                std::to_string(s.broken_step) + " bonds broken in " + std::to_string(s.rounds) + rounds);
      fracture_output_->record(s, state);
    };
    res_.fracture = run_load_steps(scene_, {*model_, *families_, rows_, system_}, bc_, u_, spec, sink, comm_);
    if (res_.fracture->growths > 0) {
      record_regions(), record_matrix();
      if (scene_.fem_coarsening > 1) record_coarsening();
    }
    fracture_files_ = fracture_output_->finish();
    res_.solve = res_.fracture->last_solve;
    // The load of the last step is the one u balances.
    const double lambda = res_.fracture->history.empty() ? 0.0 : res_.fracture->history.back().load_factor;
    bc_.value = scaled_copy(bc_.value, lambda);
    bc_.loads = scaled_copy(bc_.loads, lambda);
    res_.broken_bonds = families_->broken_bonds + res_.fracture->broken;
  }

  // The force across a cut, from the stored matrix or from bonds and elements; rows
  // farther from the cut than their reach have no columns across it.
  DoubleDouble crossing(bool pd_rows, double cut) const {
    const double reach = model().row_reach();
    if (matrix_free_) return matrix_free_crossing_force(*matrix_free_, pd_rows, u_columns_, cut, reach, 0);
    return crossing_force(model().grid, rows_, model().owned_is_pd, pd_rows, u_columns_, cut, reach, 0);
  }

  void diagnose() {
    const Model& m = model();
    // Node damage, zero everywhere unless bonds are broken (bond_state.hpp).
    damage_ = pd::node_damage(families_->list, families_->stencil);
    if (!scene_.cracks.empty() || scene_.fracture) {
      const DeviceView<double*> damage = damage_;
      double local_max = 0;
      Kokkos::parallel_reduce(
          "fempd::max_damage", RangePolicy(0, damage.extent(0)),
          KOKKOS_LAMBDA(const GO n, double& mx) { mx = damage(n) > mx ? damage(n) : mx; },
          Kokkos::Max<double>(local_max));
      res_.max_damage = max_over_ranks(local_max, comm_);
    }
    require_finite(u_, "displacement", m, comm_);
    require_finite(f_, "nodal force K u", m, comm_);
    res_.equilibrium = scene_.job == JobType::ImposedDisplacement
                           ? imposed_equilibrium(f_, m.dim(), comm_)
                           : static_equilibrium(f_, bc_, m, comm_, reactions_);

    // Where the imbalance sits: o = -K_c u (zero unless both FEM and PD are present).
    out_of_balance_ = OutOfBalanceForce(m, *families_, comm_)(u_);
    res_.out_of_balance = out_of_balance_sums(out_of_balance_, m.owned_is_pd, m.dim(), comm_);

    progress_("diagnostics");
    for (double cut : transition_cuts(scene_, m)) {
      TransitionReport t;
      t.x = cut;
      t.fem_force = compensated_sum_over_ranks(crossing(false, cut), comm_);
      t.pd_flux = compensated_sum_over_ranks(crossing(true, cut), comm_);
      res_.transitions.push_back(t);
    }
    // A static run's sums are as exact as its solve: the round-off floor, or the
    // residual the solver stopped at where that is larger.
    const double solve_accuracy =
        res_.solve ? std::max(res_.solve->round_off_floor, res_.solve->relative_residual) : 0.0;
    res_.verdict = equilibrium_verdict(res_.equilibrium, res_.transitions, solve_accuracy);
  }

  void record_peak_memory() {
    const double mine = peak_rss_mb();
    res_.peak_rss_mb.resize(mpi_size(comm_));
    MPI_Allgather(&mine, 1, MPI_DOUBLE, res_.peak_rss_mb.data(), 1, MPI_DOUBLE, comm_);
  }

  // Into the staging folder; moved in as a set, summary.json last (output_set.hpp).
  void write_output() {
    const Model& m = model();
    const std::string& dir = output_->staging();
    const auto t_output = std::chrono::steady_clock::now();
    std::vector<std::string> files;
    if (scene_.output.csv) write_node_csv(res_, dir, comm_), files.push_back("nodes.csv");
    if (scene_.output.vtu || scene_.output.exodus) {
      const NodePiece piece = make_node_piece(m, fields(), comm_);
      if (scene_.output.exodus && !(fracture_output_ && fracture_output_->wrote_exodus())) {
        // A static solve or an imposed field is one step, at load factor 1.
        ExodusSeries series(dir, m.grid, piece, comm_);
        series.write_step(1.0, piece);
        series.close();
        for (const std::string& name : ExodusSeries::file_names(mpi_size(comm_))) files.push_back(name);
      }
      if (scene_.output.vtu) {
        write_vtu(m.grid, piece, dir, comm_);
        for (const std::string& name : vtu_file_names(mpi_size(comm_))) files.push_back(name);
      }
    }
    files.insert(files.end(), fracture_files_.begin(), fracture_files_.end());
    if (scene_.output.matrix && system_ && scene_.job == JobType::Static) {
      system_->write_system(dir, bc_.fixed, bc_.value, bc_.loads, u_);
      for (const char* name : {"matrix.mtx", "rhs.mtx", "solution.mtx", "near_null_space.mtx"}) files.push_back(name);
    }
    res_.timing.output = max_over_ranks(seconds_since(t_output), comm_);
    res_.timing.total = max_over_ranks(seconds_since(t_start_), comm_);
    write_summary_json(scene_, res_, dir, comm_);
    files.push_back("summary.json");
    output_->commit(files);
  }

  const Scene& scene_;
  const MPI_Comm comm_;
  const RunOptions& options_;
  const Progress progress_;
  const std::chrono::steady_clock::time_point t_start_;
  RunResult res_;
  bool gathers_ = false;
  std::optional<OutputSet> output_;
  std::optional<Model> model_;
  std::optional<Families> families_;  // FractureOutput keeps references to model_ and families_
  // The operator: stored rows and their linear system, or (an imposed field) matrix-free rows.
  CoupledRows rows_;
  std::unique_ptr<LinearSystem> system_;
  std::optional<MatrixFreeRows> matrix_free_;
  BoundaryConditions bc_;
  // Owned dofs, except u_columns_ (the rows' columns: owned then ghost nodes).
  DeviceView<double*> u_, u_columns_, f_, reactions_, damage_, out_of_balance_;
  std::optional<FractureOutput> fracture_output_;
  std::vector<std::string> fracture_files_;  // written during the load steps
};

RunResult run_scene(const Scene& scene, MPI_Comm comm, const RunOptions& options) {
  return SceneRun(scene, comm, options).run();
}

}  // namespace fempd
