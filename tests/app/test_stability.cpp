// Numerical stability, quick tier: scale invariance, non-finite results reported
// with where they appear, warnings for legal but poor horizons.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {
RunResult plate(std::vector<std::string> sets) {
  SceneOptions o;
  o.overrides = {"parameters.model=coupled"};
  for (auto& s : sets) o.overrides.push_back(s);
  return testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
}
}  // namespace

TEST(ScaleInvariance, PlateInMillimetresAndWithSteelModulus) {
  // Plane elasticity and the bond-based plate are scale free: lengths x 1000 leave
  // K, u and e_r unchanged; E x 2e11 divides u by 2e11 and leaves e_r alone.
  const RunResult base = plate({});
  const RunResult mm = plate({"domain.x=[0, 80000]", "domain.y=[0, 40000]", "domain.spacing=1000",
                              "regions.pd=[{x: [30000, 50000], y: [10000, 30000]}]",
                              "job.constraints=[{point: [10000, 0], v: 0}, {point: [70000, 0], v: 0}, {point: [40000, 0], u: 0}]",
                              "job.loads=[{point: [30000, 40000], fy: -0.5}, {point: [50000, 40000], fy: -0.5}]"});
  const RunResult steel = plate({"material.E=2e11"});
  EXPECT_NEAR(mm.equilibrium.e_r[1], base.equilibrium.e_r[1], 1e-10 * std::fabs(base.equilibrium.e_r[1]));
  EXPECT_NEAR(steel.equilibrium.e_r[1], base.equilibrium.e_r[1], 1e-10 * std::fabs(base.equilibrium.e_r[1]));
  if (mpi_rank(MPI_COMM_WORLD) != 0) return;
  double umax = 0;
  for (double u : base.nodes_table.u) umax = std::max(umax, std::fabs(u));
  for (size_t d = 0; d < base.nodes_table.u.size(); ++d) {
    EXPECT_NEAR(mm.nodes_table.u[d], base.nodes_table.u[d], 1e-10 * umax);
    EXPECT_NEAR(steel.nodes_table.u[d] * 2e11, base.nodes_table.u[d], 1e-10 * umax);
  }
}

TEST(NonFinite, OverflowingResultIsReportedWithItsNode) {
  SceneOptions o;
  o.overrides = {"material.E=1e300", "job.displacement.u=1e300 * (x - 0.5)"};
  try {
    testkit::run_file_quiet("inputs/bar1d_table2.yaml", o);
    FAIL() << "an infinite nodal force went unnoticed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nodal force K u is not finite (NaN or Inf) at node"), std::string::npos)
        << e.what();
  }
}

TEST(Warnings, HorizonRatioBelowTwo) {
  SceneOptions o;
  o.overrides = {"peridynamics.m=1.5"};
  const Scene s = load_scene("inputs/bar1d_static.yaml", o);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("m = 1.5 is below 2"), std::string::npos);
  EXPECT_TRUE(load_scene("inputs/bar1d_static.yaml").warnings.empty());
}

TEST(Singular, NearlyFreePartIsRefusedAsNumericallySingular) {
  // A link of E = 1e-12 cuts the bar: the part beyond it is held by nothing a
  // double-precision u can resolve (eps ||K|| ||u|| / ||F|| ~ 1e-2), although the
  // solver's backward error is ~eps. A stiffer link (1e-6) is solved and reported.
  for (const char* solver : {"direct", "iterative"}) {
    SceneOptions o;
    o.overrides = {"material.zones=[{x: [0.2, 0.3], E: 1e-12}]", std::string("solver.type=") + solver};
    try {
      testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
      FAIL() << "a nearly free part went unnoticed (" << solver << ")";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("the system is numerically singular"), std::string::npos) << e.what();
    }
    o.overrides[0] = "material.zones=[{x: [0.2, 0.3], E: 1e-6}]";
    const RunResult r = testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
    ASSERT_TRUE(r.solve);
    EXPECT_TRUE(r.solve->converged);
    // u(1) = 0.9 + 0.1 / 1e-6 exactly (FEM elements in series); within the reported floor.
    if (mpi_rank(MPI_COMM_WORLD) == 0) {
      EXPECT_NEAR(r.nodes_table.u.back(), 0.9 + 1e5, 4 * r.solve->round_off_floor * 1e5);
    }
    EXPECT_GT(r.solve->round_off_floor, 1e-12);  // ~eps * 1e8: reported, and below the limit
  }
}
