#include "output/summary_json.hpp"

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "kokkos_kernels/softening_law.hpp"
#include "output/node_table.hpp"

namespace fempd {

namespace {
nlohmann::ordered_json numbers_or_null(const std::vector<double>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr));
  return a;
}
// fracture.softening.control (src/app/dissipation_step.hpp): null under load control.
nlohmann::ordered_json control_json(const FractureSpec& spec, const FractureResult& fr) {
  if (!spec.softening || !spec.softening->control) return nullptr;
  const FractureSpec::Softening::Control& c = *spec.softening->control;
  return {{"dissipation", c.dissipation},
          {"max_steps", c.steps},
          {"from_step", fr.dissipation_from_step > 0 ? nlohmann::ordered_json(fr.dissipation_from_step)
                                                     : nlohmann::ordered_json(nullptr)},
          {"steps", fr.dissipation_steps},
          {"halvings", fr.dissipation_cuts},
          {"held_load_steps", fr.dissipation_held_steps}};
}
}  // namespace

nlohmann::ordered_json summary_json(const Scene& scene, const RunResult& res) {
  using json = nlohmann::ordered_json;
  json j;
  j["scene"] = scene.path;
  j["variants"] = json::object();
  for (const auto& [param, value] : scene.variants) j["variants"][param] = value;
  j["parameters"] = json::object();
  for (const auto& [name, value] : scene.parameters) j["parameters"][name] = value;
  j["ranks"] = res.ranks;
  j["model"] = {{"dimension", res.dim},     {"nodes", res.nodes},
                {"fem_nodes", res.fem_nodes}, {"pd_nodes", res.pd_nodes},
                {"removed_nodes", res.removed_nodes},
                {"constrained_near_pd", res.constrained_near_pd},
                {"dofs", res.dofs},          {"elements", res.elements},
                {"bonds", res.bonds},        {"nnz", res.nnz >= 0 ? json(res.nnz) : json(nullptr)}};
  if (res.coarsening)
    j["model"]["fem_coarsening"] = {{"k", res.coarsening->k},
                                    {"coarse_elements", res.coarsening->coarse_elements},
                                    {"tied_nodes", res.coarsening->tied_nodes},
                                    {"solved_dofs", res.coarsening->solved_dofs},
                                    {"solved_nnz", res.coarsening->solved_nnz}};
  const bool lps = scene.peridynamics && scene.peridynamics->model == PeridynamicsSpec::Model::Lps;
  if (res.pd_nodes > 0 || scene.peridynamics)
    j["model"]["peridynamics"] = {{"model", lps ? "lps" : "bond"},
                                  {"horizon", res.horizon},
                                  {"m", res.m},
                                  {"micromodulus", lps ? json(nullptr) : json(res.micromodulus)},
                                  {"partial_volume", (scene.peridynamics->moment ? "moment:" : "") + to_string(scene.peridynamics->rule)},
                                  {"surface_correction", scene.peridynamics->surface_correction ? "energy" : "none"}};
  if (!scene.cracks.empty())
    j["model"]["cracks"] = {{"bonds_cut", res.bonds_cut},
                            {"broken_bonds", res.broken_bonds},
                            {"max_damage", res.max_damage}};
  if (res.fracture) {
    const FractureResult& fr = *res.fracture;
    const FractureSpec& spec = *scene.fracture;
    j["fracture"] = {{"critical_stretch", spec.critical_stretch},
                     {"fracture_energy", spec.fracture_energy ? json(*spec.fracture_energy) : json(nullptr)},
                     {"dissipation_ratio", spec.dissipation_ratio},
                     {"dissipation_lattice", spec.dissipation_lattice.empty() ? json(nullptr)
                                                                              : json(spec.dissipation_lattice)},
                     {"steps", fr.history.size()},
                     {"stop", fr.stop},
                     {"failed", fr.failed},
                     {"peak_load", fr.peak_load},
                     {"peak_step", fr.peak_step},
                     {"peak_load_factor", fr.peak_step > 0 ? json(fr.history[fr.peak_step - 1].load_factor) : json(nullptr)},
                     {"broken_bonds", res.broken_bonds},
                     {"max_damage", res.max_damage},
                     {"dissipated_energy", fr.dissipated},
                     {"new_crack_area", fr.new_crack_area},
                     {"dissipated_over_G0_area", spec.fracture_energy && fr.new_crack_area > 0
                                                     ? json(fr.dissipated / (*spec.fracture_energy * fr.new_crack_area))
                                                     : json(nullptr)},
                     {"large_steps", fr.large_steps},
                     {"damage_reached_fem", fr.reached_fem},
                     {"damage_reached_fem_step", fr.reached_fem_step > 0 ? json(fr.reached_fem_step) : json(nullptr)},
                     {"pd_nodes_added", fr.pd_added},
                     {"region_growths", fr.growths},
                     {"softening", spec.softening ? json({{"peak_stretch", spec.softening->law.s_peak},
                                                          {"final_stretch", spec.softening->law.s_final},
                                                          {"shape", spec.softening->law.bilinear() ? "bilinear" : "linear"},
                                                          {"kink", spec.softening->law.bilinear()
                                                                       ? json({{"stretch", spec.softening->law.s_kink},
                                                                               {"force_over_peak",
                                                                                spec.softening->law.f_kink / spec.softening->law.s_peak}})
                                                                       : json(nullptr)},
                                                          {"tolerance", spec.softening->tolerance},
                                                          {"newton_iterations", fr.newton_iterations},
                                                          {"softening_bonds", fr.softening_bonds},
                                                          {"bisections", fr.bisections},
                                                          {"relaxed_steps", fr.relaxed_steps},
                                                          {"relaxation_rounds", fr.relaxation_rounds},
                                                          {"control", control_json(spec, fr)}})
                                                  : json(nullptr)},
                     {"round_tolerance", spec.round_tolerance > 0 ? json(spec.round_tolerance) : json(nullptr)},
                     {"loose_resolves", fr.loose_solves},
                     {"tightened_solves", fr.tightened_solves},
                     {"round_stretch_error", fr.round_stretch_error},
                     {"round_decision_margin", fr.round_margin},
                     {"round_tolerance_dropped_step", fr.round_tolerance_dropped_step > 0
                                                          ? json(fr.round_tolerance_dropped_step)
                                                          : json(nullptr)}};
  }
  const EquilibriumReport& eq = res.equilibrium;
  j["equilibrium"] = {{"sum_f", numbers_or_null(eq.sum_f)},
                      {"sum_abs_f", numbers_or_null(eq.sum_abs_f)},
                      {"e_r", numbers_or_null(eq.e_r)},
                      {"sum_external", eq.is_static ? numbers_or_null(eq.sum_external) : json(nullptr)},
                      {"sum_reactions", eq.is_static ? numbers_or_null(eq.sum_reactions) : json(nullptr)}};
  if (eq.is_static && eq.has_moment)
    j["equilibrium"]["moment"] = {{"external", eq.moment_external},
                                  {"reactions", eq.moment_reactions},
                                  {"e_r", std::isfinite(eq.moment_e_r) ? json(eq.moment_e_r) : json(nullptr)}};
  if (eq.is_static) j["equilibrium"]["imbalance"] = numbers_or_null(eq.imbalance);
  j["equilibrium"]["balanced"] = res.verdict.balanced;
  j["equilibrium"]["verdict"] = res.verdict.text;
  j["equilibrium"]["out_of_balance"] = {{"fem_nodes", numbers_or_null(res.out_of_balance.fem)},
                                        {"pd_nodes", numbers_or_null(res.out_of_balance.pd)}};
  j["transitions"] = json::array();
  for (const TransitionReport& t : res.transitions)
    j["transitions"].push_back({{"x", t.x},
                                {"fem_force", t.fem_force},
                                {"pd_flux", t.pd_flux},
                                {"mismatch", std::isfinite(t.mismatch()) ? json(t.mismatch()) : json(nullptr)}});
  if (res.solve)
    j["solver"] = {{"method", res.solve->method},
                   {"iterations", res.solve->iterations},
                   {"setup_s", res.solve->setup_seconds},
                   {"relative_residual", res.solve->relative_residual},
                   {"backward_error", res.solve->backward_error},
                   {"at_round_off", res.solve->at_round_off},
                   {"round_off_floor", res.solve->round_off_floor},
                   {"converged", res.solve->converged},
                   {"status", res.solve->solver_status}};
  else
    j["solver"] = nullptr;
  j["memory"] = {{"peak_rss_mb", res.peak_rss_mb},
                 {"estimated_mb", {{"rank0", res.estimated_mb_rank0}, {"other_ranks", res.estimated_mb_per_rank}}},
                 {"matrix_bytes", res.matrix_bytes},
                 {"matrix_free", res.nnz < 0},
                 {"bytes_per_nonzero", res.nnz > 0 ? json(double(res.matrix_bytes) / double(res.nnz)) : json(nullptr)}};
  if (!res.partition.owned.empty())
    j["partition"] = {{"scheme", "bands of node ids"},
                      {"owned_nodes", res.partition.owned},
                      {"ghost_nodes", res.partition.ghosts},
                      {"neighbour_ranks", res.partition.neighbours},
                      {"largest_ghosts_per_owned", res.partition.largest_ghost_ratio()}};
  j["timing_s"] = {{"neighbors", res.timing.neighbors},
                   {"assembly", res.timing.assembly},
                   {"solve", res.timing.solve},
                   {"output", res.timing.output},
                   {"total", res.timing.total}};
  return j;
}

void write_summary_json(const Scene& scene, const RunResult& res, const std::string& dir,
                        MPI_Comm comm) {
  ensure_output_dir(dir, comm);
  const std::string path = dir + "/summary.json";
  write_on_root(comm, [&] {
    std::ofstream out(path);
    // Text that is not UTF-8 (refused in scenes, but file names come from the
    // system) is replaced, never a reason to lose the record of the run.
    out << summary_json(scene, res).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
    return bool(out);
  }, "cannot write '" + path + "'");
}

}  // namespace fempd
