#include "app/load_stepping.hpp"

#include <KokkosBlas1_scal.hpp>
#include <KokkosBlas1_update.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "app/dissipation_step.hpp"
#include "app/softening_step.hpp"
#include "kokkos_kernels/bond_failure.hpp"
#include "kokkos_kernels/bond_softening.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "diagnostics/equilibrium.hpp"
#include "kokkos_kernels/ordered_apply.hpp"
#include "model/fem_coarsening.hpp"
#include "model/region_growth.hpp"

namespace fempd {

DeviceView<double*> scaled_copy(const DeviceView<const double*>& v, double s) {
  DeviceView<double*> out("fempd::scaled", v.extent(0));
  Kokkos::parallel_for("fempd::scale_copy", RangePolicy(0, v.extent(0)), KOKKOS_LAMBDA(const GO d) { out(d) = s * v(d); });
  return out;
}

SolverSpec round_solver(const SolverSpec& solver, double round_tolerance) {
  SolverSpec loose = solver;
  loose.tolerance = round_tolerance;
  loose.residual_check = std::max(solver.residual_check, 10.0 * round_tolerance);
  return loose;
}

namespace {

// Under dissipation control the last load step ends this far (relative) past the
// elastic limit, so that one bond is on its softening branch (strictly past its
// peak stretch, as SofteningLaw::loading_tangent asks) for the first step of
// dissipation to step by.
constexpr double kElasticLimitOvershoot = 1e-9;

// The smallest step between consecutive load factors, the first from 0.
double smallest_increment(const std::vector<double>& factors) {
  double m = factors.empty() ? 0.0 : factors[0];
  for (size_t k = 1; k < factors.size(); ++k) m = std::min(m, factors[k] - factors[k - 1]);
  return m;
}

// The stored energy 1/2 u . f and the potential energy 1/2 u . f - loads . u, f = K u
// (owned dofs; plain sums over ranks: the energy rise they feed is judged against the
// solver's accuracy, not round-off).
struct Energies {
  double stored = 0, potential = 0;
};
Energies energies(const DeviceView<const double*>& u, const DeviceView<const double*>& f,
                  const DeviceView<const double*>& loads, MPI_Comm comm) {
  double stored = 0, work = 0;
  Kokkos::parallel_reduce(
      "fempd::fracture::energies", RangePolicy(0, u.extent(0)),
      KOKKOS_LAMBDA(const GO d, double& e, double& w) {
        e += 0.5 * u(d) * f(d);
        w += loads(d) * u(d);
      },
      stored, work);
  Energies out;
  out.stored = plain_sum_over_ranks(stored, comm);
  out.potential = out.stored - plain_sum_over_ranks(work, comm);
  return out;
}

// The fields a finished step's sums read (owned dofs).
struct StepFields {
  DeviceView<const double*> loads, value, f, f_prev, u, u_prev, f_first, u_first, grip;
  DeviceView<const std::uint8_t*> fixed;
};
struct StepSums {
  double load[3] = {0, 0, 0}, reaction[3] = {0, 0, 0};  // per component; reactions at dofs prescribed non-zero
  double stored2 = 0, work2 = 0;  // 2 x stored energy, 2 x the step's work increment
  double grip_work = 0;           // sum R g over the dofs prescribed non-zero
};
// The sums as one array reduction (Kokkos' value_type[] protocol): per dof d of
// component c = d % dim.
struct StepSumsFunctor {
  using value_type = double[];
  using size_type = size_t;
  static constexpr size_type value_count = 9;  // load x y z, reaction x y z, stored2, work2, grip_work
  StepFields v;
  int dim;
  KOKKOS_INLINE_FUNCTION void operator()(const GO d, double* s) const {
    const int c = int(d % dim);
    s[c] += v.loads(d);
    if (v.fixed(d) && v.value(d) != 0.0) {
      s[3 + c] += v.f(d) - v.loads(d);
      s[8] += (v.f(d) - v.loads(d)) * v.grip(d);
    }
    s[6] += v.u(d) * v.f(d);
    // The work of the step: the elastic increment to its first solve (linear, so the
    // trapezoid is exact), then the breaking rounds at fixed load, where prescribed
    // displacements stay put and the applied loads do loads . du.
    s[7] += (v.f_first(d) + v.f_prev(d)) * (v.u_first(d) - v.u_prev(d)) + 2.0 * v.loads(d) * (v.u(d) - v.u_first(d));
  }
  KOKKOS_INLINE_FUNCTION void join(volatile double* a, const volatile double* b) const {
    for (size_type k = 0; k < value_count; ++k) a[k] += b[k];
  }
  KOKKOS_INLINE_FUNCTION void init(double* a) const {
    for (size_type k = 0; k < value_count; ++k) a[k] = 0.0;
  }
};

StepSums step_sums(const StepFields& in, int dim, MPI_Comm comm) {
  double local[StepSumsFunctor::value_count];
  Kokkos::parallel_reduce("fempd::fracture::step_sums", RangePolicy(0, in.u.extent(0)), StepSumsFunctor{in, dim},
                          local);
  double all[StepSumsFunctor::value_count];
  MPI_Allreduce(local, all, int(StepSumsFunctor::value_count), MPI_DOUBLE, MPI_SUM, comm);
  StepSums out;
  for (int c = 0; c < 3; ++c) out.load[c] = all[c], out.reaction[c] = all[3 + c];
  out.stored2 = all[6], out.work2 = all[7], out.grip_work = all[8];
  return out;
}

// The crack grown under load (FractureResult::new_crack_area): the broken bonds' measure
// less the pre-cracks', over a straight cut's measure (kokkos_kernels/bond_state.hpp),
// times the section a 1D cut or 2D crack length stands for.
double grown_crack_area(const Scene& scene, const Model& model, const Families& families, MPI_Comm comm) {
  const int dim = model.dim();
  const double grown =
      compensated_sum_over_ranks(pd::broken_bond_measure(families.list, families.stencil), comm) -
      families.precrack_measure;
  // cut_bond_measure is per cut (1D), per unit length (2D), per unit area (3D).
  const double per_cut = pd::cut_bond_measure(families.stencil, dim, model.grid.dx);
  const double section = dim == 1 ? scene.material.area : dim == 2 ? scene.material.thickness : 1.0;
  return per_cut > 0 ? grown / per_cut * section : 0.0;
}

}  // namespace

// One column per load, reaction and imbalance component: x, y in 1D and 2D (y zero in
// 1D, so every 1D and 2D history reads alike), x, y, z in 3D.
std::string history_header(int dim) {
  auto components = [&](const std::string& name) {
    return name + "_x," + name + "_y" + (dim == 3 ? "," + name + "_z" : std::string());
  };
  return "step,load_factor,rounds,broken_step,broken_total," + components("load") + "," + components("reaction") +
         ",load_measure," + components("imbalance") +
         ",stored_energy,external_work,energy_rise,iterations,setups,seconds,pd_nodes,crack_area";
}

std::string history_row(const LoadStep& s, int dim) {
  const int n = dim == 3 ? 3 : 2;
  auto components = [&](const double* v, const char* format) {
    std::string out;
    char buf[32];
    for (int c = 0; c < n; ++c) {
      std::snprintf(buf, sizeof buf, format, c < dim ? v[c] : 0.0);
      out += (c > 0 ? "," : "") + std::string(buf);
    }
    return out;
  };
  char head[96], tail[224];
  std::snprintf(head, sizeof head, "%d,%.17g,%d,%lld,%lld", s.step, s.load_factor, s.rounds, s.broken_step,
                s.broken_total);
  std::snprintf(tail, sizeof tail, "%.17g,%.17g,%.3e,%d,%d,%.6g,%lld,%.17g", s.stored_energy, s.external_work,
                s.energy_rise, s.iterations, s.setups, s.seconds, s.pd_nodes, s.crack_area);
  char measure[32];
  std::snprintf(measure, sizeof measure, "%.17g", s.load_measure);
  return std::string(head) + "," + components(s.load, "%.17g") + "," + components(s.reaction, "%.17g") + "," +
         measure + "," + components(s.imbalance, "%.6e") + "," + tail;
}

FractureResult run_load_steps(const Scene& scene, const SteppedModel& state, const BoundaryConditions& bc,
                              const DeviceView<double*>& u, const SolverSpec& solver, const StepSink& sink,
                              MPI_Comm comm) {
  const FractureSpec& spec = *scene.fracture;
  Model& model = state.model;
  Families& families = state.families;
  CoupledRows& rows = state.rows;
  const int dim = model.dim();
  const GO n_dofs = model.owned_dofs();
  // fracture.softening: each bond's largest stretch, and the Newton solves' model
  // (src/app/softening_step.hpp); made before the stretch input reads the factors.
  std::optional<pd::SofteningLaw> law;
  pd::BondHistory history;
  if (spec.softening) {
    law = spec.softening->law;
    history = pd::make_bond_history(families.list);
  }
  pd::StretchInput stretch = stretch_input(model, families, rows.columns);
  std::optional<SofteningModel> softening;
  if (law) softening.emplace(SofteningModel{model, families, rows, *state.system, stretch, *law, history});
  PreconditionerReuse reuse;  // of every solve below: the load steps', their rounds' and Newton's
  DeviceView<double*> converged("fempd::fracture::converged", law ? n_dofs : 0);

  FractureResult out;
  DeviceView<double*> f("fempd::fracture::f", n_dofs), f_prev("fempd::fracture::f_prev", n_dofs),
      u_prev("fempd::fracture::u_prev", n_dofs), last("fempd::fracture::last", n_dofs),
      f_first("fempd::fracture::f_first", n_dofs), u_first("fempd::fracture::u_first", n_dofs),
      reactions("fempd::fracture::reactions", n_dofs);
  const auto fixed = bc.fixed;
  long long broken_total = 0;
  long long all_bonds = families.bonds;
  double grip_max = 0;  // the largest prescribed |g| at load factor 1
  {
    const auto g = bc.value;
    double local = 0;
    Kokkos::parallel_reduce(
        "fempd::fracture::grip", RangePolicy(0, n_dofs),
        KOKKOS_LAMBDA(const GO d, double& m) {
          const double a = fixed(d) ? Kokkos::Experimental::fabs(g(d)) : 0.0;
          m = a > m ? a : m;
        },
        Kokkos::Max<double>(local));
    grip_max = max_over_ranks(local, comm);
  }
  double work = 0;
  double crack_area = 0;  // the new crack's, at the end of the last step (LoadStep::crack_area)
  bool have_solution = false, solve_failed = false;
  double solved_lambda = 0;  // the load factor the current u solves
  // Re-solves after a breaking round at fracture.round_tolerance: a decision they cannot
  // take (within round_margin, src/results/fracture_result.hpp), and every step's end,
  // continue them to solver.tolerance.
  const SolverSpec loose = round_solver(solver, spec.round_tolerance);
  bool loose_on = spec.round_tolerance > solver.tolerance;
  double& round_margin = out.round_margin;  // 10x the largest stretch error measured, at least
  bool tighten = false;  // the next solve continues a loose one to solver.tolerance
  DeviceView<double*> change("fempd::fracture::change", n_dofs);
  // The load factors to apply; softening steps whose Newton solve does not converge
  // are bisected (a factor halfway from the last converged one is put first).
  std::vector<double> factors = spec.load_factors;
  const double min_increment = softening ? smallest_increment(spec.load_factors) / spec.softening->max_bisection : 0.0;
  // fracture.grow_pd: finite elements strained past `limit` turn PD, with the nodes within
  // the margin; the model, the families (their bonds' state carried), the rows and the
  // system are rebuilt. Returns the nodes added (0: nothing changed). Collective.
  const auto grow = [&](double limit, LoadStep& step) -> long long {
    const std::vector<long long> seeds = strained_fem_nodes(model, rows.columns, stretch.u_col, limit);
    const long long added = grow_pd_region(model, seeds, spec.grow_pd->margin * model.delta, spec.grow_pd->exclude, comm);
    if (added == 0) return 0;
    const Families before = families;  // views: the old families' bonds, for the history
    families = build_families(model, comm, &families);
    if (softening) history = pd::carry_bond_history(before.list, history, families.list);
    rows = assemble_coupled_rows(rows_input(model, families));
    state.system = std::make_unique<LinearSystem>(comm, dim, model.num_nodes(), rows);
    // Coarse elements: the blocks the region grew near turn fine again. K has every
    // fine row, so that is new ties alone (src/model/fem_coarsening.hpp).
    if (scene.fem_coarsening > 1) state.system->tie_nodes(tie_coarse_cells(model, scene, bc.fixed, bc.loads, comm));
    stretch = stretch_input(model, families, rows.columns);
    if (softening) softening.emplace(SofteningModel{model, families, rows, *state.system, stretch, *law, history});
    all_bonds = families.bonds;
    reuse.fresh_iterations = -1;  // a new matrix: a new preconditioner
    step.pd_added += added;
    out.pd_added += added;
    ++out.growths;
    return added;
  };
  // fracture.softening.control: load steps up to the elastic limit (the first bond at
  // its peak stretch; the model is linear before it, so the limit is the last elastic
  // state scaled), then (`dissipating`) each step's load factor is the one at which
  // it dissipates `tau` (src/app/dissipation_step.hpp): the scene's factors only bound
  // the run.
  const FractureSpec::Softening::Control* control =
      softening && spec.softening->control ? &*spec.softening->control : nullptr;
  bool dissipating = false;
  double tau = control ? control->dissipation : 0.0;
  const LoadPattern unit{fixed, bc.value, bc.loads};
  for (size_t k = 0; (dissipating || k < factors.size()) && out.stop.empty(); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    double lambda = dissipating ? solved_lambda : factors[k];  // dissipating: the solve finds it
    if (control && !dissipating && have_solution && out.softening_bonds == 0) {
      // Past the elastic limit? Then this step ends just past it (a step of
      // dissipation needs a bond on its softening branch to step by).
      const double peak = max_over_ranks(pd::peak_stretch_ratio(stretch, law->s_peak).breakable, comm);
      if (peak * lambda > solved_lambda) lambda = solved_lambda / peak * (1 + kElasticLimitOvershoot);
    }
    DeviceView<double*> value = scaled_copy(bc.value, lambda);
    DeviceView<double*> loads = scaled_copy(bc.loads, lambda);
    LoadStep step;
    // The potential energy of the last solve; the largest change from one solve to the next.
    double potential = 0, rise = -std::numeric_limits<double>::infinity(), first_stored = 0;
    bool energy_reference = false;  // `potential` is of this operator
    step.step = int(k) + 1;
    step.load_factor = lambda;
    // Every prescribed displacement and load is the load factor times its scene value,
    // and the last round broke nothing, so K is the one u solves: by linearity
    // u (lambda / solved_lambda) solves this step's system before any bond breaks. The
    // elastic steps then start converged, and a step that breaks bonds starts from the
    // elastic solution at its own load rather than the last step's.
    if (softening) Kokkos::deep_copy(converged, u);  // the last converged state (softening is not linear)
    if (have_solution && solved_lambda != 0.0 && lambda != solved_lambda) KokkosBlas::scal(u, lambda / solved_lambda, u);
    if (softening) {
      // Bonds soften: the step is one Newton solve (src/app/softening_step.hpp).
      // Newton stalls where the crack runs: bisect the increment, and at the smallest
      // one end the step by rounds at the fixed load; under dissipation control take
      // the step of the dissipation instead (src/app/dissipation_step.hpp), its
      // dissipation halved where Newton stalls. Where the PD region grows, the load is
      // solved again on the new model (no bisection then: the load is the one just
      // solved).
      bool regrown = false, bisected = false;
      // A converged state: its bonds counted, the PD region grown from it.
      const auto converged_at = [&](const SofteningStepReport& r) {
        have_solution = true;
        solved_lambda = lambda;
        step.broken_step += r.broken;
        broken_total += r.broken;
        out.softening_bonds = r.softening;
        rise = 0;
        first_stored = 0;
        stretch.u_col = state.system->to_columns(u);
        // Elements strained towards the peak stretch (bonds soften past it) turn PD.
        regrown = spec.grow_pd && grow(spec.grow_pd->strain * softening->law.s_peak, step) > 0;
        if (regrown) Kokkos::deep_copy(converged, u);  // the state to fall back on, on the new model
      };
      const auto count = [&](const SofteningStepReport& r) {
        out.relaxation_rounds += r.relaxation_rounds;
        if (r.relaxed) ++out.relaxed_steps;
        step.iterations += r.iterations;
        step.setups += r.setups;
        step.rounds += r.newton_iterations;
        out.last_solve = r.last_solve;
        out.newton_iterations += r.newton_iterations;
      };
      if (dissipating) {
        DissipationStepReport r;
        while (true) {
          const bool smallest = !(0.5 * tau >= control->dissipation / spec.softening->max_bisection);
          r = solve_dissipation_step(*softening, solver, unit, u, solved_lambda, tau, spec.max_rounds,
                                     spec.softening->tolerance, smallest, reuse, comm);
          count(r.step);
          if (r.step.converged) break;
          Kokkos::deep_copy(u, converged);
          restore_softening_state(*softening, u, comm);
          if (smallest || r.step.linear_failure || r.no_dissipation) {
            out.failed = r.step.linear_failure;
            solve_failed = true;
            char why[120];
            std::snprintf(why, sizeof why, "load factor %.6g, dissipating %.3g a step: ", solved_lambda, tau);
            out.stop = why + r.step.why;
            break;
          }
          tau *= 0.5;
          ++out.dissipation_cuts;
        }
        if (solve_failed) break;
        ++out.dissipation_steps;
        if (r.held_load) ++out.dissipation_held_steps;
        lambda = r.load_factor;
        step.load_factor = lambda;
        value = scaled_copy(bc.value, lambda);
        loads = scaled_copy(bc.loads, lambda);
        // Quick steps earn back a halved dissipation (Verhoosel et al.'s rule of thumb:
        // the step follows the Newton iterations it took).
        if (r.step.newton_iterations <= 4) tau = std::min(2.0 * tau, control->dissipation);
        converged_at(r.step);
      }
      for (bool at_load = !dissipating || regrown; at_load;) {
        const bool smallest = regrown || !(lambda - solved_lambda > min_increment);
        const SofteningStepReport r =
            solve_softening_step(*softening, solver, fixed, value, loads, u, spec.max_rounds,
                                 spec.softening->tolerance, smallest, reuse, comm);
        count(r);
        if (!r.converged) {
          Kokkos::deep_copy(u, converged);
          restore_softening_state(*softening, u, comm);
          if (!r.linear_failure && !smallest) {
            factors.insert(factors.begin() + std::ptrdiff_t(k), 0.5 * (solved_lambda + lambda));
            ++out.bisections;
            bisected = true;
            break;
          }
          solve_failed = true;
          out.failed = r.linear_failure && have_solution;  // a body come apart; not a Newton stall
          out.stop = "load factor " + std::to_string(lambda) + ": " + r.why;
          break;
        }
        converged_at(r);
        at_load = regrown;
      }
      if (bisected) {
        --k;  // the loop's ++k comes back to the new factor (k wraps at 0 and back: unsigned)
        continue;
      }
      if (solve_failed) break;
      // Damage at the transition: bonds with a FEM end (which never soften) past s_peak.
      if (!out.reached_fem &&
          max_over_ranks(pd::peak_stretch_ratio(stretch, softening->law.s_peak).fem_end, comm) >= 1.0)
        out.reached_fem = true, out.reached_fem_step = step.step;
      if (control && !dissipating && out.softening_bonds > 0) {
        dissipating = true;  // from the next step on
        out.dissipation_from_step = step.step + 1;
      }
    } else {
      while (true) {
        Kokkos::deep_copy(last, u);  // the state to fall back on
        // After the first solve: start from the last u, and keep the preconditioner
        // while it serves (a few broken bonds change K little; src/linalg/
        // preconditioner_reuse.hpp). A solver that breaks down before there is a state
        // to keep is the run's error.
        // The elastic increment (no round yet) is solved tight: its state is the step's
        // reference for work and energy.
        const bool tight = !loose_on || step.rounds == 0 || tighten;
        const bool continues_loose = tighten;
        tighten = false;
        const SolveReport report = solve_reusing(*state.system, tight ? solver : loose, fixed, value, loads, u, last,
                                                 have_solution, reuse, step.iterations, step.setups, !have_solution);
        out.last_solve = report;
        if (!report.converged) {
          // After bonds broke the body may have come apart: the last converged state
          // stands, and this step gets no row (its u does not balance its matrix).
          Kokkos::deep_copy(u, last);
          solve_failed = true;
          out.failed = have_solution;
          out.stop = "the solve failed at load factor " + std::to_string(lambda) + " after " +
                     std::to_string(step.rounds) + " breaking round(s) (" + report.solver_status +
                     "): the body has come apart or lost its supports";
          break;
        }
        have_solution = true;
        solved_lambda = lambda;
        // A loose re-solve that met solver.tolerance anyway is as good as a tight one.
        const bool accurate = tight || report.relative_residual <= solver.tolerance;
        if (!tight) ++out.loose_solves;
        stretch.u_col = state.system->to_columns(u);
        if (continues_loose) {
          // What the continuation changed: the loose state's error in s / s0.
          KokkosBlas::update(1.0, u, -1.0, last, 0.0, change);
          const double error = max_over_ranks(
              pd::peak_stretch_ratio_change(stretch, state.system->to_columns(change), spec.critical_stretch), comm);
          ++out.tightened_solves;
          out.round_stretch_error = std::max(out.round_stretch_error, error);
          round_margin = std::max(round_margin, 10.0 * error);
          if (loose_on && round_margin > kMaxRoundDecisionMargin) {
            loose_on = false;
            out.round_tolerance_dropped_step = step.step;
          }
        }
        if (spec.grow_pd) {
          // Elements strained towards s0 turn PD before any bond breaks near them; the
          // solve is then redone at this load on the new model, from this u.
          const double limit = spec.grow_pd->strain * spec.critical_stretch;
          if (!accurate) {
            // Certain only if no element lies within the margin of the threshold.
            const auto count = [&](double l) {
              return sum_over_ranks((long long)strained_fem_nodes(model, rows.columns, stretch.u_col, l).size(), comm);
            };
            if (count(limit * (1 - round_margin)) != count(limit * (1 + round_margin))) {
              tighten = true;
              continue;
            }
          }
          if (grow(limit, step) > 0) {
            energy_reference = false;  // the potential of another operator
            continue;
          }
        }
        {
          state.system->apply(u, f);  // f is the step's scratch until its end
          const Energies e = energies(u, f, loads, comm);
          // A continuation refines the same state: no rise between the two.
          if (step.rounds > 0 && energy_reference && !continues_loose) rise = std::max(rise, e.potential - potential);
          else if (step.rounds == 0) {
            first_stored = e.stored;
            // The end of the step's elastic increment; its grip forces are the tied
            // model's (coarse elements), as the step's end ones are below.
            state.system->gather_tied_forces(f);
            Kokkos::deep_copy(f_first, f);
            Kokkos::deep_copy(u_first, u);
          }
          potential = e.potential;
          energy_reference = true;
        }
        const pd::StretchPeak local = pd::peak_stretch_ratio(stretch, spec.critical_stretch);
        // The FEM-end peak feeds a warning set once, and a loose state's certainty.
        const double peak = max_over_ranks(local.breakable, comm);
        const double fem_peak = !accurate || !out.reached_fem ? max_over_ranks(local.fem_end, comm) : 0.0;
        if (!accurate) {
          // A loose state decides only what it decides with certainty; the step's end and
          // bonds near s0 (either side) wait for the tight solution.
          const long long near =
              sum_over_ranks(pd::count_stretch_ratios_near_one(stretch, spec.critical_stretch, round_margin), comm);
          if (!(peak >= 1.0) || near > 0 || std::fabs(fem_peak - 1.0) < round_margin) {
            tighten = true;
            continue;
          }
        }
        if (!out.reached_fem && fem_peak >= 1.0) out.reached_fem = true, out.reached_fem_step = step.step;
        if (!(peak >= 1.0)) break;
        if (step.rounds >= spec.max_rounds) {
          out.stop = "fracture.max_rounds = " + std::to_string(spec.max_rounds) + " breaking rounds at load factor " +
                     std::to_string(lambda) + " did not reach a state without overstretched bonds";
          break;
        }
        const double floor = spec.rule == FractureSpec::Break::All ? 1.0 : peak;
        const long long broken = sum_over_ranks(pd::break_stretched_bonds(stretch, spec.critical_stretch, floor), comm);
        step.broken_step += broken;
        broken_total += broken;
        refill_after_breaking(model, families, rows, comm);
        ++step.rounds;
      }
    }
    if (solve_failed) break;
    // The state at the end of the step: forces, reactions, energies.
    ordered_apply(rows, dim, state.system->to_columns(u), f);
    state.system->gather_tied_forces(f);  // coarse elements: the masters' forces
    if (softening) {
      // The whole step is its increment: work by the trapezoid from the last step.
      Kokkos::deep_copy(f_first, f);
      Kokkos::deep_copy(u_first, u);
    }
    const StepSums sums = step_sums(StepFields{loads, value, f, f_prev, u, u_prev, f_first, u_first, bc.value, fixed}, dim, comm);
    {
      BoundaryConditions step_bc = bc;  // this step's loads; reactions come out of f
      step_bc.value = value;
      step_bc.loads = loads;
      const EquilibriumReport eq = static_equilibrium(f, step_bc, model, comm, reactions);
      for (int c = 0; c < dim; ++c) step.imbalance[c] = eq.imbalance[size_t(c)];
    }
    work += 0.5 * sums.work2;
    for (int c = 0; c < 3; ++c) step.load[c] = sums.load[c], step.reaction[c] = sums.reaction[c];
    step.stored_energy = 0.5 * sums.stored2;
    if (step.rounds == 0) rise = 0;
    step.energy_rise = first_stored > 0 ? rise / first_stored : rise;
    step.external_work = work;
    step.broken_total = broken_total;
    step.pd_nodes = model.pd_nodes;
    // A reduction over every bond: only when the bonds or the families changed.
    if (step.broken_step > 0 || step.pd_added > 0) crack_area = grown_crack_area(scene, model, families, comm);
    step.crack_area = crack_area;
    step.seconds = max_over_ranks(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), comm);
    Kokkos::deep_copy(f_prev, f);
    Kokkos::deep_copy(u_prev, u);
    step.load_measure = grip_max > 0 ? sums.grip_work / grip_max : std::hypot(step.load[0], step.load[1], step.load[2]);
    const double measure = step.load_measure;
    if (measure > out.peak_load) out.peak_load = measure, out.peak_step = step.step;
    if (double(step.broken_step) > spec.step_warning_fraction * double(all_bonds)) out.large_steps.push_back(step.step);
    out.history.push_back(step);
    if (out.stop.empty() && out.peak_load > 0 && measure < spec.failure_fraction * out.peak_load) {
      out.failed = true;
      char why[160];
      std::snprintf(why, sizeof why, "complete failure at load factor %.6g: the load fell to %.3g of its peak",
                    lambda, measure / out.peak_load);
      out.stop = why;
    }
    if (out.stop.empty() && dissipating && step.step >= out.dissipation_from_step) {
      char why[200];
      if (lambda >= spec.load_factors.back())
        std::snprintf(why, sizeof why, "the last load factor (%.6g) passed under dissipation control, at %.6g",
                      spec.load_factors.back(), lambda);
      else if (out.dissipation_steps >= control->steps)
        std::snprintf(why, sizeof why,
                      "fracture.softening.control.steps = %d dissipation-controlled steps taken, at load factor %.6g",
                      control->steps, lambda);
      else
        why[0] = '\0';
      out.stop = why;
    }
    const bool last = !out.stop.empty() || (!dissipating && k + 1 == factors.size());
    if (sink) sink(step, StepState{u, f, loads, reactions, fixed, last});
  }
  out.broken = broken_total;
  if (out.stop.empty()) {
    out.stop = "all " + std::to_string(spec.load_factors.size()) + " load factors applied";
    if (out.bisections > 0) out.stop += " (and " + std::to_string(out.bisections) + " bisecting ones)";
  }
  if (!out.history.empty()) out.dissipated = out.history.back().external_work - out.history.back().stored_energy;
  out.new_crack_area = grown_crack_area(scene, model, families, comm);
  return out;
}

}  // namespace fempd
