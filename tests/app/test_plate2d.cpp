// The 2D plate of the seed's Section 3 (Table 1) and the patch tests of the coupled
// plate, through the whole pipeline at 1, 2 and 3 ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "kokkos_kernels/fem_elements.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

bool is_root() { return mpi_rank(MPI_COMM_WORLD) == 0; }

RunResult table1(const std::string& model, std::vector<std::string> extra = {}) {
  SceneOptions o;
  o.overrides = {"parameters.model=" + model};
  for (auto& e : extra) o.overrides.push_back(e);
  return testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
}

RunResult patch(const std::string& field, std::vector<std::string> extra = {}) {
  SceneOptions o;
  o.overrides = {"parameters.field=" + field};
  for (auto& e : extra) o.overrides.push_back(e);
  return testkit::run_file_quiet("inputs/plate2d_patch.yaml", o);
}

// Distance from node n to the outer edge of the 20 x 10 patch plate.
double edge_distance(const NodeTable& t, size_t n) {
  return std::min({t.x[n], 20.0 - t.x[n], t.y[n], 10.0 - t.y[n]});
}

}  // namespace

TEST(Table1, FemAndPdOnlyAreInEquilibriumToRoundOff) {
  for (const char* model : {"fem", "pd"}) {
    const RunResult r = table1(model);
    ASSERT_TRUE(r.solve && r.solve->converged);
    EXPECT_DOUBLE_EQ(r.equilibrium.sum_external[1], -1.0);
    EXPECT_LT(std::fabs(r.equilibrium.e_r[1]), 1e-12) << model;
    EXPECT_NEAR(r.equilibrium.sum_reactions[1], 1.0, 1e-12) << model;
    EXPECT_LT(std::fabs(r.equilibrium.sum_reactions[0]), 1e-12) << "horizontal " << model;
    EXPECT_LT(std::fabs(r.equilibrium.moment_e_r), 1e-12) << "moment " << model;
    EXPECT_TRUE(std::isnan(r.equilibrium.e_r[0]));  // no horizontal load: e_r undefined
    // No coupling, no out-of-balance anywhere.
    EXPECT_EQ(r.out_of_balance.fem[1], 0.0);
    EXPECT_EQ(r.out_of_balance.pd[1], 0.0);
  }
}

TEST(Table1, CoupledPlateIsOutOfBalanceAtTheCouplingInterface) {
  const RunResult r = table1("coupled");
  EXPECT_EQ(r.pd_nodes, 21 * 21);
  EXPECT_EQ(r.elements, 80 * 40 - 20 * 20);  // cells with all four nodes PD are not elements
  const double e = r.equilibrium.e_r[1];
  EXPECT_GT(e, 1e-3);  // the paper: 6.99e-3 with its own (unstated) PD region
  EXPECT_LT(e, 2e-2);
  std::printf("[ info ] Table 1 coupled e_r[1] = %.6e (paper 6.99e-3)\n", e);
  // The per-region out-of-balance forces add up to sum_f.
  const double total = r.out_of_balance.fem[1] + r.out_of_balance.pd[1];
  EXPECT_NEAR(total, r.equilibrium.sum_f[1], 1e-12 * r.equilibrium.sum_abs_f[1]);
  // An iterative solve of the same system agrees with the direct one.
  const RunResult it = table1("coupled", {"solver.type=iterative", "solver.tolerance=1e-12",
                                          "solver.max_iterations=20000"});
  EXPECT_TRUE(it.solve->converged);
  EXPECT_NEAR(it.equilibrium.e_r[1], e, 1e-8);
}

TEST(Table1, RankInvariance) {
  const Scene scene = load_scene("inputs/plate2d_table1.yaml", {});
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult all = run_scene(scene, MPI_COMM_WORLD, quiet);
  const RunResult one = run_scene(scene, MPI_COMM_SELF, quiet);
  EXPECT_EQ(all.nnz, one.nnz);
  EXPECT_EQ(all.bonds, one.bonds);
  for (int c = 0; c < 2; ++c) {
    const double scale = all.equilibrium.sum_abs_f[c] + 1.0;
    EXPECT_NEAR(all.equilibrium.sum_f[c], one.equilibrium.sum_f[c], 1e-12 * scale);
    EXPECT_NEAR(all.equilibrium.sum_reactions[c], one.equilibrium.sum_reactions[c], 1e-12 * scale);
    EXPECT_NEAR(all.out_of_balance.pd[c], one.out_of_balance.pd[c], 1e-12 * scale);
  }
}

TEST(PatchTest, LinearFieldGivesZeroInteriorForceInEveryModel) {
  for (const char* regions : {"[]", "all", "[{x: [7, 13], y: [3, 7]}]"}) {
    const RunResult r = patch("linear", {std::string("regions.pd=") + regions});
    for (int c = 0; c < 2; ++c) EXPECT_LT(std::fabs(r.equilibrium.e_r[c]), 1e-12) << regions;
    if (!is_root()) continue;
    const NodeTable& t = r.nodes_table;
    int interior = 0;
    for (size_t n = 0; n < t.x.size(); ++n) {
      if (edge_distance(t, n) <= 1.5 + 1e-9) continue;  // within the horizon of the edge
      ++interior;
      for (int c = 0; c < 2; ++c) EXPECT_NEAR(t.f[2 * n + c], 0.0, 1e-15) << regions << " node " << n;
    }
    EXPECT_GT(interior, 300);
  }
}

TEST(PatchTest, QuadraticFieldGivesTheExactFemNodalForce) {
  // u = a x^2, v = a x y: div sigma = (a (2 D11 + D12 + D33), 0), so an interior
  // node carries f = -t dx^2 div sigma.
  const double a = 1e-3, dx = 0.5;
  double D[3][3];
  fem::plane_elasticity(1.0, 1.0 / 3.0, pd::PlaneModel::Stress, D);
  const double fx = -dx * dx * a * (2 * D[0][0] + D[0][1] + D[2][2]);
  for (const char* rule : {"fa", "hhb", "pdlammps", "ac"}) {
    const RunResult r = patch("quadratic", {std::string("peridynamics.partial_volume=") + rule});
    if (!is_root()) continue;
    const NodeTable& t = r.nodes_table;
    double pd_err = 0;
    for (size_t n = 0; n < t.x.size(); ++n) {
      if (edge_distance(t, n) <= 1.5 + 1e-9) continue;
      if (!t.is_pd[n]) {
        EXPECT_NEAR(t.f[2 * n], fx, 1e-14) << "FEM node " << n;
        EXPECT_NEAR(t.f[2 * n + 1], 0.0, 1e-14) << "FEM node " << n;
      } else {
        pd_err = std::max(pd_err, std::fabs(t.f[2 * n] - fx) / std::fabs(fx));
      }
    }
    // The PD lattice sums miss the elastic stiffness by a few per cent at m = 3.
    std::printf("[ info ] quadratic patch, rule %-8s: max relative PD force error %.4f\n", rule, pd_err);
    EXPECT_LT(pd_err, 0.25) << rule;
    EXPECT_GT(pd_err, 1e-6) << rule << ": a lattice error of zero would be news";
  }
}

TEST(Table1, MueLuWithAnotherSmootherSolvesTheSamePlate) {
  // fempd's default MueLu smoother is Chebyshev (src/linalg/precond_muelu.cpp); a scene
  // that names another type gets that type's own parameters, and the same displacements.
  const std::vector<std::string> it = {"solver.type=iterative", "solver.preconditioner=MueLu",
                                       "solver.tolerance=1e-11"};
  const RunResult cheb = table1("coupled", it);
  auto with = [&](const std::string& muelu) {
    std::vector<std::string> sets = it;
    sets.push_back("solver.muelu=" + muelu);
    return table1("coupled", sets);
  };
  const RunResult sgs = with("{\"smoother: type\": RELAXATION, \"smoother: params\": "
                             "{\"relaxation: type\": Symmetric Gauss-Seidel}}");
  const RunResult jacobi = with("{\"smoother: type\": RELAXATION}");
  ASSERT_TRUE(cheb.solve && sgs.solve && jacobi.solve);
  EXPECT_NE(cheb.solve->iterations, sgs.solve->iterations);  // a different preconditioner ran
  if (!is_root()) return;
  double umax = 0;
  for (double u : cheb.nodes_table.u) umax = std::max(umax, std::fabs(u));
  for (size_t d = 0; d < cheb.nodes_table.u.size(); ++d) {
    EXPECT_NEAR(sgs.nodes_table.u[d], cheb.nodes_table.u[d], 1e-8 * umax) << d;
    EXPECT_NEAR(jacobi.nodes_table.u[d], cheb.nodes_table.u[d], 1e-8 * umax) << d;
  }
}

// Constraint values that are expressions of x and y (docs/scenes.md): a linear field
// prescribed on the whole boundary of the coupled plate. FEM passes the patch test and
// the moment-matched PD rows are exact on linear fields (docs/balance.md), so the
// solution is that field at every node, to the solver's accuracy (relative residual
// 1e-12 here: u to ~1e-14 of its largest value, 0.02).
TEST(Plate2dInput, ConstraintExpressionsPrescribeALinearFieldThatTheCoupledPlateReproduces) {
  const std::string u = "\"1e-3 * (x + 2 * y)\"", v = "\"1e-3 * (3 * x - y)\"";
  const std::string edge = "u: " + u + ", v: " + v;
  const std::string scene = R"(
domain: {dimension: 2, x: [0, 8], y: [0, 4], spacing: 0.25}
material: {E: 1, nu: 0.3333333333333333, plane: stress}
regions: {pd: [{x: [2, 6], y: [1, 3]}]}
peridynamics: {m: 3, partial_volume: moment}
solver: {tolerance: 1.0e-12}
job:
  type: static
  constraints:
    - {segment: [[0, 0], [8, 0]], )" + edge + R"(}
    - {segment: [[8, 0], [8, 4]], )" + edge + R"(}
    - {segment: [[0, 4], [8, 4]], )" + edge + R"(}
    - {segment: [[0, 0], [0, 4]], )" + edge + R"(}
)";
  const RunResult r = testkit::run_quiet(scene);
  ASSERT_TRUE(r.solve && r.solve->converged);
  ASSERT_GT(r.pd_nodes, 100);
  if (!is_root()) return;
  const NodeTable& t = r.nodes_table;
  int fixed = 0;
  for (size_t n = 0; n < t.x.size(); ++n) {
    const double ue = 1e-3 * (t.x[n] + 2 * t.y[n]), ve = 1e-3 * (3 * t.x[n] - t.y[n]);
    EXPECT_NEAR(t.u[2 * n], ue, 1e-12) << "node " << n;
    EXPECT_NEAR(t.u[2 * n + 1], ve, 1e-12) << "node " << n;
    fixed += t.fixed[2 * n] + t.fixed[2 * n + 1];
  }
  EXPECT_EQ(fixed, 2 * (2 * 33 + 2 * 15));  // every boundary node, both components
}

TEST(Plate2dInput, BadGeometryAndConstraints) {
  const std::string base = R"(
domain: {dimension: 2, x: [0, 8], y: [0, 4], spacing: 1}
material: {E: 1, nu: 0.25, plane: strain}
regions: {pd: [{x: [2, 6], y: [1, 3]}]}
peridynamics: {m: 2}
job:
  type: static
  constraints: [{point: [0, 0], u: 0, v: 0}, {point: [8, 0], v: 0}]
  loads: [{point: [4, 4], fy: -1}]
)";
  auto expect_error = [&](const std::vector<std::string>& set, const std::string& message) {
    SceneOptions o;
    o.overrides = set;
    try {
      const Scene s = testkit::scene_from(base, o);
      const Model m = build_model(s, MPI_COMM_WORLD);
      build_boundary_conditions(s, m);
      FAIL() << "no error; expected: " << message;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  EXPECT_NO_THROW(testkit::run_quiet(base));  // plane strain, PD box inside
  expect_error({"regions.pd=[{x: [2, 9], y: [1, 3]}]"}, "lies outside the domain");
  expect_error({"job.loads.0.point=[4.5, 4]"}, "no node at (4.5, 4)");
  expect_error({"material.thickness=0"}, "'material.thickness': must be positive");
  expect_error({"job.constraints=[{point: [0, 0], u: 0, v: 0}]"},
               "not enough constraints: the rigid-body rotation is free");
  expect_error({"job.constraints=[{point: [0, 0], v: 0}, {point: [8, 0], v: 0}]"},
               "not enough constraints: the rigid-body translation along x is free");
  expect_error({"job.constraints=[{box: {x: [0, 1], y: [0, 0]}, u: 0, v: 0}, {segment: [[0, 0], [8, 0]], v: 0.1}]"},
               "conflicting constraints on node 0 (v)");
  expect_error({"job.constraints=[{box: {x: [8.5, 9], y: [0, 1]}, u: 0}]"}, "lies outside the domain");
  expect_error({"job.tractions=[{segment: [[0, 4], [8, 3]], ty: 1}]"}, "a traction segment must run along a grid line");
  expect_error({"job.constraints=[{segment: [[0, 0], [8, 0]], u: \"q * x\", v: 0}]"},
               "scene key 'job.constraints[0].u': cannot parse");
  expect_error({"job.constraints=[{segment: [[0, 0], [8, 0]], u: \"1 / x\", v: 0}]"},
               "scene key 'job.constraints[0].u': expression '1 / x' is not finite at x = 0.000000, y = 0.000000");
  expect_error({"job.tractions=[{segment: [[0.5, 0.5], [0.5, 0.7]], ty: 1}]"}, "no node lies on the segment");
  expect_error({"job.loads=[{box: {x: [1.2, 1.8], y: [1.2, 1.8]}, fy: 1}]"}, "the box contains no node");
}

TEST(Plate2dInput, EdgeTractionBecomesConsistentNodalForces) {
  // A uniform traction ty on the top edge (length 8, thickness 2) is 8 * 2 * ty in all,
  // half shares at the two corner nodes.
  const std::string scene = R"(
domain: {dimension: 2, x: [0, 8], y: [0, 4], spacing: 1}
material: {E: 1, thickness: 2}
job:
  type: static
  constraints: [{segment: [[0, 0], [8, 0]], u: 0, v: 0}]
  tractions: [{segment: [[0, 4], [8, 4]], ty: -0.25}]
solver: {type: direct}
)";
  const RunResult r = testkit::run_quiet(scene);
  EXPECT_NEAR(r.equilibrium.sum_external[1], -0.25 * 8 * 2, 1e-14);
  EXPECT_NEAR(r.equilibrium.sum_reactions[1], 0.25 * 8 * 2, 1e-12);
  if (is_root()) {
    const NodeTable& t = r.nodes_table;
    EXPECT_NEAR(t.external[2 * (4 * 9 + 0) + 1], -0.25, 1e-15);  // corner: half an edge
    EXPECT_NEAR(t.external[2 * (4 * 9 + 4) + 1], -0.5, 1e-15);   // interior: two halves
  }
}
