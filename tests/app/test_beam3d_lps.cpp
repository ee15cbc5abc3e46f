// The 3D block of inputs/beam3d_coupled.yaml with state-based PD (parameters.pd_model:
// lps, nu = 0.3): a static coupled solve at a Poisson ratio bond-based PD cannot
// have, against the FEM solution of the same nu - the deflection agrees far closer
// than the change nu = 1/4 makes - and the figures of the scene's header.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "beam3d_support.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// w at the bottom of the midspan, (20, 7, 0), from rank 0's node table, broadcast.
double midspan_deflection(const RunResult& r) {
  double w = 0;
  if (mpi_rank(MPI_COMM_WORLD) == 0) {
    const NodeTable& t = r.nodes_table;
    for (size_t n = 0; n < t.x.size(); ++n)
      if (t.x[n] == 20 && t.y[n] == 7 && t.z[n] == 0) w = t.u[3 * n + 2];
  }
  MPI_Bcast(&w, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return w;
}

}  // namespace

TEST(Beam3DStateBased, CoupledBlockFollowsTheFiniteElementsOfItsPoissonRatio) {
  using testkit::run_beam;
  const RunResult fem = run_beam({"parameters.model=fem", "material.nu=0.3"}, true);
  const RunResult fem_quarter = run_beam({"parameters.model=fem"}, true);
  const RunResult coupled = run_beam({"parameters.model=coupled", "parameters.pd_model=lps"}, true);
  ASSERT_TRUE(fem.solve && fem.solve->converged);
  ASSERT_TRUE(coupled.solve && coupled.solve->converged);
  EXPECT_EQ(coupled.pd_nodes, 13 * 7 * 7);
  EXPECT_LT(std::fabs(fem.equilibrium.e_r[2]), 1e-9);
  EXPECT_NEAR(coupled.equilibrium.e_r[2], -9.064983e-4, 1e-8);  // the header's figure, at 1-3 ranks
  EXPECT_LT(coupled.solve->iterations, 50);                     // 32-38
  const double w = midspan_deflection(fem), w_quarter = midspan_deflection(fem_quarter),
               w_coupled = midspan_deflection(coupled);
  EXPECT_NEAR(w, -0.179999, 1e-6);
  EXPECT_LT(std::fabs(w_coupled - w) / std::fabs(w), 3e-3);        // measured 1.8e-3
  EXPECT_GT(std::fabs(w_quarter - w) / std::fabs(w), 8e-3);        // nu = 1/4: 1.1e-2
}
