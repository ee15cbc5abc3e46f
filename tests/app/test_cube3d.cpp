// 3D scenes end to end (issue #12): inputs/cube3d_patch.yaml's linear and quadratic
// patch tests on a FEM-only, PD-only and coupled cube, the figures its header states,
// against the continuum's nodal forces worked out by hand; and the stored-matrix
// imposed run against the matrix-free one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

RunResult run_cube(const std::string& field, const std::string& model, std::vector<std::string> more = {}) {
  SceneOptions o;
  o.overrides = {"parameters.field=" + field, "parameters.model=" + model, "output.csv=true"};
  o.overrides.insert(o.overrides.end(), more.begin(), more.end());
  return testkit::run_file_quiet("inputs/cube3d_patch.yaml", o);
}

constexpr double kA = 1e-3, kDx = 0.125, kSide = 2.0, kHorizon = 2 * kDx;

// Nodes farther than a horizon (plus a cell, for the rows' reach) from the surface.
bool interior(const NodeTable& t, size_t n) {
  const double edge = std::min({t.x[n], kSide - t.x[n], t.y[n], kSide - t.y[n], t.z[n], kSide - t.z[n]});
  return edge > kHorizon + kDx - 1e-9;
}

// The largest |f - want| of interior FEM nodes and of interior PD nodes, over |want|.
struct Misses {
  double fem = 0, pd = 0;
  int fem_nodes = 0, pd_nodes = 0;
};

Misses interior_misses(const NodeTable& t, const double want[3], double scale) {
  Misses m;
  for (size_t n = 0; n < t.x.size(); ++n) {
    if (!interior(t, n)) continue;
    double miss = 0;
    for (int c = 0; c < 3; ++c) miss = std::max(miss, std::fabs(t.f[3 * n + c] - want[c]));
    if (t.is_pd[n]) m.pd = std::max(m.pd, miss / scale), ++m.pd_nodes;
    else m.fem = std::max(m.fem, miss / scale), ++m.fem_nodes;
  }
  return m;
}

double largest_e_r(const RunResult& r) {
  double e = 0;
  for (double v : r.equilibrium.e_r) e = std::max(e, std::fabs(v));
  return e;
}

}  // namespace

// Linear fields: no force inside the cube, FEM and PD alike, and e_r at round-off.
TEST(Cube3D, LinearPatchLeavesNoInteriorForce) {
  for (const char* model : {"coupled", "fem", "pd"}) {
    const RunResult r = run_cube("linear", model);
    ASSERT_EQ(r.dim, 3);
    EXPECT_LT(largest_e_r(r), 1e-14) << model;
    if (mpi_rank(MPI_COMM_WORLD) != 0) continue;
    const double zero[3] = {0, 0, 0};
    // The scale of one node's force: a bond or element term, E a dx^2 (E = 1).
    const Misses m = interior_misses(r.nodes_table, zero, kA * kDx * kDx);
    EXPECT_LT(m.fem, 1e-12) << model;
    EXPECT_LT(m.pd, 1e-12) << model;
    EXPECT_EQ(m.fem_nodes + m.pd_nodes, 11 * 11 * 11) << model;  // 17 - 2 * 3 per axis
  }
}

// Quadratic fields: u = a (x^2, x y, y z) gives mu lap u + (lambda + mu) grad div u =
// a (2 mu + 3 (lambda + mu), lambda + mu, 0) = a (3.2, 0.8, 0) with lambda = mu = 0.4
// (E = 1, nu = 1/4); each interior node carries -dx^3 times it. Hexahedra are exact
// on quadratics, PD rows with moment-matched weights too, and the coupled cube
// balances; PA-HHB's PD rows miss by their lattice error and unbalance it.
TEST(Cube3D, QuadraticPatchGivesNaviersForceEverywhereInside) {
  const double V = kDx * kDx * kDx;
  const double want[3] = {-V * kA * 3.2, -V * kA * 0.8, 0.0};
  const double scale = V * kA * 3.2;
  for (const char* model : {"coupled", "fem", "pd"}) {
    const RunResult r = run_cube("quadratic", model);
    EXPECT_LT(largest_e_r(r), 1e-14) << model;
    if (mpi_rank(MPI_COMM_WORLD) != 0) continue;
    const Misses m = interior_misses(r.nodes_table, want, scale);
    EXPECT_LT(m.fem, 1e-12) << model;
    EXPECT_LT(m.pd, 1e-12) << model;
    if (std::string(model) == "coupled") {
      EXPECT_EQ(m.pd_nodes, 9 * 9 * 9);  // the PD cube lies inside
    }
  }
  const RunResult hhb = run_cube("quadratic", "coupled", {"peridynamics.partial_volume=hhb"});
  EXPECT_GT(std::fabs(hhb.equilibrium.e_r[0]), 1e-2) << "measured 2.5e-2";
  if (mpi_rank(MPI_COMM_WORLD) == 0) {
    const Misses m = interior_misses(hhb.nodes_table, want, scale);
    EXPECT_LT(m.fem, 1e-12);
    EXPECT_GT(m.pd, 0.05) << "PA-HHB's lattice error at m = 2";
  }
}

// The stored matrix (job.matrix_free: false: Tpetra rows, ordered_apply) gives the
// matrix-free forces.
TEST(Cube3D, StoredRowsGiveTheMatrixFreeForces) {
  const RunResult free = run_cube("quadratic", "coupled");
  const RunResult stored = run_cube("quadratic", "coupled", {"job.matrix_free=false"});
  EXPECT_GT(stored.nnz, 0);
  if (mpi_rank(MPI_COMM_WORLD) != 0) return;
  const auto &a = free.nodes_table.f, &b = stored.nodes_table.f;
  ASSERT_EQ(a.size(), b.size());
  double worst = 0, scale = 0;
  for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::fabs(a[k] - b[k])), scale = std::max(scale, std::fabs(a[k]));
  EXPECT_LT(worst, 1e-13 * scale);  // measured 3e-16 of the scale
}

// The same cube on all ranks and on each rank alone gives the same nodal forces bit
// for bit (each row sums in global column order), and sums that agree to 1e-12 of
// sum |f| (compensated sums per rank, then over the ranks; the z sums are round-off,
// -1.3e-18, and differ in their last bits: tests/app/test_rank_invariance.cpp's bound).
// The out-of-balance case, so that the x and y sums are not round-off.
TEST(Cube3D, ForcesDoNotDependOnTheRanks) {
  SceneOptions o;
  o.overrides = {"parameters.field=quadratic", "peridynamics.partial_volume=hhb", "output.csv=true"};
  const Scene scene = load_scene("inputs/cube3d_patch.yaml", o);
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult all = run_scene(scene, MPI_COMM_WORLD, quiet);
  const RunResult one = run_scene(scene, MPI_COMM_SELF, quiet);
  for (int c = 0; c < 3; ++c) {
    const double scale = all.equilibrium.sum_abs_f[size_t(c)];
    EXPECT_NEAR(all.equilibrium.sum_f[size_t(c)], one.equilibrium.sum_f[size_t(c)], 1e-12 * scale) << c;
    EXPECT_NEAR(all.equilibrium.sum_abs_f[size_t(c)], one.equilibrium.sum_abs_f[size_t(c)], 1e-12 * scale) << c;
  }
  if (mpi_rank(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(all.nodes_table.f, one.nodes_table.f);
    EXPECT_EQ(all.nodes_table.out_of_balance, one.nodes_table.out_of_balance);
  }
}

// Face tractions (job.tractions on a flat box, src/bc/boundary_conditions.cpp): a
// cube on rollers at z = 0 pulled by a uniform tz on z = 2. The consistent nodal
// forces are sigma dx^2 / 4 per cell face at each corner (corner, edge and inside
// nodes of the face in 1 : 2 : 4), summing to sigma A; and the solution is uniaxial
// stress, u = -nu sigma x / E, v = -nu sigma y / E, w = sigma z / E, which trilinear
// hexahedra and PD rows with whole families hold exactly: FEM-only, and coupled with a
// PD box inside - bond-based at nu = 1/4, and state-based (LPS) at nu = 0.3, where a
// PD row holds the field only if its partners' horizons are whole too: the box lies
// twice the stencil's reach along an axis (2 x 2 dx = 0.5) inside the cube. One cell
// closer, the surface cuts them and the field misses by 4e-3 of w (measured).
class CubeTraction : public ::testing::TestWithParam<const char*> {};

TEST_P(CubeTraction, UniformTractionGivesUniaxialStress) {
  const std::string variant = GetParam();
  const bool lps = variant == "coupled_lps";
  const std::string pd = variant == "fem" ? "[]" : "[{x: [0.5, 1.5], y: [0.5, 1.5], z: [0.5, 1.5]}]";
  const double E = 2, nu = lps ? 0.3 : 0.25, sigma = 0.3, dx = 0.125;
  const std::string yaml = R"(
domain: {dimension: 3, x: [0, 2], y: [0, 2], z: [0, 2], spacing: 0.125}
material: {E: 2, nu: )" + std::string(lps ? "0.3" : "0.25") + R"(}
regions: {pd: )" + pd + R"(}
peridynamics: {m: 2, model: )" + (lps ? "lps" : "bond") + R"(}
output: {csv: true}
job:
  type: static
  constraints:
    - {box: {x: [0, 2], y: [0, 2], z: [0, 0]}, w: 0}
    - {point: [0, 0, 0], u: 0, v: 0}
    - {point: [2, 0, 0], v: 0}
  tractions: [{box: {x: [0, 2], y: [0, 2], z: [2, 2]}, tz: 0.3}]
)";
  const RunResult r = testkit::run_quiet(yaml);
  ASSERT_TRUE(r.solve && r.solve->converged);
  EXPECT_EQ(r.pd_nodes, variant == "fem" ? 0 : 9 * 9 * 9);
  EXPECT_NEAR(r.equilibrium.sum_external[2], sigma * 4.0, 1e-14);
  EXPECT_EQ(r.equilibrium.sum_external[0], 0.0);
  EXPECT_NEAR(r.equilibrium.sum_reactions[2], -sigma * 4.0, 1e-9);
  double worst = 0;
  int top = 0;
  if (mpi_rank(testkit::world()) == 0) {
    const NodeTable& t = r.nodes_table;
    EXPECT_EQ(t.z.size(), size_t(17 * 17 * 17));  // no ASSERT here: the other ranks wait in the broadcasts below
    for (size_t n = 0; n < t.x.size() && n < t.z.size(); ++n) {
      const double want[3] = {-nu * sigma * t.x[n] / E, -nu * sigma * t.y[n] / E, sigma * t.z[n] / E};
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(t.u[3 * n + c] - want[c]));
      if (t.z[n] < 2 - 1e-9) {
        EXPECT_EQ(t.external[3 * n + 2], 0.0) << "node " << n;
        continue;
      }
      ++top;
      const bool x_edge = t.x[n] < 1e-9 || t.x[n] > 2 - 1e-9, y_edge = t.y[n] < 1e-9 || t.y[n] > 2 - 1e-9;
      const double cells = (x_edge ? 1 : 2) * (y_edge ? 1 : 2);
      EXPECT_NEAR(t.external[3 * n + 2], sigma * dx * dx / 4 * cells, 1e-16) << "node " << n;
    }
  }
  MPI_Bcast(&worst, 1, MPI_DOUBLE, 0, testkit::world());
  MPI_Bcast(&top, 1, MPI_INT, 0, testkit::world());
  EXPECT_EQ(top, 17 * 17);
  EXPECT_LT(worst, 1e-8 * sigma * 2 / E) << "against the uniaxial-stress field (solver accuracy)";
}
INSTANTIATE_TEST_SUITE_P(Cube3D, CubeTraction, ::testing::Values("fem", "coupled", "coupled_lps"),
                         [](const auto& info) { return std::string(info.param); });
