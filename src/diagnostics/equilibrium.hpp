// Overall-equilibrium diagnostics (seed Sec. 3-4; docs/theory.md, "Out-of-balance diagnostics"):
// sums of nodal forces, out-of-balance error e_r per component, and the FEM
// force and PD force flux across every FEM/PD transition.
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

#include "bc/boundary_conditions.hpp"
#include "model/model.hpp"

namespace fempd {

struct EquilibriumReport {
  bool is_static = false;
  std::vector<double> sum_f, sum_abs_f, e_r;      // e_r is NaN where undefined (null)
  std::vector<double> sum_external, sum_reactions;  // static runs only
  // Static runs: (sum F + sum R) per component over the largest (sum |F| + sum |R|)
  // of any component: defined
  // whenever any force acts, also where sum F is zero or the reactions to imposed
  // displacements dominate it (where Eq. 6's e_r is undefined or meaningless).
  std::vector<double> imbalance;
  // 2D static runs: moments of loads and reactions about the domain centre and
  // (external + reactions) / (sum of |moment| of the loads), NaN if no load moment.
  double moment_external = 0, moment_reactions = 0, moment_e_r = 0;
  bool has_moment = false;
};

// Imposed displacement: e_r = sum_f / (0.5 sum_abs_f), f = K u.
EquilibriumReport imposed_equilibrium(const DeviceView<const double*>& f, int dim, MPI_Comm comm);

// Static: R = K u - F at constrained dofs; e_r = (sum F + sum R) / |sum F|.
// Also returns the reactions (zero at free dofs) through `reactions`.
EquilibriumReport static_equilibrium(const DeviceView<const double*>& f,
                                     const BoundaryConditions& bc, const Model& model,
                                     MPI_Comm comm, const DeviceView<double*>& reactions);

// Out-of-balance force o = -K_c u per node (coupled_csr.hpp), summed per region.
// fem + pd equals sum_f to round-off; both are zero for FEM-only and PD-only models.
struct OutOfBalanceReport {
  std::vector<double> fem, pd;  // per component
};

OutOfBalanceReport out_of_balance_sums(const DeviceView<const double*>& o,
                                       const DeviceView<const std::uint8_t*>& owned_is_pd, int dim,
                                       MPI_Comm comm);

// Moment about (xc, yc) of nodal forces v (2D): sum (x - xc) v_y - (y - yc) v_x,
// optionally over masked dofs only; and the sum of the magnitudes of its terms.
struct MomentSums {
  double moment = 0, magnitude = 0;
};
MomentSums moment_sums(const Model& model, const DeviceView<const double*>& v,
                       const DeviceView<const std::uint8_t*>& mask, double xc, double yc,
                       MPI_Comm comm);

struct TransitionReport {
  double x = 0;          // cut between the last FEM and the first PD node
  double fem_force = 0;  // element force across the cut (tension positive)
  double pd_flux = 0;    // bond forces across the cut acting on PD nodes
  // |fem_force - pd_flux| / max(|fem_force|, |pd_flux|); NaN when both are zero.
  double mismatch() const;
};

// Whether the coupled model is in overall equilibrium, from every measure it has:
// e_r (imposed) or the imbalance (static) at round-off, and FEM force = PD flux at
// every transition. A model can have e_r at round-off and still be two materials
// (a micromodulus that does not match E): only the transitions show that.
struct Verdict {
  bool balanced = true;
  double worst_e_r = 0;       // largest |e_r| (imposed) or |imbalance| (static)
  double worst_mismatch = 0;  // largest transition mismatch
  double threshold = 0;       // what counted as round-off (or solver tolerance) for worst_e_r
  std::string text;           // one line for the report
};
inline constexpr double kMismatchTolerance = 1e-6;
// solve_accuracy: a static run's round-off floor or its solver's relative
// residual, the larger; unused for imposed displacements.
Verdict equilibrium_verdict(const EquilibriumReport& eq, const std::vector<TransitionReport>& transitions,
                            double solve_accuracy);

// Positions of the FEM/PD transitions along the bar (1D; empty in 2D).
std::vector<double> transition_cuts(const Scene& scene, const Model& model);



}  // namespace fempd
