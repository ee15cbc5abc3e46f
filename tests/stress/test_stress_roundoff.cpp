// Stress tier (ctest -L stress; `tests/stress/run_stress.sh` writes docs/stability.md):
// the round-off floor of the equilibrium sums on imposed linear fields, compensated
// against naive summation, from 1e2 to 1e6 nodes, 1D and 2D coupled models.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

std::ofstream& table() {
  static std::ofstream out("build/stress/roundoff.md");
  return out;
}

// Naive: the nodal forces added one by one in node order, in double.
double naive_sum(const NodeTable& t, int dim, int c) {
  double s = 0;
  for (size_t n = 0; n < t.x.size(); ++n) s += t.f[n * dim + c];
  return s;
}

}  // namespace

TEST(StressRoundOff, LinearFieldsStayBalancedToRoundOffAtAnySize) {
  const bool root = mpi_rank(MPI_COMM_WORLD) == 0;
  if (root) {
    table() << "| model | nodes | sum |f| | e_r (compensated) | e_r (naive sum) |\n|---|---|---|---|---|\n";
  }
  struct Case {
    const char* name;
    std::string yaml;
    int dim;
  };
  std::vector<Case> cases;
  for (long long n : {100LL, 10000LL, 1000000LL}) {
    cases.push_back({"1D FEM|PD|FEM bar", R"Y(
domain: {dimension: 1, x: [0, 1], nodes: )Y" + std::to_string(n) + R"Y(}
material: {E: 1}
regions: {pd: [{x: [0.3, 0.7]}]}
peridynamics: {m: 3}
job: {type: imposed_displacement, displacement: {u: "1e-3 * (x + 0.1)"}}
output: {csv: false, vtu: false}
)Y", 1});
  }
  // The same bar with exactly representable data: dx = 2^-20, u = 2^-10 (x + 1/8).
  // Rounded nodal values are what lifts the 1D floor above; exact ones keep it at eps.
  cases.push_back({"1D bar, dyadic grid and field", R"Y(
domain: {dimension: 1, x: [0, 1], spacing: 9.5367431640625e-07}
material: {E: 1}
regions: {pd: [{x: [0.3125, 0.6875]}]}
peridynamics: {m: 3}
job: {type: imposed_displacement, displacement: {u: "0.0009765625 * (x + 0.125)"}}
output: {csv: false, vtu: false}
)Y", 1});
  for (long long side : {11LL, 101LL, 1001LL}) {
    cases.push_back({"2D coupled plate", R"Y(
domain: {dimension: 2, x: [0, 2], y: [0, 1], nodes: [)Y" + std::to_string(2 * side - 1) + ", " + std::to_string(side) + R"Y(]}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [0.6, 1.4], y: [0.2, 0.8]}]}
peridynamics: {m: 3}
job: {type: imposed_displacement, displacement: {u: "1e-3 * (x + 0.5 * y)", v: "1e-3 * (0.3 * x - y)"}}
output: {csv: false, vtu: false}
)Y", 2});
  }
  for (const Case& c : cases) {
    const RunResult r = testkit::run_quiet(c.yaml);
    for (int comp = 0; comp < c.dim; ++comp) {
      const double e = r.equilibrium.e_r[comp];
      // 2D stiffness does not depend on dx: the floor stays below 1e-13 at any size. In
      // 1D the element stiffness EA/dx grows with N and amplifies the rounding of the
      // imposed nodal values themselves (eps |u|): a floor of order eps N, whatever the
      // summation (compensated and naive agree there).
      const bool exact_data = std::string(c.name).find("dyadic") != std::string::npos;
      const double floor = c.dim == 2 || exact_data ? 1e-13 : 1e-15 * double(r.nodes);
      EXPECT_LT(std::fabs(e), floor) << c.name << " " << r.nodes << " nodes, component " << comp;
      if (root) {
        const double naive = naive_sum(r.nodes_table, c.dim, comp) / (0.5 * r.equilibrium.sum_abs_f[comp]);
        char line[256];
        std::snprintf(line, sizeof line, "| %s (%s) | %lld | %.3e | %.2e | %.2e |\n", c.name, comp ? "y" : "x",
                      r.nodes, r.equilibrium.sum_abs_f[comp], e, naive);
        table() << line;
      }
    }
  }
  if (root) table().flush();
}

TEST(StressRefinement, HorizonFarPastThePaper) {
  // 1D case (c) down to delta = 0.06 / 64; 2D coupled plate down to dx / 8 (HHB and moment).
  const bool root = mpi_rank(MPI_COMM_WORLD) == 0;
  if (root) table() << "\n| case | delta | e_r | ratio to previous |\n|---|---|---|---|\n";
  double prev = 0;
  for (int k = 0; k <= 6; ++k) {
    SceneOptions o;
    char set[64];
    std::snprintf(set, sizeof set, "domain.spacing=%.12g", 0.02 / std::pow(2.0, k));
    o.overrides = {set, "output.csv=false", "output.vtu=false"};
    const double e = testkit::run_file_quiet("inputs/bar1d_table4.yaml", o).equilibrium.e_r[0];
    if (k > 0) {
      EXPECT_NEAR(prev / e, 4.0, 0.05) << "halving " << k;
    }
    if (root) {
      char line[160];
      std::snprintf(line, sizeof line, "| 1D case (c) | %.6g | %.4e | %s |\n", 0.06 / std::pow(2.0, k), e,
                    k ? std::to_string(prev / e).c_str() : "");
      table() << line;
    }
    prev = e;
  }
  for (const char* rule : {"hhb", "moment"}) {
    prev = 0;
    for (double dx : {1.0, 0.5, 0.25, 0.125}) {
      SceneOptions o;
      o.overrides = {"domain.spacing=" + std::to_string(dx), std::string("peridynamics.partial_volume=") + rule,
                     "solver.type=iterative", "solver.tolerance=1e-12", "output.csv=false", "output.vtu=false"};
      const double e = testkit::run_file_quiet("inputs/plate2d_table1.yaml", o).equilibrium.e_r[1];
      if (root) {
        char line[160];
        std::snprintf(line, sizeof line, "| 2D plate, %s | %.6g | %.4e | %s |\n", rule, 3 * dx, e,
                      prev != 0 ? std::to_string(prev / e).c_str() : "");
        table() << line;
      }
      prev = e;
    }
  }
  if (root) table().flush();
}

TEST(StressHorizonRatio, FromOneToTenAndOnGridDistances) {
  // The coupled Table 1 plate at dx = 1 for m from 1 (legal, warned) to 10, non-integer
  // m, and horizons landing exactly on grid distances (sqrt(5), 2 sqrt(2), 5 = |(3, 4)|):
  // e_r and GMRES + MueLu iterations.
  const bool root = mpi_rank(MPI_COMM_WORLD) == 0;
  if (root)
    table() << "\n| m | partial volume | bonds | e_r | GMRES + MueLu iterations |\n|---|---|---|---|---|\n";
  const char* ms[] = {"1", "1.5", "2", "sqrt(5)", "2.5", "2*sqrt(2)", "3", "3.015", "4", "5", "6", "8", "10"};
  for (const char* rule : {"hhb", "moment"}) {
    for (const char* m : ms) {
      if (std::string(rule) == "moment" && std::string(m) == "1") continue;  // refused: see the quick tier
      SceneOptions o;
      o.overrides = {std::string("peridynamics.m=") + m, std::string("peridynamics.partial_volume=") + rule,
                     "solver.type=iterative", "solver.tolerance=1e-10", "output.csv=false", "output.vtu=false"};
      const RunResult r = testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
      ASSERT_TRUE(r.solve && r.solve->converged) << m;
      // A sanity bound only: m = 1 leaves a fifth of the load unbalanced (the table shows it).
      EXPECT_LT(std::fabs(r.equilibrium.e_r[1]), 1.0) << m;
      if (root) {
        char line[200];
        std::snprintf(line, sizeof line, "| %s | %s | %lld | %.3e | %d |\n", m, rule, r.bonds, r.equilibrium.e_r[1],
                      r.solve->iterations);
        table() << line;
      }
    }
  }
  if (root) table().flush();
}
