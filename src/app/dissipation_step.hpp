// One load step with softening bonds under dissipation control
// (fracture.softening.control): the load factor lambda is an unknown beside u, and
// the step's equation for it is that the step dissipates a given energy tau
// (Gutierrez, Commun. Numer. Meth. Engng 20, 2004; Verhoosel, Remmers and Gutierrez,
// IJNME 77, 2009). Where the load-displacement curve turns back (snap-back: the crack
// runs faster than the grip can pull it, as past the centre-cracked plate's peak) no
// displacement-controlled step has a nearby equilibrium and Newton stalls
// (src/app/softening_step.hpp); the dissipated energy only grows, so a step in it
// always has one.
//
// Every load is lambda times its scene value: forces lambda f^ at the free dofs,
// displacements lambda g^ at the prescribed ones (g^ zero at the supports). With the
// force-like and displacement-like conjugates of lambda,
//     Q_f = f^ . u            (the loads' generalised displacement),
//     Q_r = g^ . r            (the prescribed displacements' generalised reaction,
//                              r = K_s u - loads at the prescribed dofs),
// the stored energy of a secant-unloading body is 1/2 lambda (Q_f + Q_r), and the
// energy a step from state 0 to state 1 dissipates is
//     D = 1/2 (lambda_0 Q_f1 - lambda_1 Q_f0 + lambda_1 Q_r0 - lambda_0 Q_r1),
// which is the history's trapezoid work less its stored-energy change exactly
// (1/2 (f_0 . u_1 - f_1 . u_0), src/app/load_stepping.cpp): docs/theory.md,
// "Dissipation control". Newton solves r_free = 0 and D = tau together; each
// iteration takes two solves with the tangent (the correction at fixed lambda, and
// the response to a unit lambda) and eliminates the load factor's correction. A
// state inside every bond's loading surface first moves elastically to the first
// one (no tangent dissipates there). Newton on a piecewise-linear law can cycle
// between branch sets; the caller halves tau then, and at the smallest tau the step
// is the load-controlled one to Newton's best load factor (`held_load`).
#pragma once

#include <mpi.h>

#include "app/softening_step.hpp"

namespace fempd {

// The unit load pattern: forces f^ and prescribed values g^ (load factor 1).
struct LoadPattern {
  DeviceView<const std::uint8_t*> fixed;
  DeviceView<const double*> value, loads;
};
struct DissipationStepReport {
  SofteningStepReport step;  // converged, Newton iterations, solves, broken and softening bonds, why not
  double load_factor = 0;    // the one the step found
  double dissipated = 0;     // D of the step (tau to the tolerance when converged, unless held_load)
  bool held_load = false;    // Newton stalled, and the step was the load-controlled one to its best load factor
  bool no_dissipation = false;  // no bond can reach its loading surface: no step dissipates anything
};

// From the converged state u at load factor lambda_0 (its damage committed), the
// state that dissipates `dissipation` more: Newton on (u, lambda) to
// max(||r_free|| / ||K_s u||, |D - tau| / tau) <= tolerance, at most max_iterations,
// stalling as solve_softening_step's Newton does; relax_on_stall: a stalled Newton
// hands over to the load-controlled step to its best load factor (held_load). u: the
// start in, the converged state out (its damage committed), or an iterate (the
// caller restores its state and calls restore_softening_state). Collective.
DissipationStepReport solve_dissipation_step(const SofteningModel& m, const SolverSpec& solver,
                                             const LoadPattern& unit, const DeviceView<double*>& u, double lambda_0,
                                             double dissipation, int max_iterations, double tolerance,
                                             bool relax_on_stall, PreconditionerReuse& reuse, MPI_Comm comm);

}  // namespace fempd
