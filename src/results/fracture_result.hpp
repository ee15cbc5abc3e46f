// What a run of load steps with bond failure produced (src/app/load_stepping.hpp
// makes it; src/output writes it): one LoadStep per load factor and the summary.
#pragma once

#include <string>
#include <vector>

#include "linalg/linear_system.hpp"

namespace fempd {

struct LoadStep {
  int step = 0;
  double load_factor = 0;
  int rounds = 0;                  // solves at this load factor after the first
  long long broken_step = 0, broken_total = 0;  // (node, member) pairs, global
  double load[3] = {0, 0, 0};      // sum of the applied forces, lambda F (x, y, z)
  double reaction[3] = {0, 0, 0};  // sum of the reactions at dofs prescribed non-zero
  // The load conjugate to the load factor: sum_d R_d g_d / max |g| over the dofs
  // prescribed g_d != 0 (at load factor 1): the grip force of a test pulled by one
  // grip (the other fixed); without prescribed displacements, |lambda sum F|.
  double load_measure = 0;
  // Overall equilibrium at the end of the step, per component: (sum F + sum R) over the
  // force scale (static_equilibrium, diagnostics/equilibrium.hpp). Round-off for a
  // balanced model; the coupling's out-of-balance force otherwise.
  double imbalance[3] = {0, 0, 0};
  double stored_energy = 0;        // 1/2 u . K u
  // The work of the loads and grips, summed over the steps: each step's elastic increment
  // to its first solve, 1/2 (f_first + f_k-1) . (u_first - u_k-1) (linear: exact), plus
  // lambda F . (u_k - u_first) over its breaking rounds (the grips stay put).
  double external_work = 0;
  // The largest change (a rise if positive) of the potential energy 1/2 u . K u -
  // lambda F . u from one solve of this step to the next (its breaking rounds), over the
  // stored energy of the step's first solve; 0 without rounds. Breaking a bond at a fixed load can only lower the minimum of the potential
  // energy of a symmetric K, so above the solver's accuracy a rise says the rounds do not
  // dissipate (the coupled K is not symmetric at the transition).
  double energy_rise = 0;
  int iterations = 0;              // solver iterations at this load factor, all rounds
  int setups = 0;                  // preconditioners built (the others reused the last)
  double seconds = 0;
  long long pd_nodes = 0;          // PD nodes at the end of the step (global)
  long long pd_added = 0;          // of those, turned PD in this step (fracture.grow_pd)
  // The crack grown under load to the end of this step, as FractureResult::new_crack_area
  // measures it: history.csv's `crack_area`. The last row's equals new_crack_area unless
  // the run stopped on a failed solve, whose step has no row but whose broken bonds count.
  double crack_area = 0;
};

// A breaking decision is taken from a re-solve at fracture.round_tolerance
// (src/app/load_stepping.cpp) only when no breakable bond's s / s0 lies within a
// margin of 1 (nor, with grow_pd, an element's strain within that share of its
// threshold). The margin starts at kRoundDecisionMargin; every continuation of such a
// re-solve to solver.tolerance measures the change of s / s0 it made, and the margin
// is kept at 10 times the largest change measured. Once that passes
// kMaxRoundDecisionMargin (most rounds would need the tight solve anyway) the rest of
// the run solves every round tight. Where bonds are nearly all broken around a node
// its stiffness is small and a residual within the tolerance moves it far: on the
// centre-cracked plate at dx = 0.05, as it came apart, the change reached 1.7e-4 at
// tolerance 1e-7 and 2.6e-3 at 1e-6 (docs/fracture.md, "Re-solves").
inline constexpr double kRoundDecisionMargin = 1e-3;
inline constexpr double kMaxRoundDecisionMargin = 1e-2;

struct FractureResult {
  std::vector<LoadStep> history;
  long long pd_added = 0;  // nodes the PD region gained (fracture.grow_pd), global
  int growths = 0;         // times it grew
  std::string stop;       // why the stepping ended ("all load factors applied", ...)
  bool failed = false;    // complete failure: the load fell below failure_fraction of its peak, or
                          // the body came apart (a solve failed after breaking)
  double peak_load = 0;   // the load measure's largest value, and the step (1-based) where
  int peak_step = 0;
  double dissipated = 0;  // external work minus stored energy at the end
  // The crack grown under load: the area (2D: length x thickness; 1D: cuts x the bar's
  // section) of the straight crack between rows that breaks what the load broke
  // (pd::cut_bond_measure), pre-cracks left out. Over G0 times it, `dissipated` is R
  // (docs/fracture.md, "Calibrating s0 for growth").
  double new_crack_area = 0;
  long long broken = 0;   // bonds broken under load, a failed last step's included
  // Load steps (1-based) that broke more than fracture.step_warning_fraction of the PD
  // bonds: too coarse to follow the crack there (or the crack ran unstably).
  std::vector<int> large_steps;
  bool reached_fem = false;  // a bond with a FEM end was stretched past s0 (it does not break; softening: past s_peak)
  int reached_fem_step = 0;  // the first step where it was (1-based), 0 if never
  SolveReport last_solve;
  // fracture.softening: Newton iterations over all steps (each a tangent solve), and
  // the bonds past their peak stretch but not broken at the end (the process zone).
  long long newton_iterations = 0, softening_bonds = 0;
  int bisections = 0;  // load factors put in between the scene's where Newton stalled
  // Steps that Newton could not end at the smallest increment, ended by rounds at a
  // fixed load (src/app/softening_step.hpp), and those rounds.
  int relaxed_steps = 0;
  long long relaxation_rounds = 0;
  // fracture.softening.control (src/app/dissipation_step.hpp): the step (1-based) from
  // which the load factor was the solves' (0: never), the steps so taken, the times a
  // stalled one was retried with half the dissipation, and the steps that stalled at
  // the smallest and held the load of Newton's best iterate instead.
  int dissipation_from_step = 0;
  int dissipation_steps = 0;
  int dissipation_cuts = 0;
  int dissipation_held_steps = 0;
  // Re-solves after a breaking round at fracture.round_tolerance, and solves that
  // continued one of them to solver.tolerance (where it could not decide, and before
  // every step's end); the largest change of a breakable bond's s / s0 that such a
  // continuation made: the loose re-solves' stretch error, measured.
  long long loose_solves = 0, tightened_solves = 0;
  double round_stretch_error = 0;
  double round_margin = kRoundDecisionMargin;  // the decision margin at the end
  int round_tolerance_dropped_step = 0;  // from this step on every solve was tight (0: never)
};

}  // namespace fempd
