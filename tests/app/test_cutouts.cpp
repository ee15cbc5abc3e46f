// Bodies with cut-outs (domain.cutouts, kokkos_kernels/cutouts.hpp): a cut-out that
// takes a whole strip off a plate leaves the smaller rectangle, which fempd solves
// without one - FEM, PD (bond- and state-based) and coupled, to the round-off of the direct solve; the
// iterative solvers agree with it on an L-shaped plate; bad cut-outs are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

bool root() { return mpi_rank(MPI_COMM_WORLD) == 0; }

// A plate fixed on its left edge, pulled and bent at its upper right node (6, 4).
std::string strip_plate(const std::string& domain_x, const std::string& model, const std::string& extra) {
  // State-based (lps) at nu = 0.2, which bond-based PD cannot have.
  const bool lps = model.find("lps") != std::string::npos;
  const std::string pd = testkit::pd_blocks(model, 3, "[{x: [2, 4.5], y: [0, 4]}]");
  return "domain: {dimension: 2, x: " + domain_x + ", y: [0, 4], spacing: 0.5" + extra + "}\n" +
         "material: {E: 1, nu: " + (lps ? "0.2" : "0.3333333333333333") + "}\n" + pd +
         "job:\n  type: static\n  constraints:\n    - {segment: [[0, 0], [0, 4]], u: 0, v: 0}\n"
         "  loads:\n    - {point: [6, 4], fx: 0.3, fy: -1}\n"
         "solver: {type: direct}\noutput: {csv: false, vtu: false}\n";
}

// u of every node by its coordinates.
std::map<std::pair<double, double>, std::pair<double, double>> by_position(const NodeTable& t) {
  std::map<std::pair<double, double>, std::pair<double, double>> out;
  for (size_t n = 0; n < t.x.size(); ++n) out[{t.x[n], t.y[n]}] = {t.u[2 * n], t.u[2 * n + 1]};
  return out;
}

}  // namespace

TEST(Cutouts, AStripCutOffIsTheSmallerPlate) {
  for (const std::string model : {"fem", "pd", "coupled", "pd_lps", "coupled_lps"}) {
    const RunResult small = testkit::run_quiet(strip_plate("[0, 6]", model, ""));
    const RunResult cut = testkit::run_quiet(strip_plate("[0, 10]", model, ", cutouts: [{x: [6, 10], y: [0, 4]}]"));
    ASSERT_TRUE(small.solve && small.solve->converged) << model;
    ASSERT_TRUE(cut.solve && cut.solve->converged) << model;
    EXPECT_EQ(cut.elements, small.elements) << model;
    EXPECT_EQ(cut.bonds, small.bonds) << model;
    EXPECT_EQ(cut.pd_nodes, small.pd_nodes) << model;
    EXPECT_EQ(cut.pd_nodes + cut.fem_nodes, small.nodes) << model;
    // The removed nodes carry no reaction: the supports' sums are the small plate's
    // (which the coupled rows need not balance against the load: docs/balance.md).
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(cut.equilibrium.sum_reactions[c], small.equilibrium.sum_reactions[c], 1e-12) << model;
      if (model.rfind("coupled", 0) != 0) {
        EXPECT_NEAR(cut.equilibrium.sum_reactions[c], c == 0 ? -0.3 : 1.0, 1e-12) << model;
      }
    }
    if (!root()) continue;
    const auto a = by_position(small.nodes_table), b = by_position(cut.nodes_table);
    double scale = 0, diff = 0, removed = 0;
    for (const auto& [xy, u] : a) {
      const auto it = b.find(xy);
      ASSERT_NE(it, b.end());
      scale = std::max(scale, std::hypot(u.first, u.second));
      diff = std::max(diff, std::hypot(u.first - it->second.first, u.second - it->second.second));
    }
    for (const auto& [xy, u] : b)
      if (xy.first > 6.25) removed = std::max(removed, std::hypot(u.first, u.second));
    EXPECT_GT(scale, 1.0) << model;
    EXPECT_LT(diff, 1e-11 * scale) << model;
    EXPECT_EQ(removed, 0.0) << model;  // fixed at zero
  }
}

TEST(Cutouts, IterativeSolversAgreeWithTheDirectOneOnAnLShape) {
  // [0, 8]^2 less [4, 8] x [0, 4], fixed at the bottom of the vertical arm, loaded at
  // the free end of the horizontal one; PD box around the re-entrant corner.
  const std::string base = R"(
domain: {dimension: 2, x: [0, 8], y: [0, 8], spacing: 0.25, cutouts: [{x: [4, 8], y: [0, 4]}]}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [2, 5], y: [3, 6]}]}
peridynamics: {m: 3}
job:
  type: static
  constraints: [{segment: [[0, 0], [4, 0]], u: 0, v: 0}]
  loads: [{point: [7.5, 4], fy: 1}]
output: {csv: false, vtu: false}
)";
  SceneOptions direct;
  direct.overrides = {"solver.type=direct"};
  const RunResult ref = testkit::run_quiet(base, direct);
  ASSERT_TRUE(ref.solve && ref.solve->converged);
  for (const char* pre : {"geometric", "muelu"}) {
    SceneOptions o;
    o.overrides = {"solver.type=iterative", std::string("solver.preconditioner=") + pre, "solver.tolerance=1e-11"};
    const RunResult r = testkit::run_quiet(base, o);
    ASSERT_TRUE(r.solve && r.solve->converged) << pre;
    EXPECT_LT(r.solve->iterations, 60) << pre;
    if (!root()) continue;
    double scale = 0, diff = 0;
    for (size_t k = 0; k < ref.nodes_table.u.size(); ++k) {
      scale = std::max(scale, std::fabs(ref.nodes_table.u[k]));
      diff = std::max(diff, std::fabs(ref.nodes_table.u[k] - r.nodes_table.u[k]));
    }
    EXPECT_LT(diff, 1e-7 * scale) << pre;
  }
}

TEST(Cutouts, BadCutoutsAreRefusedByName) {
  const std::string plate = R"(
domain: {dimension: 2, x: [0, 4], y: [0, 4], spacing: 0.5}
material: {E: 1, nu: 0.3333333333333333}
job: {type: static, constraints: [{segment: [[0, 0], [0, 4]], u: 0, v: 0}], loads: [{point: [4, 4], fy: 1}]}
output: {csv: false, vtu: false}
)";
  auto refused = [&](const std::vector<std::string>& overrides, const std::string& needle) {
    SceneOptions o;
    o.overrides = overrides;
    try {
      testkit::run_quiet(plate, o);
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "not refused: " << needle;
  };
  refused({"domain.cutouts=[{x: [1, 2.2], y: [1, 2]}]"}, "'domain.cutouts[0]': a cut-out's edges must lie on grid lines");
  refused({"domain.cutouts=[{x: [1, 5], y: [1, 2]}]"}, "'domain.cutouts[0]': the cut-out x in [1, 5]");
  refused({"domain.cutouts=[{x: [0, 4], y: [0, 4]}]"}, "'domain.cutouts': the cut-outs take out the whole domain");
  refused({"domain.cutouts={x: [1, 2], y: [1, 2]}"}, "'domain.cutouts': expected a list of boxes");
  refused({"domain.cutouts=[{x: [3, 4], y: [3, 4]}]"},
          "'job.loads[0].point': selects the node at (4, 4), inside domain.cutouts");
  refused({"domain.cutouts=[{x: [1, 2], y: [1, 2]}]", "material.zones=[{x: [1.5, 3], y: [0, 4], E: 2}]"},
          "'material.zones[0]': overlaps domain.cutouts[0]");
}

// An imposed field on an L: the matrix-free operator (which computes its own weighted
// volumes, kokkos_kernels/lps_matrix_free.cpp) and the assembled rows give the same
// forces, bond-based and state-based, coupled.
TEST(Cutouts, MatrixFreeAndAssembledForcesAgreeOnAnLShape) {
  for (const char* law : {"bond", "lps"}) {
    const std::string scene = std::string(R"(
domain: {dimension: 2, x: [0, 8], y: [0, 8], spacing: 0.5, cutouts: [{x: [4, 8], y: [0, 4]}]}
material: {E: 1, nu: )") + (std::string(law) == "lps" ? "0.2" : "0.3333333333333333") + R"(}
regions: {pd: [{x: [2, 6], y: [2, 6]}]}
peridynamics: {m: 3, model: )" + law + R"(}
job: {type: imposed_displacement, displacement: {u: "0.01 * x * y", v: "0.02 * x * x"}}
output: {csv: true, vtu: false}
)";
    SceneOptions free_o, csr_o;
    free_o.overrides = {"job.matrix_free=true"};
    csr_o.overrides = {"job.matrix_free=false"};
    const RunResult free = testkit::run_quiet(scene, free_o), csr = testkit::run_quiet(scene, csr_o);
    if (!root()) continue;
    const testkit::ForceDifference d = testkit::force_difference(csr.nodes_table, free.nodes_table);
    EXPECT_GT(d.scale, 0.0) << law;
    EXPECT_LT(d.diff, 1e-12 * d.scale) << law;
  }
}
