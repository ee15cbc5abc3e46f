// One load step with softening bonds (fracture.softening; the law:
// kokkos_kernels/bond_softening.hpp): Newton's method on K_s(u) u = loads at the free
// dofs, u = the prescribed values at the others, K_s the secant matrix of the bonds'
// damage at u (each bond's largest stretch so far or now). Each iteration refills the
// values with the tangent factors, K_t = d(K_s(u) u)/du, and solves
//     K_t u_new = loads + (K_t - K_s) u
// with the prescribed values, which is u_new = u + K_t^-1 (loads - K_s u) at the free
// dofs; a backtracking line search along u_new - u keeps the residual falling. At
// convergence the bonds' largest stretches are committed: damage never heals.
//
// Why Newton: the secant iteration (solve K_s(u) u_new = loads, repeat) converges
// linearly and slowly where a zone of bonds softens; it took 6 713 rounds on the
// tapered strip at dx = 0.1 (docs/fracture.md, "A softening bond law").
#pragma once

#include <mpi.h>

#include <string>

#include "kokkos_kernels/bond_softening.hpp"
#include "linalg/linear_system.hpp"
#include "linalg/preconditioner_reuse.hpp"
#include "model/model.hpp"

namespace fempd {

// What the model is made of, for the Newton iterations.
struct SofteningModel {
  const Model& model;
  Families& families;  // factors written; refilled into rows
  CoupledRows& rows;
  const LinearSystem& system;
  pd::StretchInput& stretch;  // u_col follows the iterate
  const pd::SofteningLaw& law;
  const pd::BondHistory& history;
};

struct SofteningStepReport {
  bool converged = false;
  bool linear_failure = false;  // a secant solve of the fixed-load rounds failed: the body came apart
  int newton_iterations = 0;
  bool relaxed = false;            // Newton stalled and rounds at the fixed load ended the step
  int relaxation_rounds = 0;
  int iterations = 0, setups = 0;  // of the linear solves
  double residual = 0;             // ||loads - K_s u|| / ||K_s u|| at the free dofs, at the end
  long long broken = 0;            // bonds that reached s_final in this step (committed)
  long long softening = 0;         // bonds past s_peak and not broken, at the end (global)
  SolveReport last_solve;
  std::string why;  // when not converged
};

// relax_on_stall: when Newton stalls, end the step by rounds at the fixed load
// (`relax` in the .cpp) instead of returning unconverged.
// u: the predictor in, the converged state out (left as the last iterate when not
// converged: the caller restores its state and calls restore_softening_state).
// Collective.
SofteningStepReport solve_softening_step(const SofteningModel& m, const SolverSpec& solver,
                                         const DeviceView<const std::uint8_t*>& fixed,
                                         const DeviceView<const double*>& value,
                                         const DeviceView<const double*>& loads, const DeviceView<double*>& u,
                                         int max_iterations, double tolerance, bool relax_on_stall,
                                         PreconditionerReuse& reuse, MPI_Comm comm);

// Factors for `what` at x, refilled into the rows (and m.stretch.u_col set to x's
// columns). Collective.
pd::SofteningCounts refill_softening_factors(const SofteningModel& m, const DeviceView<const double*>& x,
                                pd::SofteningFactor what, MPI_Comm comm);

// y = K_s(x) x, and ||loads - y|| over the free dofs relative to the larger of ||y||
// and ||loads|| over all dofs (a body with no force left has converged). Leaves the
// secant factors of x in the rows. Collective.
double softening_residual(const SofteningModel& m, const DeviceView<const double*>& x, const DeviceView<double*>& y,
                       const DeviceView<const std::uint8_t*>& fixed, const DeviceView<const double*>& loads,
                       MPI_Comm comm);

// Commits the damage at u (each bond's kappa) and ends the report of a converged
// step: its broken and softening bonds. Collective.
void commit_softening(const SofteningModel& m, const DeviceView<const double*>& u, MPI_Comm comm, SofteningStepReport& out);

// The secant factors of the committed state at u (a converged step's u, whose
// stretches the committed kappa bound) refilled into the rows. Collective.
void restore_softening_state(const SofteningModel& m, const DeviceView<const double*>& u, MPI_Comm comm);

}  // namespace fempd
