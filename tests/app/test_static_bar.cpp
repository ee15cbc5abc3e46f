// Static solves of a FEM | PD | FEM bar against the uniform-strain solution.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

void expect_uniform_strain(const RunResult& r, double F, double EA) {
  EXPECT_TRUE(r.solve && r.solve->converged);
  EXPECT_LT(r.solve->relative_residual, 1e-10);
  // Reaction at the support balances the load; e_r at round-off.
  EXPECT_NEAR(r.equilibrium.sum_external[0], F, 1e-14);
  EXPECT_NEAR(r.equilibrium.sum_reactions[0], -F, 1e-10 * F);
  EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-10);
  if (mpi_rank(MPI_COMM_WORLD) == 0) {
    const NodeTable& t = r.nodes_table;
    ASSERT_EQ(t.x.size(), size_t(r.nodes));
    for (size_t n = 0; n < t.x.size(); ++n)
      EXPECT_NEAR(t.u[n], F * t.x[n] / EA, 1e-9 * F / EA) << "node " << n;
    EXPECT_TRUE(t.fixed[0]);
    EXPECT_NEAR(t.reaction[0], -F, 1e-10 * F);
  }
  for (const TransitionReport& tr : r.transitions) {
    EXPECT_NEAR(tr.fem_force, F, 1e-9 * F);
    EXPECT_NEAR(tr.pd_flux, F, 1e-9 * F);
  }
}

}  // namespace

TEST(StaticBar, DefaultSceneIsUniformStrain) {
  const RunResult r = testkit::run_file_quiet("inputs/bar1d_static.yaml");
  ASSERT_EQ(r.transitions.size(), 2u);
  expect_uniform_strain(r, 1.0, 1.0);
}

TEST(StaticBar, OtherMaterialLoadAndHorizon) {
  SceneOptions o;
  o.overrides = {"material.E=200", "material.area=0.5", "job.loads.0.fx=3", "peridynamics.m=4",
                 "solver.tolerance=1e-13"};
  expect_uniform_strain(testkit::run_file_quiet("inputs/bar1d_static.yaml", o), 3.0, 100.0);
}

TEST(StaticBar, NonIntegerHorizonKeepsUniformStrainButNotTheCalibratedFlux) {
  // Uniform strain zeroes every PD row whatever the bond stiffness, so u stays
  // F x / EA. The flux across a cut is c V^2 eps sum_n n beta_n, calibrated to EA eps
  // only when sum_n n beta_n = m^2 / 2: with m = 2.5 (PA-HHB) beta = 1, 1, 0 for
  // n = 1, 2, 3, so the flux is (1 + 2) / 3.125 = 0.96 of the load.
  // The default rule, moment, rescales beta so that sum_n n w_n = m^2 / 2: the flux
  // is the load again (docs/theory.md, "Balanced coupling").
  for (const char* rule : {"hhb", "moment"}) {
    SceneOptions o;
    o.overrides = {"peridynamics.m=2.5", "solver.tolerance=1e-13", std::string("peridynamics.partial_volume=") + rule};
    const RunResult r = testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
    ASSERT_EQ(r.transitions.size(), 2u);
    for (const TransitionReport& tr : r.transitions) {
      EXPECT_NEAR(tr.fem_force, 1.0, 1e-9) << rule;
      EXPECT_NEAR(tr.pd_flux, std::string(rule) == "hhb" ? 0.96 : 1.0, 1e-9) << rule;
    }
    if (mpi_rank(MPI_COMM_WORLD) == 0) {
      for (size_t n = 0; n < r.nodes_table.x.size(); ++n)
        EXPECT_NEAR(r.nodes_table.u[n], r.nodes_table.x[n], 1e-9) << rule;
    }
  }
  SceneOptions plain;
  plain.overrides = {"peridynamics.m=2.5", "solver.tolerance=1e-13"};
  for (const TransitionReport& tr : testkit::run_file_quiet("inputs/bar1d_static.yaml", plain).transitions)
    EXPECT_NEAR(tr.pd_flux, 1.0, 1e-9) << "the default rule is moment";
}

TEST(StaticBar, AllPdAndAllFem) {
  SceneOptions pd;
  pd.overrides = {"regions.pd=all", "solver.tolerance=1e-13"};
  const RunResult rp = testkit::run_file_quiet("inputs/bar1d_static.yaml", pd);
  EXPECT_EQ(rp.fem_nodes, 0);
  EXPECT_EQ(rp.elements, 0);
  EXPECT_TRUE(rp.transitions.empty());
  EXPECT_LT(std::fabs(rp.equilibrium.e_r[0]), 1e-10);
  EXPECT_NEAR(rp.equilibrium.sum_reactions[0], -1.0, 1e-10);

  SceneOptions fem;
  fem.overrides = {"regions.pd=[]"};
  const RunResult rf = testkit::run_file_quiet("inputs/bar1d_static.yaml", fem);
  EXPECT_EQ(rf.pd_nodes, 0);
  EXPECT_EQ(rf.bonds, 0);
  expect_uniform_strain(rf, 1.0, 1.0);
}

TEST(StaticBar, DirectSolverWorksOnAnyRankCount) {
  // Amesos2 on several ranks returns a wrong x in this Trilinos build; fempd gathers
  // the system to rank 0 there. Either way the true residual is checked.
  SceneOptions o;
  o.overrides = {"solver.type=direct"};
  const RunResult r = testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
  expect_uniform_strain(r, 1.0, 1.0);
  EXPECT_EQ(r.solve->method.rfind("Amesos2 KLU2", 0), 0u) << r.solve->method;
  EXPECT_LT(r.solve->relative_residual, 1e-12);
}

TEST(StaticBar, NonConvergenceIsAnErrorWithTheResidual) {
  SceneOptions o;
  o.overrides = {"solver.max_iterations=1", "solver.restart=1", "solver.preconditioner=none"};
  try {
    testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
    FAIL() << "one unpreconditioned iteration cannot solve this bar";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the solve failed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("true relative residual"), std::string::npos);
  }
}
