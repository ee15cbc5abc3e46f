// Two materials: a layered bar against its series-spring solution, a layered FEM
// plate against the consistent nodal forces of its exact field, a zoned PD plate
// against Newton's third law; and one material given as a zone changes nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

bool root() { return mpi_rank(MPI_COMM_WORLD) == 0; }

RunResult layered_bar(double contrast, const std::string& solver) {
  SceneOptions o;
  o.overrides = {"parameters.contrast=" + std::to_string(contrast), "solver.type=" + solver,
                 "solver.tolerance=1e-13", "output.csv=false", "output.vtu=false"};
  return testkit::run_file_quiet("inputs/bar1d_layered.yaml", o);
}

}  // namespace

TEST(MaterialZones, LayeredBarFollowsTheSeriesSolutionToItsRoundOffFloor) {
  for (double contrast : {1e-3, 1.0, 1e3, 1e6}) {
    for (const char* solver : {"direct", "iterative"}) {
      const RunResult r = layered_bar(contrast, solver);
      ASSERT_TRUE(r.solve && r.solve->converged) << contrast << " " << solver;
      // The error this representation allows: eps ||K|| ||u|| / ||F|| (the floor the
      // run reports) in relative force, hence the same times the compliance in u.
      // ||K|| = 4 E_max A / dx (a FEM row), ||u|| = u(1), ||F|| = 1.
      const double u_scale = 0.5 + 0.5 / contrast;
      const double floor = r.solve->round_off_floor;
      EXPECT_LT(floor, 1.5 * 2.2205e-16 * 400 * std::max(1.0, contrast) * u_scale) << contrast;
      EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 4 * floor + 1e-14) << contrast << " " << solver;
      if (!root()) continue;
      const NodeTable& t = r.nodes_table;
      double err = 0;
      for (size_t n = 0; n < t.x.size(); ++n) {
        const double x = t.x[n];
        const double exact = x <= 0.5 ? x : 0.5 + (x - 0.5) / contrast;
        err = std::max(err, std::fabs(t.u[n] - exact));
      }
      EXPECT_LT(err, 4 * floor * u_scale + 1e-14) << contrast << " " << solver;
      EXPECT_NEAR(t.reaction[0], -1.0, 4 * floor + 1e-13);
    }
  }
}

TEST(MaterialZones, OneMaterialAsAZoneIsBitwiseTheHomogeneousBar) {
  SceneOptions o;
  o.overrides = {"output.csv=false", "output.vtu=false"};
  const RunResult plain = testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
  o.overrides.push_back("material.zones=[{x: [0.45, 1], E: 1}]");
  const RunResult zoned = testkit::run_file_quiet("inputs/bar1d_static.yaml", o);
  EXPECT_EQ(plain.equilibrium.e_r[0], zoned.equilibrium.e_r[0]);
  if (root()) {
    EXPECT_EQ(plain.nodes_table.u, zoned.nodes_table.u);
  }
}

TEST(MaterialZones, LayeredFemPlateCarriesTheExactStressOfEachLayer) {
  // FEM plate [0, 4] x [0, 2], dx = 0.5, E = 1 below y = 1 and E = 1e6 above;
  // imposed u = e x, v = -nu e y (uniform strain, stress e E per layer): interior
  // nodes are free of force, and each node of the right edge carries e E t times
  // its tributary height in each layer.
  const double e = 1e-3, stiff = 1e6;
  const std::string yaml = R"(
domain: {dimension: 2, x: [0, 4], y: [0, 2], spacing: 0.5}
material: {E: 1, nu: 0.3, zones: [{x: [0, 4], y: [1, 2], E: 1e6}]}
job: {type: imposed_displacement, displacement: {u: "1e-3 * x", v: "-0.3e-3 * y"}}
output: {csv: false, vtu: false}
)";
  const RunResult r = testkit::run_quiet(yaml);
  if (!root()) return;
  const NodeTable& t = r.nodes_table;
  const double dx = 0.5, tol = 1e-12 * stiff * e;
  for (size_t n = 0; n < t.x.size(); ++n) {
    const double x = t.x[n], y = t.y[n];
    const bool left = x < 1e-12, right = x > 4 - 1e-12, bottom = y < 1e-12, top = y > 2 - 1e-12;
    if (!left && !right && !bottom && !top) {
      EXPECT_NEAR(t.f[2 * n], 0.0, tol) << "interior node " << n;
      EXPECT_NEAR(t.f[2 * n + 1], 0.0, tol) << "interior node " << n;
    }
    if (right) {
      // Tributary heights: dx / 2 on each side of the node, in the layer it lies in.
      const double below = y - dx / 2 < 0 ? 0 : dx / 2, above = y + dx / 2 > 2 ? 0 : dx / 2;
      const double E_below = y <= 1 + 1e-12 ? 1.0 : stiff, E_above = y < 1 - 1e-12 ? 1.0 : stiff;
      EXPECT_NEAR(t.f[2 * n], e * (E_below * below + E_above * above), tol) << "right-edge node at y = " << y;
    }
  }
  EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-13);
}

TEST(MaterialZones, ZonedPdPlateKeepsNewtonsThirdLaw) {
  // All-PD plate with a stiff inclusion: bond scales are symmetric (the series
  // mean does not depend on the bond's direction), so K is symmetric and the
  // internal forces of any field sum to zero.
  const std::string yaml = R"(
domain: {dimension: 2, x: [0, 6], y: [0, 4], spacing: 0.5}
material: {E: 1, zones: [{x: [2, 3.7], y: [1, 3], E: 1e4}]}
regions: {pd: all}
peridynamics: {m: 3}
job: {type: imposed_displacement, matrix_free: false, displacement: {u: "1e-3 * x * y", v: "1e-3 * x^2"}}
output: {csv: false, vtu: false}
)";
  const Scene scene = testkit::scene_from(yaml);
  const Model model = build_model(scene, testkit::world());
  const auto K = testkit::gather_matrix(assemble_rows(model, testkit::world()).rows, 2, testkit::world());
  double kmax = 0, asym = 0;
  for (const auto& [ij, v] : K) {
    kmax = std::max(kmax, std::fabs(v));
    const auto t = K.find({ij.second, ij.first});
    asym = std::max(asym, std::fabs(v - (t == K.end() ? 0.0 : t->second)));
  }
  EXPECT_LT(asym, 1e-13 * kmax);
  const RunResult r = testkit::run_quiet(yaml);
  EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-13);
  EXPECT_LT(std::fabs(r.equilibrium.e_r[1]), 1e-13);
}
