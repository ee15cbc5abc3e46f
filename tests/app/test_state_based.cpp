// State-based PD (peridynamics.model: lps, kokkos_kernels/lps_law.hpp) in the coupled
// model at Poisson ratios bond-based PD cannot have: patch tests against elasticity,
// a coupled plate that must reproduce a linear field exactly, the Table 1 plate at
// nu = 0.3 against FEM, and the 1D bar. Independent expectations throughout: the
// analytic fields, the nodal force -V div(sigma) of a quadratic field, FEM's solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "test_support.hpp"

using namespace fempd;

namespace {

bool is_root() { return mpi_rank(testkit::world()) == 0; }

RunResult patch_run(const std::vector<std::string>& sets) {
  SceneOptions o;
  o.overrides = {"peridynamics.model=lps"};
  o.overrides.insert(o.overrides.end(), sets.begin(), sets.end());
  return testkit::run_file_quiet("inputs/plate2d_patch.yaml", o);
}

// Distance from node n to the edge of the 20 x 10 patch plate.
double edge_distance(const NodeTable& t, size_t n) {
  return std::min({t.x[n], 20 - t.x[n], t.y[n], 10 - t.y[n]});
}

// Nodes whose partners' horizons are whole: farther than two horizons and half a
// cell (partial volumes) from the edge (delta = 1.5, dx = 0.5 in the patch scene).
constexpr double kWholeNeighbourhood = 2 * 1.5 + 0.25 + 1e-9;

struct Material {
  const char* plane;
  double nu;
};
const Material kMaterials[] = {{"stress", 0.2}, {"stress", 0.3}, {"strain", 0.2}, {"strain", 0.3}};

std::vector<std::string> material_sets(const Material& m) {
  return {std::string("material.plane=") + m.plane, "material.nu=" + std::to_string(m.nu)};
}

}  // namespace

// u = a (x + 0.5 y), v = a (0.3 x - y): zero force at every node with a whole
// neighbourhood, FEM or PD, PD only or coupled, and the coupled e_r at round-off.
TEST(StateBased, LinearPatchGivesZeroInteriorForceAtAnyPoissonRatio) {
  for (const Material& mat : kMaterials)
    for (const char* regions : {"regions.pd=[{x: [7, 13], y: [3, 7]}]", "regions.pd=all"}) {
      SCOPED_TRACE(std::string(mat.plane) + " nu " + std::to_string(mat.nu) + " " + regions);
      std::vector<std::string> sets = material_sets(mat);
      sets.push_back(regions);
      const RunResult r = patch_run(sets);
      for (double e : r.equilibrium.e_r) EXPECT_LT(std::fabs(e), 1e-13);
      if (!is_root()) continue;
      const NodeTable& t = r.nodes_table;
      double f_max = 0, interior_max = 0;
      int interior = 0;
      for (size_t n = 0; n < t.x.size(); ++n)
        for (int c = 0; c < 2; ++c) {
          f_max = std::max(f_max, std::fabs(t.f[2 * n + c]));
          if (edge_distance(t, n) > kWholeNeighbourhood)
            interior_max = std::max(interior_max, std::fabs(t.f[2 * n + c])), interior += c == 0;
        }
      EXPECT_GT(interior, 50);
      EXPECT_GT(f_max, 1e-4);
      EXPECT_LT(interior_max, 1e-13 * f_max);
    }
}

// u = a (y^2 + x y / 2), v = a (x^2 - 0.3 y^2) (a = 1e-3): div sigma = (lambda + mu)
// grad(div u) + mu lap(u) = a (2 mu, -0.1 (lambda + mu) + 1.4 mu), with lambda the
// plane one (2 mu nu / (1 - nu) in plane stress). Nodes with whole neighbourhoods
// must carry -V div sigma (V = t dx^2 = 0.25). The moment-matched weights make the
// LPS rows exact on quadratic fields (docs/theory.md) and the coupled plate balanced;
// the standard PA-HHB weights miss by the lattice error.
TEST(StateBased, QuadraticPatchIsExactWithMomentWeights) {
  const std::vector<std::string> field = {"parameters.field=quadratic", "job.displacement.u=a * (y^2 + 0.5 * x * y)",
                                          "job.displacement.v=a * (x^2 - 0.3 * y^2)"};
  for (const Material& mat : {kMaterials[0], kMaterials[3]})
    for (const char* rule : {"moment", "hhb"}) {
      SCOPED_TRACE(std::string(mat.plane) + " nu " + std::to_string(mat.nu) + " " + rule);
      std::vector<std::string> sets = material_sets(mat);
      sets.insert(sets.end(), field.begin(), field.end());
      sets.push_back(std::string("peridynamics.partial_volume=") + rule);
      const RunResult r = patch_run(sets);
      const bool moment = std::string(rule) == "moment";
      const double e_r = std::max(std::fabs(r.equilibrium.e_r[0]), std::fabs(r.equilibrium.e_r[1]));
      if (moment) EXPECT_LT(e_r, 1e-13);
      else EXPECT_GT(e_r, 1e-3);
      if (!is_root()) continue;
      const double a = 1e-3, E = 1, nu = mat.nu, mu = E / (2 * (1 + nu));
      const double lambda = std::string(mat.plane) == "stress" ? 2 * mu * nu / (1 - nu) : E * nu / ((1 + nu) * (1 - 2 * nu));
      const double expected[2] = {-0.25 * a * 2 * mu, -0.25 * a * (-0.1 * (lambda + mu) + 1.4 * mu)};
      const NodeTable& t = r.nodes_table;
      double pd_err = 0, fem_err = 0;
      int pd_nodes = 0;
      for (size_t n = 0; n < t.x.size(); ++n) {
        if (edge_distance(t, n) <= kWholeNeighbourhood) continue;
        for (int c = 0; c < 2; ++c) {
          const double err = std::fabs(t.f[2 * n + c] - expected[c]) / std::fabs(expected[c]);
          (t.is_pd[n] ? pd_err : fem_err) = std::max(t.is_pd[n] ? pd_err : fem_err, err);
        }
        pd_nodes += t.is_pd[n];
      }
      EXPECT_EQ(pd_nodes, 13 * 7);  // the PD box [7, 13] x [3, 7] at dx = 0.5
      EXPECT_LT(fem_err, 1e-12) << "FEM force error";
      std::printf("[ info ] LPS quadratic patch, %s nu %.1f, rule %-6s: PD force error %.3e, e_r %.3e\n", mat.plane,
                  mat.nu, rule, pd_err, e_r);
      if (moment) EXPECT_LT(pd_err, 1e-12);
      else EXPECT_GT(pd_err, 1e-2);
    }
}

// A linear field prescribed on the whole boundary of a coupled plate at nu = 0.3:
// FEM passes the patch test and the LPS rows are exact on linear fields wherever the
// partners' horizons are whole (the PD box is 2 horizons and more from the edge), so
// every node takes the field to the solver's accuracy.
TEST(StateBased, CoupledPlateReproducesALinearFieldAtNuPointThree) {
  const std::string edge = "u: \"1e-3 * (x + 2 * y)\", v: \"1e-3 * (3 * x - y)\"";
  for (const char* plane : {"stress", "strain"}) {
    SCOPED_TRACE(plane);
    const std::string scene = R"(
domain: {dimension: 2, x: [0, 8], y: [0, 6], spacing: 0.25}
material: {E: 1, nu: 0.3, plane: )" + std::string(plane) + R"(}
regions: {pd: [{x: [2, 6], y: [2, 4]}]}
peridynamics: {m: 3, model: lps, partial_volume: moment}
solver: {tolerance: 1.0e-12}
job:
  type: static
  constraints:
    - {segment: [[0, 0], [8, 0]], )" + edge + R"(}
    - {segment: [[8, 0], [8, 6]], )" + edge + R"(}
    - {segment: [[0, 6], [8, 6]], )" + edge + R"(}
    - {segment: [[0, 0], [0, 6]], )" + edge + R"(}
)";
    const RunResult r = testkit::run_quiet(scene);
    ASSERT_TRUE(r.solve && r.solve->converged);
    ASSERT_GT(r.pd_nodes, 100);
    if (!is_root()) continue;
    const NodeTable& t = r.nodes_table;
    for (size_t n = 0; n < t.x.size(); ++n) {
      EXPECT_NEAR(t.u[2 * n], 1e-3 * (t.x[n] + 2 * t.y[n]), 1e-12) << "node " << n;
      EXPECT_NEAR(t.u[2 * n + 1], 1e-3 * (3 * t.x[n] - t.y[n]), 1e-12) << "node " << n;
    }
  }
}

// The Table 1 plate's nu = 0.3 variant (inputs/plate2d_table1.yaml, material: nu03:
// LPS with moment weights; benchmarks/sweep.py lps has the whole table): FEM only,
// and coupled. The deflection measure w = v(40, 20) - (v(20, 20) + v(60, 20)) / 2 of
// the coupled plate approaches FEM's; with the moment weights e_r falls with dx (as
// dx^2 from dx = 0.5 on), with PA-HHB it stays near 1e-2, and bond-based PD
// (nu = 1/3) coupled to this FEM is two materials, e_r about 0.04.
TEST(StateBased, Table1PlateAtNuPointThreeMatchesFemAndIsBalanced) {
  auto run = [](const std::string& model, double dx, std::vector<std::string> extra) {
    SceneOptions o;
    o.overrides = {"parameters.material=nu03", "parameters.model=" + model, "domain.spacing=" + std::to_string(dx),
                   "output.csv=true", "solver.type=iterative", "solver.tolerance=1e-12"};
    o.overrides.insert(o.overrides.end(), extra.begin(), extra.end());
    return testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
  };
  auto deflection = [](const RunResult& r) {
    const NodeTable& t = r.nodes_table;
    double v[3] = {0, 0, 0};
    for (size_t n = 0; n < t.x.size(); ++n)
      for (int k = 0; k < 3; ++k)
        if (std::fabs(t.y[n] - 20) < 1e-9 && std::fabs(t.x[n] - 20 * (k + 1)) < 1e-9) v[k] = t.u[2 * n + 1];
    return v[1] - 0.5 * (v[0] + v[2]);
  };
  double e_r[2] = {0, 0};
  for (int level = 0; level < 2; ++level) {
    const double dx = level == 0 ? 1.0 : 0.5;
    const RunResult fem = run("fem", dx, {}), coupled = run("coupled", dx, {});
    ASSERT_TRUE(coupled.solve && coupled.solve->converged);
    e_r[level] = coupled.equilibrium.e_r[1];
    if (!is_root()) continue;
    const double w_fem = deflection(fem), w = deflection(coupled);
    std::printf("[ info ] Table 1 plate, nu 0.3, dx %g: w FEM %.6f, coupled LPS %.6f (%.2e), e_r %.3e\n", dx, w_fem, w,
                std::fabs(w / w_fem - 1), e_r[level]);
    EXPECT_LT(std::fabs(w / w_fem - 1), level == 0 ? 2e-3 : 5e-4);
  }
  EXPECT_LT(std::fabs(e_r[0]), 2e-4);
  EXPECT_LT(std::fabs(e_r[1]), std::fabs(e_r[0]) / 2);
  const RunResult hhb = run("coupled", 1.0, {"peridynamics.partial_volume=hhb"});
  EXPECT_GT(std::fabs(hhb.equilibrium.e_r[1]), 5e-3);
  const RunResult bond = run("coupled", 1.0, {"peridynamics.model=bond"});
  EXPECT_GT(std::fabs(bond.equilibrium.e_r[1]), 0.03);
}

// Plane strain at (E, nu) is plane stress at (E / (1 - nu^2), nu / (1 - nu)) in the whole
// coupled model (kokkos_kernels/lps_law.hpp, in_plane_poisson_ratio), which lets
// src/scene/measured_dissipation.cpp key a 2D state-based lattice by its in-plane nu: the
// Table 1 plate, coupled LPS under its loads, in plane strain at nu = 0.2 and in plane
// stress at nu = 0.25 with E = 1 / 0.96 gives the same displacements (to the solves'
// tolerance), and the same e_r; in plane stress at nu = 0.2 it does not.
TEST(StateBased, PlaneStrainIsPlaneStressAtTheInPlanePoissonRatio) {
  auto run = [](std::vector<std::string> material) {
    SceneOptions o;
    o.overrides = {"parameters.material=nu03", "parameters.model=coupled", "domain.spacing=1", "output.csv=true",
                   "solver.type=iterative", "solver.tolerance=1e-13"};
    o.overrides.insert(o.overrides.end(), material.begin(), material.end());
    return testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
  };
  const RunResult strain = run({"material.nu=0.2", "material.plane=strain"});
  char E[32];
  std::snprintf(E, sizeof E, "material.E=%.17g", 1 / 0.96);
  const RunResult stress = run({"material.nu=0.25", E});
  const RunResult other = run({"material.nu=0.2"});
  ASSERT_TRUE(strain.solve && strain.solve->converged && stress.solve && stress.solve->converged);
  EXPECT_NEAR(strain.equilibrium.e_r[1], stress.equilibrium.e_r[1], 1e-9);
  if (!is_root()) return;
  const std::vector<double>&a = strain.nodes_table.u, &b = stress.nodes_table.u, &c = other.nodes_table.u;
  ASSERT_EQ(a.size(), b.size());
  double scale = 0, diff = 0, apart = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    scale = std::max(scale, std::fabs(a[k]));
    diff = std::max(diff, std::fabs(a[k] - b[k]));
    apart = std::max(apart, std::fabs(a[k] - c[k]));
  }
  std::printf("[ info ] plane strain nu 0.2 against plane stress nu 0.25: %.2e of max |u| (plane stress nu 0.2: %.2e)\n",
              diff / scale, apart / scale);
  EXPECT_LT(diff, 1e-9 * scale);
  EXPECT_GT(apart, 1e-2 * scale);
}

// The README's bar (FEM | PD | FEM, end load F = 1, E = A = 1) with LPS in 1D: the
// exact u = x at every node. The PD region's partners' horizons are whole, so the
// state-based rows are exact for this linear field, as the bond-based ones are.
TEST(StateBased, CoupledBarIsExactForItsLinearField) {
  SceneOptions o;
  o.overrides = {"peridynamics.model=lps"};
  const RunResult r = testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
  ASSERT_TRUE(r.solve && r.solve->converged);
  EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-12);
  if (!is_root()) return;
  const NodeTable& t = r.nodes_table;
  ASSERT_EQ(t.x.size(), 101u);
  for (size_t n = 0; n < t.x.size(); ++n) EXPECT_NEAR(t.u[n], t.x[n], 1e-11) << "node " << n;
}

// Two materials in series across a state-based PD band (inputs/plate2d_layered.yaml:
// E = 1 and 10, nu = 0, so that the exact field is u = x / E(x), v = 0). Each node's
// state takes its own modulus, so the crossing bonds are as stiff as the mean of their
// ends: u(4) falls short of 2.2 by an amount first order in delta (halving dx halves
// it), while three horizons from the interface each layer carries its exact strain,
// and the coupling's e_r falls with dx.
TEST(StateBased, LayeredPlateConvergesToTheSeriesSolutionAtFirstOrder) {
  std::vector<double> error, e_r;
  for (double dx : {0.05, 0.025}) {
    SCOPED_TRACE("dx " + std::to_string(dx));
    SceneOptions o;
    o.overrides = {"domain.spacing=" + std::to_string(dx)};
    const RunResult r = testkit::run_file_quiet("inputs/plate2d_layered.yaml", o);
    ASSERT_TRUE(r.solve && r.solve->converged);
    ASSERT_GT(r.pd_nodes, 1000);
    e_r.push_back(std::fabs(r.equilibrium.e_r[0]));
    if (!is_root()) continue;
    const NodeTable& t = r.nodes_table;
    auto mean_u = [&](double x) {
      double sum = 0;
      int count = 0;
      for (size_t n = 0; n < t.x.size(); ++n)
        if (std::fabs(t.x[n] - x) < 1e-9) sum += t.u[2 * n], ++count;
      return sum / count;
    };
    error.push_back(mean_u(4) / 2.2 - 1);
    EXPECT_NEAR((mean_u(1) - mean_u(0.5)) / 0.5, 1.0, 5e-4);    // the soft layer's strain
    EXPECT_NEAR((mean_u(3.5) - mean_u(3)) / 0.5, 0.1, 5e-5);    // the stiff one's
    double v_max = 0;
    for (size_t n = 0; n < t.x.size(); ++n) v_max = std::max(v_max, std::fabs(t.u[2 * n + 1]));
    EXPECT_LT(v_max, 0.01);  // exact: 0; the free edges' PD skin contracts a little
  }
  EXPECT_LT(e_r[1], 0.5 * e_r[0]);
  EXPECT_GT(e_r[0], 1e-5) << "the interface's layer reaches the transitions: not round-off";
  if (!is_root()) return;
  ASSERT_EQ(error.size(), 2u);
  EXPECT_LT(error[0], -0.02);
  EXPECT_GT(error[0], -0.04);
  EXPECT_LT(error[1], 0.0);
  EXPECT_NEAR(error[0] / error[1], 2.0, 0.2);
}
