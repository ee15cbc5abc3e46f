// Quasi-static crack growth (the method of Ni, Zaccariotto, Zhu, Galvanetto,
// CMAME 346 (2019)): at each load factor, solve; break the PD bonds stretched past
// s0 (kokkos_kernels/bond_failure.hpp); refill the matrix values on the same graph
// and re-solve at the same load, until no bond breaks; then the next load factor.
// The re-solves stop at fracture.round_tolerance and decide only what that accuracy
// decides with certainty; the rest, and every step's end, take a tight solve
// (src/results/fracture_result.hpp, kRoundDecisionMargin).
// One row of history.csv per load step, written as the run goes (docs/fracture.md).
// With fracture.grow_pd the PD region grows between solves where finite elements
// strain towards s0 (src/model/region_growth.hpp), and the solve is redone.
#pragma once

#include <mpi.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bc/boundary_conditions.hpp"
#include "linalg/linear_system.hpp"
#include "model/model.hpp"
#include "results/fracture_result.hpp"

namespace fempd {

// The state at the end of a load step: u, f = K u, the applied loads lambda F and the
// reactions f - lambda F at prescribed dofs, 0 elsewhere (owned dofs); views valid
// during the call.
struct StepState {
  DeviceView<const double*> u, f, loads, reactions;
  DeviceView<const std::uint8_t*> fixed;
  bool last = false;  // no step follows (after a failed solve none is known to be last)
};

// Called on every rank with each finished step (src/app/fracture_output.hpp).
using StepSink = std::function<void(const LoadStep&, const StepState&)>;

// The coupled model the load steps work on: the caller's, rebuilt in place when the
// PD region grows (then every part of it is new; u keeps its layout, since the owned
// nodes do not move).
struct SteppedModel {
  Model& model;
  Families& families;  // with bond factors
  CoupledRows& rows;
  std::unique_ptr<LinearSystem>& system;
};

// Runs the load steps of scene.fracture. u ends as the last converged displacement.
// Collective.
FractureResult run_load_steps(const Scene& scene, const SteppedModel& state, const BoundaryConditions& bc,
                              const DeviceView<double*>& u, const SolverSpec& solver, const StepSink& sink,
                              MPI_Comm comm);

// The solver of the re-solves between a step's rounds: `solver` at round_tolerance, its
// true-residual check 10 times that (or the scene's, if looser).
SolverSpec round_solver(const SolverSpec& solver, double round_tolerance);

// s v in a new View (the load factor times the loads or prescribed values).
DeviceView<double*> scaled_copy(const DeviceView<const double*>& v, double s);

// The header and a row of history.csv.
std::string history_header(int dim);
std::string history_row(const LoadStep& s, int dim);

}  // namespace fempd
