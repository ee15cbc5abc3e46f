// The `moment` partial volumes (issue: balanced coupling in 2D): exact PD forces on
// quadratic fields, the 1D numbers unchanged, and a far smaller out-of-balance on
// the coupled plate of Table 1.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "kokkos_kernels/fem_elements.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {
RunResult run(const std::string& path, std::vector<std::string> sets) {
  SceneOptions o;
  o.overrides = std::move(sets);
  return testkit::run_file_quiet(path, o);
}
}  // namespace

TEST(MomentWeights, QuadraticFieldIsExactAtBulkPdNodes) {
  double D[3][3];
  fem::plane_elasticity(1.0, 1.0 / 3.0, pd::PlaneModel::Stress, D);
  const double fx = -0.25 * 1e-3 * (2 * D[0][0] + D[0][1] + D[2][2]);  // -t dx^2 div sigma
  for (const char* m : {"2", "2.5", "3", "4", "3.015"}) {
    for (const char* base : {"hhb", "ac"}) {
      const RunResult r = run("inputs/plate2d_patch.yaml",
                              {"parameters.field=quadratic", "peridynamics.partial_volume=moment",
                               std::string("peridynamics.moment_base=") + base, std::string("peridynamics.m=") + m});
      // With PD rows exact on quadratics the coupling balances them too.
      EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-12) << m << " " << base;
      if (mpi_rank(MPI_COMM_WORLD) != 0) continue;
      const NodeTable& t = r.nodes_table;
      const double reach = 0.5 * std::atof(m) + 0.5;  // the horizon plus a cell
      int checked = 0;
      for (size_t n = 0; n < t.x.size(); ++n) {
        const double edge = std::min({t.x[n], 20.0 - t.x[n], t.y[n], 10.0 - t.y[n]});
        if (!t.is_pd[n] || edge <= reach) continue;
        ++checked;
        EXPECT_NEAR(t.f[2 * n], fx, 1e-12 * std::fabs(fx)) << "m " << m << " " << base << " node " << n;
        EXPECT_NEAR(t.f[2 * n + 1], 0.0, 1e-12 * std::fabs(fx)) << "m " << m << " " << base << " node " << n;
      }
      EXPECT_GT(checked, 50);
    }
  }
}

TEST(MomentWeights, OneDimensionalNumbersAreUnchanged) {
  for (int gamma = 1; gamma <= 4; ++gamma) {
    const std::string g = "parameters.gamma=" + std::to_string(gamma);
    const RunResult base = run("inputs/bar1d_table2.yaml", {g});
    const RunResult moment = run("inputs/bar1d_table2.yaml", {g, "peridynamics.partial_volume=moment"});
    EXPECT_EQ(base.equilibrium.sum_f[0], moment.equilibrium.sum_f[0]);
    EXPECT_EQ(base.transitions[0].pd_flux, moment.transitions[0].pd_flux);
  }
}

TEST(MomentWeights, CoupledPlateIsFarCloserToEquilibrium) {
  const double hhb = run("inputs/plate2d_table1.yaml", {}).equilibrium.e_r[1];
  const double moment = run("inputs/plate2d_table1.yaml", {"peridynamics.partial_volume=moment"}).equilibrium.e_r[1];
  EXPECT_LT(std::fabs(moment) * 30, std::fabs(hhb)) << "moment " << moment << " hhb " << hhb;
  // A PD-only plate stays in equilibrium to round-off: its e_r is the sum of the
  // solver's residual over the free dofs, at most sqrt(dofs) ||r|| / |sum F|.
  const RunResult pd = run("inputs/plate2d_table1.yaml", {"parameters.model=pd", "peridynamics.partial_volume=moment"});
  const double bound = 2.0 * std::sqrt(double(pd.dofs)) * pd.solve->relative_residual + 1e-14;
  EXPECT_LT(std::fabs(pd.equilibrium.e_r[1]), bound);
  EXPECT_LT(bound, 1e-10);
}

TEST(MomentWeights, ImpossibleWeightsAreRefused) {
  // m = 1 with full areas: only the four axis neighbours, whose xi_x^2 xi_y^2 vanish,
  // so the two moment conditions cannot both be met.
  try {
    run("inputs/plate2d_patch.yaml",
        {"peridynamics.partial_volume=moment", "peridynamics.moment_base=fa", "peridynamics.m=1"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scene key 'peridynamics.partial_volume': moment weights for m = 1"),
              std::string::npos)
        << e.what();
  }
}
