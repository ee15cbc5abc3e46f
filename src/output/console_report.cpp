#include "output/console_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kokkos_kernels/softening_law.hpp"

namespace fempd {

namespace {
void print_vector(const char* label, const std::vector<double>& v) {
  const char* comp[3] = {"x", "y", "z"};
  std::printf("  %-14s", label);
  for (size_t c = 0; c < v.size(); ++c) {
    if (std::isfinite(v[c])) std::printf("  %s: % .6e", comp[c], v[c]);
    else std::printf("  %s: %13s", comp[c], "n/a");
  }
  std::printf("\n");
}
}  // namespace

void print_report(const Scene& scene, const RunResult& res, const std::string& out_dir) {
  std::printf("fempd: %s%s%s on %d rank(s)\n", scene.path.c_str(),
              scene.variants.empty() ? "" : ", ", scene.variant_label().c_str(), res.ranks);
  std::printf("model: %dD, %lld nodes (%lld FEM, %lld PD", res.dim, res.nodes, res.fem_nodes, res.pd_nodes);
  if (res.removed_nodes > 0) std::printf(", %lld in cut-outs", res.removed_nodes);
  std::printf("), %lld dofs, %lld elements, %lld bonds, ", res.dofs, res.elements, res.bonds);
  if (res.nnz >= 0) std::printf("%lld nonzeros\n", res.nnz);
  else std::printf("matrix-free\n");
  if (res.coarsening)
    std::printf("coarse elements: %lld of %d x %d cells, %lld nodes tied to their corners; solved %lld dofs, "
                "%lld nonzeros\n",
                res.coarsening->coarse_elements, res.coarsening->k, res.coarsening->k, res.coarsening->tied_nodes,
                res.coarsening->solved_dofs, res.coarsening->solved_nnz);
  if (res.pd_nodes > 0) {
    const std::string rule = (scene.peridynamics->moment ? "moment on " : "") + to_string(scene.peridynamics->rule);
    if (scene.peridynamics->model == PeridynamicsSpec::Model::Lps && res.dim == 1)  // 1D: no nu
      std::printf("peridynamics: state-based (LPS), delta = %.6g (m = %.6g), partial volume %s\n", res.horizon,
                  res.m, rule.c_str());
    else if (scene.peridynamics->model == PeridynamicsSpec::Model::Lps)
      std::printf("peridynamics: state-based (LPS, nu = %.6g), delta = %.6g (m = %.6g), partial volume %s\n",
                  scene.material.nu, res.horizon, res.m, rule.c_str());
    else
      std::printf("peridynamics: delta = %.6g (m = %.6g), c = %.6g, partial volume %s%s\n", res.horizon, res.m,
                  res.micromodulus, rule.c_str(),
                  scene.peridynamics->surface_correction ? ", surface correction (energy)" : "");
  }
  if (!scene.cracks.empty())
    std::printf("cracks: %zu, %lld bonds broken, largest node damage %.3f\n", res.bonds_cut.size(),
                res.broken_bonds, res.max_damage);
  if (res.fracture && scene.fracture->fracture_energy) {
    const FractureSpec& spec = *scene.fracture;
    if (spec.dissipation_ratio != 1)
      std::printf("fracture: critical stretch s0 = %.6g from G0 = %.6g, divided by sqrt(%.6g) for growth "
                  "(fracture.dissipation_ratio%s%s)\n", spec.critical_stretch, *spec.fracture_energy,
                  spec.dissipation_ratio, spec.dissipation_lattice.empty() ? "" : ": measured for ",
                  spec.dissipation_lattice.c_str());
    else
      std::printf("fracture: critical stretch s0 = %.6g from G0 = %.6g\n", spec.critical_stretch,
                  *spec.fracture_energy);
  }
  if (res.fracture)
    std::printf("fracture: %zu load step(s), %s; peak load %.6g at step %d, %lld bonds broken, dissipated %.6g "
                "by a new crack of area %.4g%s\n",
                res.fracture->history.size(), res.fracture->stop.c_str(), res.fracture->peak_load,
                res.fracture->peak_step, res.broken_bonds, res.fracture->dissipated, res.fracture->new_crack_area,
                !res.fracture->reached_fem ? ""
                : scene.fracture->softening
                    ? " (warning: bonds with a FEM end were stretched past the peak stretch and do not soften: "
                      "widen regions.pd to hold the zone of softening bonds)"
                : scene.fracture->grow_pd
                    ? " (warning: bonds with a FEM end were stretched past s0 and kept: lower "
                      "fracture.grow_pd.strain or raise its margin)"
                    : " (warning: bonds with a FEM end were stretched past s0 and kept: widen regions.pd, or let "
                      "it grow with fracture.grow_pd)");
  if (res.fracture && scene.fracture->softening) {
    const pd::SofteningLaw& law = scene.fracture->softening->law;
    char kink[96] = "";
    if (law.bilinear())
      std::snprintf(kink, sizeof kink, ", kink at %.6g with %.3g of the peak force", law.s_kink,
                    law.f_kink / law.s_peak);
    std::printf("fracture: softening bonds (peak stretch %.6g%s, broken at %.6g): %lld Newton iterations, %d "
                "bisected step(s), %d step(s) ended by %lld rounds at a fixed load; %lld bonds softening at the "
                "end\n",
                law.s_peak, kink, law.s_final, res.fracture->newton_iterations, res.fracture->bisections,
                res.fracture->relaxed_steps, res.fracture->relaxation_rounds, res.fracture->softening_bonds);
    if (const auto& control = scene.fracture->softening->control) {
      if (res.fracture->dissipation_from_step > 0)
        std::printf("fracture: dissipation control from step %d: %d step(s) of at most %.3g dissipated (halved %d "
                    "time(s) where Newton stalled; %d step(s) held the load of Newton's best iterate instead)\n",
                    res.fracture->dissipation_from_step, res.fracture->dissipation_steps, control->dissipation,
                    res.fracture->dissipation_cuts, res.fracture->dissipation_held_steps);
      else
        std::printf("fracture: dissipation control never started: no bond reached its peak stretch\n");
    }
  }
  if (res.fracture && res.fracture->growths > 0)
    std::printf("fracture: the PD region grew %d time(s) by %lld nodes in all (fracture.grow_pd); the model "
                "above is the one the run ended on\n",
                res.fracture->growths, res.fracture->pd_added);
  if (res.fracture && res.fracture->loose_solves > 0)
    std::printf("fracture: %lld re-solve(s) at fracture.round_tolerance = %.3g, %lld continued to solver.tolerance "
                "(s / s0 off by at most %.2g; decision margin %.2g)\n",
                res.fracture->loose_solves, scene.fracture->round_tolerance, res.fracture->tightened_solves,
                res.fracture->round_stretch_error, res.fracture->round_margin);
  if (res.fracture && res.fracture->round_tolerance_dropped_step > 0)
    std::printf("fracture: warning: re-solves at fracture.round_tolerance = %.3g changed a bond's s / s0 by up "
                "to %.3g when continued to solver.tolerance; from step %d every solve was at solver.tolerance "
                "(lower fracture.round_tolerance)\n",
                scene.fracture->round_tolerance, res.fracture->round_stretch_error,
                res.fracture->round_tolerance_dropped_step);
  if (res.fracture && !res.fracture->large_steps.empty()) {
    std::string steps;
    for (int s : res.fracture->large_steps) steps += (steps.empty() ? "" : ", ") + std::to_string(s);
    std::printf("fracture: warning: load step(s) %s each broke more than %.3g %% of the bonds (refine the load "
                "factors there, or the crack ran unstably; fracture.step_warning_fraction)\n",
                steps.c_str(), 100 * scene.fracture->step_warning_fraction);
  }
  if (res.solve)
    std::printf("solve: %s, %d iteration(s), true relative residual %.3e, backward error %.1e%s%s%s\n",
                res.solve->method.c_str(), res.solve->iterations, res.solve->relative_residual,
                res.solve->backward_error,
                res.solve->at_round_off ? " (accepted: at the round-off floor, see docs/stability.md)" : "",
                res.solve->at_round_off ? "; " : "",
                res.solve->at_round_off ? res.solve->solver_status.c_str() : "");
  const EquilibriumReport& eq = res.equilibrium;
  std::printf("equilibrium (%s):\n", eq.is_static ? "static: e_r = (sum F_ext + sum R) / |sum F_ext|"
                                                  : "imposed u: e_r = sum f / (0.5 sum |f|)");
  print_vector("sum f", eq.sum_f);
  print_vector("sum |f|", eq.sum_abs_f);
  if (eq.is_static) {
    print_vector("sum F_ext", eq.sum_external);
    print_vector("sum R", eq.sum_reactions);
  }
  print_vector("e_r", eq.e_r);
  if (eq.is_static) {
    print_vector("imbalance", eq.imbalance);
    std::printf("  (imbalance = (sum F_ext + sum R) / max over components of (sum |F_ext| + sum |R|); below ~%.0e it is round-off: "
                "eps ||K|| ||u|| / ||F||, docs/stability.md)\n",
                res.solve ? res.solve->round_off_floor : 0.0);
  }
  // A model with thousands of PD boxes has thousands of transitions: summary.json
  // holds them all, the console the first few.
  constexpr size_t kShown = 10;
  for (size_t k = 0; k < res.transitions.size() && k < kShown; ++k) {
    const TransitionReport& t = res.transitions[k];
    std::printf("transition at x = %.6g: FEM force % .7f, PD force flux % .7f\n", t.x, t.fem_force, t.pd_flux);
  }
  if (res.transitions.size() > kShown)
    std::printf("  ... and %zu more transitions in summary.json\n", res.transitions.size() - kShown);
  std::printf("verdict: %s\n", res.verdict.text.c_str());
  std::printf("time: neighbours %.3g s, assembly %.3g s, solve %.3g s, output %.3g s, total %.3g s\n",
              res.timing.neighbors, res.timing.assembly, res.timing.solve, res.timing.output, res.timing.total);
  double peak = 0;
  for (double m : res.peak_rss_mb) peak = m > peak ? m : peak;
  const double estimated = std::max(res.estimated_mb_rank0, res.estimated_mb_per_rank);
  std::printf("memory: peak %.1f MB per rank (max; estimated %.0f MB before the run), ", peak, estimated);
  if (res.nnz > 0)
    std::printf("matrix %.1f MB, %.1f bytes per nonzero\n", res.matrix_bytes / 1e6, double(res.matrix_bytes) / res.nnz);
  else
    std::printf("no matrix stored\n");
  const PartitionCounts& part = res.partition;
  if (res.ranks > 1 && !part.owned.empty()) {
    int neighbours = 0;
    for (int n : part.neighbours) neighbours = n > neighbours ? n : neighbours;
    std::printf("partition: %d ranks in bands of node ids, ghost nodes up to %.3g x the owned ones, imports from "
                "up to %d rank(s)\n", res.ranks, part.largest_ghost_ratio(), neighbours);
  }
  if (!out_dir.empty()) {
    std::string files = out_dir + "/summary.json";
    if (scene.output.exodus) files += ", " + out_dir + (res.ranks == 1 ? "/fempd.e" : "/fempd.e.*");
    if (scene.output.vtu) files += ", " + out_dir + "/fempd.pvtu";
    if (scene.output.csv) files += ", " + out_dir + "/nodes.csv";
    std::printf("wrote %s\n", files.c_str());
  }
  std::fflush(stdout);
}

}  // namespace fempd
