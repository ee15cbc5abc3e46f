// Runs that once hung, crashed or exited 0 with a wrong answer (docs/stability.md,
// "Adversarial use"), each against an independent expectation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

RunResult bar(std::vector<std::string> sets) {
  SceneOptions o;
  o.overrides = sets;
  return testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
}

std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// u(1) of the uniform bar under an end load F is F / (E A) = F.
void expect_end_displacement(const RunResult& r, double expected, double rel = 1e-9) {
  if (mpi_rank(testkit::world()) != 0) return;
  EXPECT_NEAR(r.nodes_table.u.back() / expected, 1.0, rel);
}

}  // namespace

TEST(Adversarial, LoadsAtTheEdgesOfTheExponentRange) {
  // Squares of 1e-200 underflow and of 1e200 overflow: before the system was scaled
  // by powers of two, a tiny load gave u = 0 after "0 iterations" (e_r = 1).
  for (double F : {1e-200, 1e-160, 1e160, 1e200}) {
    const RunResult r = bar({"job.loads.0.fx=" + exact(F), "solver.preconditioner=RILUK"});
    ASSERT_TRUE(r.solve && r.solve->converged);
    EXPECT_GT(r.solve->iterations, 0) << F;
    expect_end_displacement(r, F);
    EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-10) << F;
  }
}

TEST(Adversarial, ScalingByPowersOfTwoIsExact) {
  // The same bar with every load times 2^-600: the displacements are exactly 2^-600
  // times the unscaled ones (equilibration by powers of two changes no rounding).
  const RunResult a = bar({}), b = bar({"job.loads.0.fx=" + exact(std::ldexp(1.0, -600))});
  if (mpi_rank(testkit::world()) != 0) return;
  ASSERT_EQ(a.nodes_table.u.size(), b.nodes_table.u.size());
  for (size_t k = 0; k < a.nodes_table.u.size(); ++k)
    EXPECT_EQ(std::ldexp(a.nodes_table.u[k], -600), b.nodes_table.u[k]) << k;
}

TEST(Adversarial, ZeroLoadGivesZeroDisplacement) {
  const RunResult r = bar({"job.loads.0.fx=0"});
  ASSERT_TRUE(r.solve && r.solve->converged);
  EXPECT_EQ(r.solve->solver_status, "zero right-hand side: u = 0");
  if (mpi_rank(testkit::world()) == 0) {
    for (double u : r.nodes_table.u) EXPECT_EQ(u, 0.0);
  }
}

TEST(Adversarial, ToleranceBelowRoundOffStopsAtRoundOff) {
  // tolerance 1e-300 with 1e8 iterations allowed had iterated for hours. Belos
  // ends its cycle where its residual is lost in rounding; fempd stops there.
  const RunResult r = bar({"solver.tolerance=1e-300", "solver.max_iterations=1e8"});
  ASSERT_TRUE(r.solve);
  EXPECT_TRUE(r.solve->converged);
  EXPECT_TRUE(r.solve->at_round_off);
  EXPECT_LT(r.solve->iterations, 1000);
  EXPECT_NE(r.solve->solver_status.find("loss of accuracy"), std::string::npos) << r.solve->solver_status;
  expect_end_displacement(r, 1.0);
}

TEST(Adversarial, SolveWithoutProgressStopsAndSaysSo) {
  // GMRES(10) without a preconditioner on a 1e4-node bar (kappa ~ 1e8) creeps:
  // each chunk of 1000 iterations lowers the residual by less than 10 %, and the
  // solve stops there instead of running to 1e8 iterations.
  try {
    bar({"domain.spacing=1e-4", "solver.preconditioner=none", "solver.restart=10", "solver.max_iterations=1e8"});
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the solve failed"), std::string::npos) << what;
    EXPECT_NE(what.find("stagnated"), std::string::npos) << what;
  }
}

TEST(Adversarial, ASolveTooSlowForItsBudgetStopsEarlyAndSaysSo) {
  // GMRES(10) without a preconditioner on a 500-node bar lowers the residual by about
  // 25 % per 1000 iterations: it falls, so it does not stagnate, but at that rate the
  // tolerance needs some 9e4 iterations more. The solve used to run all 5000 and fail
  // there at a residual of 4e-2; it now stops after the second chunk and says why.
  try {
    bar({"domain.spacing=2e-3", "solver.preconditioner=none", "solver.restart=10"});
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the solve failed"), std::string::npos) << what;
    EXPECT_NE(what.find("too slow: the last 1000 iterations lowered the relative residual"), std::string::npos)
        << what;
    EXPECT_NE(what.find("beyond the 3000 left of solver.max_iterations = 5000"), std::string::npos) << what;
  }
}

TEST(Adversarial, ASlowSolveThatWillMakeItIsNotStopped) {
  // GMRES(30) without a preconditioner on a 100-node bar needs 4632 to 4983
  // iterations (1 to 4 ranks), most of a 6000-iteration budget: its rate, checked
  // every 990 iterations, promises it, so the solve is let through.
  const RunResult r = bar({"domain.spacing=1e-2", "solver.preconditioner=none", "solver.restart=30",
                           "solver.max_iterations=6000"});
  ASSERT_TRUE(r.solve);
  EXPECT_TRUE(r.solve->converged) << r.solve->solver_status;
  EXPECT_GT(r.solve->iterations, 3000);
  expect_end_displacement(r, 1.0, 1e-8);
}

TEST(Adversarial, TenToTheFiveNodeBarSolvesOnEveryRankCount) {
  // Reported as solving on 1 rank and failing on 2 and 3 with the default solver.
  // The default tolerance (relative residual 1e-10) on kappa ~ N^2 = 1e10: u(1)
  // to about 1e-7 (seen: 5e-8).
  const RunResult r = bar({"domain.spacing=1e-5", "solver={}"});
  ASSERT_TRUE(r.solve && r.solve->converged);
  expect_end_displacement(r, 1.0, 1e-6);
}

TEST(Adversarial, ManyTransitionsMatchTheirDefinitionRowByRow) {
  // 100 PD boxes on a 2001-node bar: 200 transitions, computed from the rows near
  // each cut only; against the sum over every row of the gathered matrix.
  std::string boxes;
  for (int k = 0; k < 100; ++k)
    boxes += (k ? ", " : "") + std::string("{x: [") + std::to_string(0.0025 + 0.01 * k) + ", " +
             std::to_string(0.0075 + 0.01 * k) + "]}";
  const std::string scene = "domain: {dimension: 1, x: [0, 1], nodes: 2001}\nmaterial: {E: 1}\n"
                            "regions: {pd: [" + boxes + "]}\nperidynamics: {m: 3}\n"
                            "job: {type: imposed_displacement, displacement: {u: \"x^3 + 0.3 * x^4\"}}\n";
  SceneOptions stored;
  stored.overrides = {"job.matrix_free=false"};
  const RunResult free = testkit::run_quiet(scene), csr = testkit::run_quiet(scene, stored);
  ASSERT_EQ(free.transitions.size(), 200u);
  ASSERT_EQ(csr.transitions.size(), 200u);

  const Scene s = testkit::scene_from(scene);
  const Model model = build_model(s, testkit::world());
  const AssembledRows rows = assemble_rows(model, testkit::world());
  const auto K = testkit::gather_matrix(rows.rows, 1, testkit::world());
  auto u = [](double x) { return x * x * x + 0.3 * x * x * x * x; };
  auto is_pd = [&](GO i) {
    for (const Box& b : s.pd_regions)
      if (model.grid.x(i) >= b.xmin - 1e-12 && model.grid.x(i) <= b.xmax + 1e-12) return true;
    return false;
  };
  for (size_t t = 0; t < csr.transitions.size(); ++t) {
    const double cut = csr.transitions[t].x;
    double fem = 0, pd = 0;  // every row, every column across the cut
    for (const auto& [ij, k] : K) {
      const double xi = model.grid.x(ij.first), xj = model.grid.x(ij.second);
      if ((xi > cut) == (xj > cut)) continue;
      const double force = -(xi > cut ? 1.0 : -1.0) * k * (u(xi) - u(xj));
      (is_pd(ij.first) ? pd : fem) += force;
    }
    const double scale = std::fabs(fem) + std::fabs(pd);
    EXPECT_NEAR(csr.transitions[t].fem_force, fem, 1e-11 * scale) << t;
    EXPECT_NEAR(csr.transitions[t].pd_flux, pd, 1e-11 * scale) << t;
    EXPECT_NEAR(free.transitions[t].fem_force, fem, 1e-11 * scale) << t;
    EXPECT_NEAR(free.transitions[t].pd_flux, pd, 1e-11 * scale) << t;
  }
}

TEST(Adversarial, MicromodulusOtherThanEsShowsInTheVerdict) {
  // c = 1000 where E gives 2 E / (A delta^2) = 2222.2: u(1) of the series bar is
  // 0.4 + 0.2 * 2222.2 / 1000 * ... (the PD part softer), e_r still at round-off;
  // only the transitions (FEM 1 against PD 0.45) show it, and the verdict says so.
  const RunResult r = bar({"peridynamics.micromodulus=1000"});
  EXPECT_LT(std::fabs(r.equilibrium.imbalance[0]), 1e-12);
  EXPECT_FALSE(r.verdict.balanced);
  EXPECT_NEAR(r.verdict.worst_mismatch, 0.55, 1e-9);
  EXPECT_NE(r.verdict.text.find("out of balance at the transitions"), std::string::npos) << r.verdict.text;
  const RunResult ok = bar({});
  EXPECT_TRUE(ok.verdict.balanced) << ok.verdict.text;
}

TEST(Adversarial, ImbalanceExistsWhereSumFIsZeroOrDominatedByReactions) {
  // Self-balanced loads: sum F_ext = 0, so Eq. 6's e_r is undefined, but the
  // imbalance (sum F + sum R) / (sum |F| + sum |R|) is defined and at round-off.
  // (The second load acts in the FEM part: the PD part carries no strain, so the
  // coupling is exact; a load on a PD node would leave a real coupling imbalance.)
  const RunResult self = bar({"job.loads=[{point: [1.0], fx: 1}, {point: [0.2], fx: -1}]"});
  EXPECT_TRUE(std::isnan(self.equilibrium.e_r[0]));
  EXPECT_LT(std::fabs(self.equilibrium.imbalance[0]), 1e-13);
  // An imposed end displacement of 1e150 and a unit load: the reactions are 1e150
  // times the load, so e_r divides round-off of 1e150 by 1; the imbalance does not.
  const RunResult big = bar({"job.constraints=[{point: [0.0], u: 0}, {point: [1.0], u: 1e150}]"});
  EXPECT_GT(std::fabs(big.equilibrium.e_r[0]), 1e100);  // Eq. 6: meaningless here
  // As exact as the solve (relative residual ~1e-13 at tolerance 1e-12).
  EXPECT_LT(std::fabs(big.equilibrium.imbalance[0]), 1e-11);
  EXPECT_TRUE(big.verdict.balanced) << big.verdict.text;
}

TEST(Adversarial, ImposedFieldNotFiniteAtANodeOfTheLastRank) {
  // u = 1/(x - 0.9) is infinite at node 90, owned by the last rank: every rank must
  // throw (it hung before, with or without a message).
  SceneOptions o;
  o.overrides = {"job.displacement.u=1/(x-0.98)"};
  try {
    testkit::run_file_quiet("inputs/bar1d_table2.yaml", o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not finite at x = 0.98"), std::string::npos) << e.what();
  }
}

TEST(Adversarial, MoreRanksThanNodes) {
  const int size = mpi_size(testkit::world());
  if (size == 1) GTEST_SKIP() << "needs two ranks";
  SceneOptions o;
  o.overrides = {"domain.nodes=" + std::to_string(size - 1 < 2 ? 2 : size - 1), "regions.pd=[]"};
  if (size - 1 < 2) GTEST_SKIP() << "a bar has at least 2 nodes";
  EXPECT_THROW(testkit::run_file_quiet("inputs/bar1d_table2.yaml", o), Error);
}

TEST(Adversarial, UnloadedDirectionIsMeasuredAgainstTheLoadedOne) {
  // A FEM plate on two supports under a vertical load: the horizontal reactions are
  // round-off (no x load), so their own sum |R| is round-off too; measured against
  // it the x imbalance would read 1. Against the y forces it is at round-off.
  const RunResult r = testkit::run_quiet(R"(
domain: {dimension: 2, x: [0, 8], y: [0, 2], spacing: 0.5}
material: {E: 1, nu: 0.25, plane: stress}
job:
  type: static
  constraints: [{point: [0, 0], u: 0, v: 0}, {point: [8, 0], v: 0}]
  loads: [{point: [4, 2], fy: -1}]
solver: {type: direct}
output: {csv: false, vtu: false, exodus: false}
)");
  ASSERT_EQ(r.equilibrium.imbalance.size(), 2u);
  EXPECT_LT(std::fabs(r.equilibrium.imbalance[0]), 1e-12);
  EXPECT_LT(std::fabs(r.equilibrium.imbalance[1]), 1e-12);
  EXPECT_TRUE(r.verdict.balanced) << r.verdict.text;
}
