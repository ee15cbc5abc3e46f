// fempd's geometric multigrid (src/linalg/precond_geometric.cpp), through whole runs
// at 1, 2 and 3 ranks: it reaches the direct solver's displacements on the coupled
// plate, on grids whose node counts halve unevenly, in 1D, across a pre-crack; it
// converges in the few iterations that linear interpolation promises; bad
// `solver.multigrid` keys are named.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

RunResult run(const std::string& scene, const std::vector<std::string>& sets) {
  SceneOptions o;
  o.overrides = sets;
  return testkit::run_quiet(scene, o);
}

// max |u_a - u_b| / max |u_b| over all dofs (rank 0 holds the node table).
double relative_difference(const RunResult& a, const RunResult& b) {
  if (mpi_rank(MPI_COMM_WORLD) != 0) return 0;
  double diff = 0, norm = 0;
  for (size_t d = 0; d < b.nodes_table.u.size(); ++d) {
    diff = std::max(diff, std::fabs(a.nodes_table.u[d] - b.nodes_table.u[d]));
    norm = std::max(norm, std::fabs(b.nodes_table.u[d]));
  }
  return diff / norm;
}

// The coupled plate of Table 1 at a spacing that makes both node counts even
// (x: 0..79.5 and y: 0..39.5 at 0.5: 160 x 80 nodes), so both interval counts are
// odd and the first coarse level's inner nodes fall between fine nodes
// (src/linalg/grid_coarsening.hpp).
const char* kUnevenPlate = R"(
domain: {dimension: 2, x: [0, 79.5], y: [0, 39.5], spacing: 0.5}
material: {E: 1, nu: 0.3333333333333333, thickness: 1, plane: stress}
regions: {pd: [{x: [30, 50], y: [10, 30]}]}
peridynamics: {m: 3, partial_volume: moment}
job:
  type: static
  constraints: [{point: [10, 0], v: 0}, {point: [70, 0], v: 0}, {point: [40, 0], u: 0}]
  loads: [{point: [30, 39.5], fy: -0.5}, {point: [50, 39.5], fy: -0.5}]
solver: {type: iterative, preconditioner: geometric, tolerance: 1.0e-11}
output: {csv: true}
)";

// A bar with a PD stretch in its middle, pulled at its free end.
const char* kBar = R"(
domain: {dimension: 1, x: [0, 100], spacing: 0.5}
material: {E: 1}
regions: {pd: [{x: [40, 60]}]}
peridynamics: {m: 3}
job: {type: static, constraints: [{point: [0], u: 0}], loads: [{point: [100], fx: 1}]}
solver: {type: iterative, preconditioner: geometric, tolerance: 1.0e-11}
output: {csv: true}
)";

}  // namespace

TEST(GeometricMultigrid, ReachesTheDirectSolutionOfTheCoupledPlateInFewIterations) {
  SceneOptions o;
  o.overrides = {"parameters.model=coupled", "domain.spacing=0.5", "solver.type=iterative",
                 "solver.preconditioner=geometric", "solver.tolerance=1e-11", "output.csv=true"};
  const RunResult gmg = testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
  o.overrides = {"parameters.model=coupled", "domain.spacing=0.5", "solver.type=direct", "output.csv=true"};
  const RunResult direct = testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
  ASSERT_TRUE(gmg.solve && gmg.solve->converged);
  EXPECT_EQ(gmg.solve->method, "GMRES + geometric multigrid");
  // Linear interpolation holds the rigid-body modes: 9 iterations to 1e-8 at 1.6e5 to
  // 1e6 dofs (docs/benchmarks.md); a wrong weight or level costs tens more.
  EXPECT_LE(gmg.solve->iterations, 16);
  EXPECT_LT(relative_difference(gmg, direct), 1e-9);
  EXPECT_NEAR(gmg.equilibrium.e_r[1], direct.equilibrium.e_r[1], 1e-9);
}

TEST(GeometricMultigrid, UnevenLevelsAndEverySmootherSolveTheSamePlate) {
  const RunResult cheb = run(kUnevenPlate, {});
  const RunResult sgs = run(kUnevenPlate, {"solver.multigrid={\"smoother: type\": RELAXATION, \"smoother: params\": "
                                           "{\"relaxation: type\": Symmetric Gauss-Seidel}}"});
  const RunResult deep = run(kUnevenPlate, {"solver.multigrid={\"coarse: max size\": 8}"});
  const RunResult direct = run(kUnevenPlate, {"solver.type=direct"});
  for (const RunResult* r : {&cheb, &sgs, &deep}) {
    ASSERT_TRUE(r->solve && r->solve->converged);
    EXPECT_LE(r->solve->iterations, 16);
    EXPECT_LT(relative_difference(*r, direct), 1e-8);
  }
  // Another smoother ran (the iteration counts may coincide; the residuals do not).
  EXPECT_NE(cheb.solve->relative_residual, sgs.solve->relative_residual);
  EXPECT_NE(cheb.solve->relative_residual, deep.solve->relative_residual);
  // Smoothing on one side of the coarse correction only: a cheaper cycle, a few more
  // iterations, the same solution.
  for (const char* side : {"pre", "post"}) {
    const RunResult r = run(kUnevenPlate, {std::string("solver.multigrid={\"smoother: pre or post\": ") + side + "}"});
    ASSERT_TRUE(r.solve && r.solve->converged) << side;
    EXPECT_LE(r.solve->iterations, 32) << side;  // 25 and 20 here; both sides: 11
    EXPECT_LT(relative_difference(r, direct), 1e-8) << side;
    EXPECT_NE(r.solve->relative_residual, cheb.solve->relative_residual) << side;
  }
}

TEST(GeometricMultigrid, OddIntervalCountsCostNoMoreIterationsThanEvenOnes) {
  // The coupled Table 1 plate at dx = 0.2 (401 x 201 nodes: 400 and 200 intervals,
  // odd after four and three halvings) and at dx = 0.25 (321 x 161: even down to the
  // coarsest level). Keeping every other node and the last one took the first 11
  // iterations against the second's 9; equal intervals take 9 on both, as they do at
  // 1e6 dofs (docs/benchmarks.md, "Grids whose intervals do not halve").
  auto iterations = [](const char* spacing) {
    SceneOptions o;
    o.overrides = {"parameters.model=coupled", std::string("domain.spacing=") + spacing, "solver.type=iterative",
                   "solver.preconditioner=geometric", "solver.tolerance=1e-8"};
    const RunResult r = testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
    EXPECT_TRUE(r.solve && r.solve->converged) << spacing;
    return r.solve ? r.solve->iterations : -1;
  };
  const int odd = iterations("0.2"), even = iterations("0.25");
  EXPECT_GT(even, 0);
  EXPECT_LE(odd, even);
}

TEST(GeometricMultigrid, SolvesA1DBarAndACrackedPlate) {
  const RunResult gmg_bar = run(kBar, {});
  const RunResult direct_bar = run(kBar, {"solver.type=direct"});
  ASSERT_TRUE(gmg_bar.solve && gmg_bar.solve->converged);
  EXPECT_LE(gmg_bar.solve->iterations, 12);
  EXPECT_LT(relative_difference(gmg_bar, direct_bar), 1e-9);

  // Across a crack interpolation joins the two faces; the cycle still preconditions
  // (scenes with cracks default to MueLu: src/scene/scene_loader.cpp, read_solver).
  const std::string cracked = std::string(kUnevenPlate) + "cracks: [{segment: [[35, 20.25], [45, 20.25]]}]\n";
  const RunResult gmg = run(cracked, {});
  const RunResult direct = run(cracked, {"solver.type=direct"});
  ASSERT_TRUE(gmg.solve && gmg.solve->converged);
  EXPECT_GT(gmg.broken_bonds, 0);
  EXPECT_LT(relative_difference(gmg, direct), 1e-8);
}

TEST(GeometricMultigrid, BadMultigridKeysAreNamed) {
  auto message = [](const std::vector<std::string>& sets) {
    return testkit::error_of([&] { run(kUnevenPlate, sets); });
  };
  EXPECT_NE(message({"solver.multigrid={\"coarse: max sise\": 100}"}).find("solver.multigrid.coarse: max sise"),
            std::string::npos);
  EXPECT_NE(message({"solver.multigrid={\"coarse: max size\": 0}"}).find("solver.multigrid.coarse: max size"),
            std::string::npos);
  EXPECT_NE(message({"solver.multigrid={\"smoother: params\": {\"chebyshev: degre\": 3}}"})
                .find("solver.multigrid.smoother: params.chebyshev: degre"),
            std::string::npos);
  EXPECT_NE(message({"solver.multigrid={\"coarse: max size\": 12.5}"}).find("whole number"), std::string::npos);
  EXPECT_NE(message({"solver.multigrid={\"smoother: type\": JACOBY}"}).find("solver.multigrid.smoother: type"),
            std::string::npos);
  EXPECT_NE(message({"solver.multigrid={\"smoother: pre or post\": before}"})
                .find("solver.multigrid.smoother: pre or post': expected pre, post or both"),
            std::string::npos);
  EXPECT_NE(message({"solver.multigrid=3"}).find("solver"), std::string::npos);
}

// Trilinos reads each parameter with the type it expects and throws on another:
// `7` where Ifpack2 wants 7.0 made the setup fail ("An attempt was made to access
// parameter ... of type int ... using the incorrect type double"). fempd hands an
// integer over as a real number where the package's parameter is one
// (src/linalg/parameter_list.cpp).
TEST(GeometricMultigrid, IntegersWhereTrilinosWantsRealNumbersAreTakenAsReal) {
  const RunResult real = run(kUnevenPlate, {"solver.multigrid={\"smoother: params\": {\"chebyshev: ratio eigenvalue\": 30.0}}"});
  const RunResult whole = run(kUnevenPlate, {"solver.multigrid={\"smoother: params\": {\"chebyshev: ratio eigenvalue\": 30}}"});
  ASSERT_TRUE(real.solve && real.solve->converged);
  ASSERT_TRUE(whole.solve && whole.solve->converged);
  // The same smoother. Not bitwise: Ifpack2's power iteration for lambda_max starts
  // from a random vector, which differs between solves in one process.
  EXPECT_NEAR(whole.solve->iterations, real.solve->iterations, 1);
  // The same for an Ifpack2 preconditioner of its own (on a bar: one level is slow on
  // a plate), for MueLu's drop tolerance, and for the Ifpack2 parameters of MueLu's
  // smoother (its `smoother: params` sublist).
  const RunResult ifpack = run(kBar, {"solver.preconditioner=CHEBYSHEV", "solver.tolerance=1e-10",
                                      "solver.ifpack2={\"chebyshev: ratio eigenvalue\": 30}"});
  ASSERT_TRUE(ifpack.solve && ifpack.solve->converged);
  const RunResult muelu = run(kUnevenPlate, {"solver.preconditioner=MueLu", "solver.muelu={\"aggregation: drop tol\": 0}"});
  ASSERT_TRUE(muelu.solve && muelu.solve->converged);
  const RunResult muelu_smoother =
      run(kUnevenPlate, {"solver.preconditioner=MueLu",
                         "solver.muelu={\"smoother: params\": {\"chebyshev: ratio eigenvalue\": 20}}"});
  ASSERT_TRUE(muelu_smoother.solve && muelu_smoother.solve->converged);
}
