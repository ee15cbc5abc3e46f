// Re-solve benchmark (issue #13): after one breaking round, the solve fempd's load
// stepping does (src/app/load_stepping.cpp: warm start from the state before the
// round, the preconditioner built for the unbroken matrix) against a fresh solve of
// the same system (new preconditioner, zero start), alternating, medians.
//
//   mpirun -np 2 build/bin/fempd_bench_resolve inputs/plate2d_fracture.yaml --repeats 5
//     [--set key=value ...] [--csv out.csv]
//
// The scene must have a `fracture:` section. The load factor is the one at which the
// most stretched breakable bond reaches 1.02 s0 (the elastic solution scales with the
// load: one solve at load factor 1 finds it); the round breaks every bond past s0
// (as `break: all` does). Both solves must pass fempd's true-residual check and give
// the same u to the solver's accuracy, or the benchmark fails.
// Third, alternating with them: the same re-solve at fracture.round_tolerance (the
// scene's, 1e-7 by default), which is what the load stepping does between the rounds
// of a step (src/results/fracture_result.hpp, kRoundDecisionMargin): with the largest
// change of a bond's s / s0 from it to the fresh solution, and the bonds it leaves
// within the decision margin of s0 (which it could not decide).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bc/boundary_conditions.hpp"
#include "app/load_stepping.hpp"
#include "bench_ranks.hpp"
#include "kokkos_kernels/bond_failure.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "core/runtime.hpp"
#include "linalg/linear_system.hpp"
#include "model/fem_coarsening.hpp"
#include "model/model.hpp"
#include "results/fracture_result.hpp"

using namespace fempd;

namespace {

using bench::timed;

struct Options {
  std::string scene;
  int repeats = 5;
  std::string csv;
  std::vector<std::string> sets;
};

double norm2(const DeviceView<double*>& v, MPI_Comm comm) {
  double local = 0;
  Kokkos::parallel_reduce(
      "bench::norm2", RangePolicy(0, v.extent(0)), KOKKOS_LAMBDA(const GO d, double& s) { s += v(d) * v(d); }, local);
  return std::sqrt(plain_sum_over_ranks(local, comm));
}

double difference_norm(const DeviceView<double*>& a, const DeviceView<double*>& b, MPI_Comm comm) {
  double local = 0;
  Kokkos::parallel_reduce(
      "bench::diff2", RangePolicy(0, a.extent(0)),
      KOKKOS_LAMBDA(const GO d, double& s) { s += (a(d) - b(d)) * (a(d) - b(d)); }, local);
  return std::sqrt(plain_sum_over_ranks(local, comm));
}

}  // namespace

int main(int argc, char** argv) {
  use_huge_pages(argv);
  Runtime runtime(&argc, &argv);
  const MPI_Comm comm = runtime.comm();
  const bool root = mpi_rank(comm) == 0;
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k.rfind("--", 0) != 0) {
      opt.scene = k;
      continue;
    }
    if (i + 1 >= argc) {
      if (root) std::fprintf(stderr, "fempd_bench_resolve: %s needs a value\n", k.c_str());
      return 2;
    }
    const std::string v = argv[++i];
    if (k == "--repeats") opt.repeats = std::stoi(v);
    else if (k == "--csv") opt.csv = v;
    else if (k == "--set") opt.sets.push_back(v);
    else {
      if (root) std::fprintf(stderr, "fempd_bench_resolve: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  try {
    require(!opt.scene.empty(), "name a scene with a fracture: section");
    SceneOptions so;
    so.overrides = opt.sets;
    const Scene scene = load_scene(opt.scene, so);
    require(scene.fracture.has_value() && scene.job == JobType::Static, "the scene needs a static job and fracture:");
    const double s0 = scene.fracture->critical_stretch;
    const Model model = build_model(scene, comm);
    const Families families = build_families(model, comm);
    const CoupledRowsInput input = rows_input(model, families);
    CoupledRows rows = assemble_coupled_rows(input);
    // Two operators on the same arrays: one keeps the unbroken matrix's preconditioner
    // (as the load stepping does), the other builds a new one at every solve.
    LinearSystem stepping(comm, model.dim(), model.num_nodes(), rows);
    LinearSystem fresh(comm, model.dim(), model.num_nodes(), rows);
    const BoundaryConditions bc = build_boundary_conditions(scene, model);
    if (scene.fem_coarsening > 1) {  // coarse elements, as run_scene ties them
      const NodeTies ties = tie_coarse_cells(model, scene, bc.fixed, bc.loads, comm);
      stepping.tie_nodes(ties);
      fresh.tie_nodes(ties);
    }
    const GO n_dofs = model.owned_dofs();
    SolverSpec spec = scene.solver;

    // The elastic solution at load factor 1 and the load factor of the first breaking round.
    DeviceView<double*> u1("bench::u1", n_dofs);
    SolveOptions keep;
    keep.keep_preconditioner = true;
    const SolveReport first = stepping.solve(spec, bc.fixed, bc.value, bc.loads, u1, keep);
    require(first.converged, "the elastic solve failed: " + first.solver_status);
    pd::StretchInput stretch = stretch_input(model, families, rows.columns);
    stretch.u_col = stepping.to_columns(u1);
    const double peak1 = max_over_ranks(pd::peak_stretch_ratio(stretch, s0).breakable, comm);
    require(peak1 > 0, "no breakable bond is stretched at load factor 1");
    const double lambda = 1.02 / peak1;
    const DeviceView<double*> value = scaled_copy(bc.value, lambda), loads = scaled_copy(bc.loads, lambda);
    const DeviceView<double*> before = scaled_copy(u1, lambda);  // the state the round starts from
    stretch.u_col = stepping.to_columns(before);
    long long broken = 0;
    const double round_s = timed(comm, [&] {
      broken = sum_over_ranks(pd::break_stretched_bonds(stretch, s0, 1.0), comm);
      refill_after_breaking(model, families, rows, comm);
    });
    require(broken > 0, "the round broke no bond");

    // The re-solve's starting residual: a solve that stops at once (tolerance 1) reports
    // the true residual of its starting point.
    double start_residual = 0;
    {
      SolverSpec probe = spec;
      probe.tolerance = 1.0;
      DeviceView<double*> u0("bench::u0", n_dofs);
      Kokkos::deep_copy(u0, before);
      SolveOptions at_once = keep;
      at_once.warm_start = true;
      at_once.reuse_preconditioner = true;
      start_residual = stepping.solve(probe, bc.fixed, value, loads, u0, at_once).relative_residual;
    }
    const double round_tol = scene.fracture->round_tolerance > 0 ? scene.fracture->round_tolerance : spec.tolerance;
    const SolverSpec loose = round_solver(spec, round_tol);  // as the load stepping solves
    std::vector<double> t_fresh, t_resolve, t_setup, t_loose;
    int it_fresh = 0, it_resolve = 0, it_loose = 0;
    DeviceView<double*> u_fresh("bench::u_fresh", n_dofs), u_resolve("bench::u_resolve", n_dofs),
        u_loose("bench::u_loose", n_dofs);
    for (int r = 0; r < opt.repeats; ++r) {
      SolveReport rf, rr;
      Kokkos::deep_copy(u_fresh, 0.0);
      t_fresh.push_back(timed(comm, [&] { rf = fresh.solve(spec, bc.fixed, value, loads, u_fresh, SolveOptions{}); }));
      t_setup.push_back(max_over_ranks(rf.setup_seconds, comm));
      Kokkos::deep_copy(u_resolve, before);
      SolveOptions again = keep;
      again.warm_start = true;
      again.reuse_preconditioner = true;
      t_resolve.push_back(timed(comm, [&] { rr = stepping.solve(spec, bc.fixed, value, loads, u_resolve, again); }));
      SolveReport rl;
      Kokkos::deep_copy(u_loose, before);
      t_loose.push_back(timed(comm, [&] { rl = stepping.solve(loose, bc.fixed, value, loads, u_loose, again); }));
      require(rf.converged && rr.converged && rl.converged, "a solve missed the true-residual check");
      require(rr.preconditioner_reused && rl.preconditioner_reused && !rf.preconditioner_reused,
              "the solves did not reuse as asked");
      it_fresh = rf.iterations, it_resolve = rr.iterations, it_loose = rl.iterations;
    }
    // The loose re-solve against the fresh solution, in s / s0 (the decision's scale).
    DeviceView<double*> change("bench::change", n_dofs);
    Kokkos::parallel_for(
        "bench::change", RangePolicy(0, n_dofs), KOKKOS_LAMBDA(const GO d) { change(d) = u_loose(d) - u_fresh(d); });
    stretch.u_col = stepping.to_columns(u_fresh);
    const double loose_error = max_over_ranks(pd::peak_stretch_ratio_change(stretch, stepping.to_columns(change), s0), comm);
    stretch.u_col = stepping.to_columns(u_loose);
    const long long undecided = sum_over_ranks(pd::count_stretch_ratios_near_one(stretch, s0, kRoundDecisionMargin), comm);
    const double unorm = norm2(u_fresh, comm), diff = difference_norm(u_fresh, u_resolve, comm) / unorm;
    require(diff < 1e-6, "the two solves disagree: ||u_fresh - u_resolve|| / ||u|| = " + std::to_string(diff));
    const double f = bench::median(t_fresh), s = bench::median(t_setup), re = bench::median(t_resolve),
                 lo = bench::median(t_loose);
    if (root) {
      if (scene.fem_coarsening > 1)
        std::printf("coarse elements (k = %d): %lld dofs solved\n", scene.fem_coarsening, stepping.solved_dofs());
      std::printf("dofs %lld, ranks %d, load factor %.6g, broken %lld bonds (of %lld) in one round (%.3g s)\n",
                  (long long)model.num_dofs(), mpi_size(comm), lambda, broken, (long long)families.bonds, round_s);
      std::printf("fresh    : %.4g s (setup %.4g s), %d iterations\n", f, s, it_fresh);
      std::printf("re-solve : %.4g s, %d iterations from a relative residual of %.2e\n", re, it_resolve,
                  start_residual);
      std::printf("ratio    : %.3f   (||u_fresh - u_resolve|| / ||u|| = %.2e)\n", re / f, diff);
      std::printf("re-solve at round tolerance %.0e: %.4g s, %d iterations, ratio %.3f; s / s0 within %.2e of "
                  "the fresh solution's, %lld bond(s) within %.0e of s0\n",
                  round_tol, lo, it_loose, lo / f, loose_error, undecided, kRoundDecisionMargin);
      if (!opt.csv.empty()) {
        std::ofstream out(opt.csv, std::ios::app);
        out.seekp(0, std::ios::end);
        if (out.tellp() == 0)
          out << "dofs,ranks,broken,round_s,fresh_s,setup_s,fresh_iterations,resolve_s,resolve_iterations,"
                 "start_residual,ratio,round_tolerance,loose_s,loose_iterations,loose_ratio,loose_stretch_error,"
                 "loose_undecided\n";
        out << model.num_dofs() << ',' << mpi_size(comm) << ',' << broken << ',' << round_s << ',' << f << ',' << s << ','
            << it_fresh << ',' << re << ',' << it_resolve << ',' << start_residual << ',' << re / f << ',' << round_tol
            << ',' << lo << ',' << it_loose << ',' << lo / f << ',' << loose_error << ',' << undecided << '\n';
      }
    }
  } catch (const Error& e) {
    if (root) std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
