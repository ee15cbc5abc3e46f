// Blocks with cut-outs in 3D (domain.cutouts, kokkos_kernels/cutouts.hpp): a cut-out
// that takes a whole slab off a block leaves the smaller block, which fempd solves
// without one - FEM, PD (bond- and state-based) and coupled, along x and along z; an
// L-shaped prism under a uniform traction on its two top faces is in uniaxial stress,
// FEM and coupled alike (inputs/lprism3d_traction.yaml); the matrix-free operator
// agrees with the assembled one around cut-outs; a load on a removed node is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

bool root() { return mpi_rank(MPI_COMM_WORLD) == 0; }

// A block [0, 4] x [0, 2] x [0, 2] at dx = 0.5 fixed on its face x = 0 and loaded at
// its corner (4, 2, 2) - or, with `extent` and `cutout`, a larger block with the
// rest cut out. Bond-based PD at nu = 1/4, state-based (lps) at nu = 0.3.
std::string block(const std::string& extent, const std::string& model, const std::string& cutout) {
  const bool lps = model.find("lps") != std::string::npos;
  const std::string pd = testkit::pd_blocks(model, 2, "[{x: [1, 3], y: [0, 2], z: [0, 1.5]}]");
  return "domain: {dimension: 3, " + extent + ", spacing: 0.5" + cutout + "}\n" +
         "material: {E: 1, nu: " + (lps ? "0.3" : "0.25") + "}\n" + pd +
         "job:\n  type: static\n  constraints:\n    - {box: {x: [0, 0], y: [0, 2], z: [0, 2]}, u: 0, v: 0, w: 0}\n"
         "  loads:\n    - {point: [4, 2, 2], fx: 0.3, fy: -0.2, fz: -1}\n"
         "solver: {type: direct}\noutput: {csv: false, vtu: false}\n";
}

using Position = std::array<double, 3>;

std::map<Position, Position> by_position(const NodeTable& t) {
  std::map<Position, Position> out;
  for (size_t n = 0; n < t.x.size(); ++n) out[{t.x[n], t.y[n], t.z[n]}] = {t.u[3 * n], t.u[3 * n + 1], t.u[3 * n + 2]};
  return out;
}

double norm(const Position& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

}  // namespace

// Along x the cut-out takes [4, 7] off a block [0, 7]; along z it takes [2, 3.5] off
// [0, 3.5]. Either leaves [0, 4] x [0, 2] x [0, 2]: the same elements, bonds, PD nodes
// and displacements, and the removed nodes fixed at zero.
TEST(Cutouts3D, ASlabCutOffIsTheSmallerBlock) {
  const std::string small_extent = "x: [0, 4], y: [0, 2], z: [0, 2]";
  const std::string extents[2] = {"x: [0, 7], y: [0, 2], z: [0, 2]", "x: [0, 4], y: [0, 2], z: [0, 3.5]"};
  const std::string cutouts[2] = {", cutouts: [{x: [4, 7], y: [0, 2], z: [0, 2]}]",
                                  ", cutouts: [{x: [0, 4], y: [0, 2], z: [2, 3.5]}]"};
  for (const std::string model : {"fem", "pd", "coupled", "pd_lps", "coupled_lps"}) {
    const RunResult small = testkit::run_quiet(block(small_extent, model, ""));
    ASSERT_TRUE(small.solve && small.solve->converged) << model;
    for (int axis = 0; axis < 2; ++axis) {
      const std::string what = model + (axis == 0 ? " along x" : " along z");
      const RunResult cut = testkit::run_quiet(block(extents[axis], model, cutouts[axis]));
      ASSERT_TRUE(cut.solve && cut.solve->converged) << what;
      EXPECT_EQ(cut.elements, small.elements) << what;
      EXPECT_EQ(cut.bonds, small.bonds) << what;
      EXPECT_EQ(cut.pd_nodes, small.pd_nodes) << what;
      EXPECT_EQ(cut.pd_nodes + cut.fem_nodes, small.nodes) << what;
      EXPECT_EQ(cut.removed_nodes, axis == 0 ? 6 * 5 * 5 : 9 * 5 * 3) << what;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(cut.equilibrium.sum_reactions[c], small.equilibrium.sum_reactions[c], 1e-12) << what;
      if (!root()) continue;
      const auto a = by_position(small.nodes_table), b = by_position(cut.nodes_table);
      double scale = 0, diff = 0, removed = 0;
      for (const auto& [p, u] : a) {
        const auto it = b.find(p);
        ASSERT_NE(it, b.end()) << what;
        scale = std::max(scale, norm(u));
        diff = std::max(diff, norm({u[0] - it->second[0], u[1] - it->second[1], u[2] - it->second[2]}));
      }
      for (const auto& [p, u] : b)
        if (p[0] > 4.25 || p[2] > 2.25) removed = std::max(removed, norm(u));
      EXPECT_GT(scale, 1.0) << what;
      EXPECT_LT(diff, 1e-11 * scale) << what;
      EXPECT_EQ(removed, 0.0) << what;
    }
  }
}

// inputs/lprism3d_traction.yaml: an L-shaped prism, [0, 2.5] x [0, 1.25] x [0, 2.5]
// less x in [1.25, 2.5], z in [1.25, 2.5], on rollers at z = 0 and pulled by tz =
// sigma on its top face (z = 2.5) and on its step (z = 1.25). Its faces normal to x
// and y, the cut-out's wall included, are free, so the stress is uniaxial: u = (-nu x,
// -nu y, z) sigma / E, exactly, for FEM and for the coupled prism whose PD region (an
// L of two boxes) keeps two horizons from every face.
class LPrism : public ::testing::TestWithParam<const char*> {};

TEST_P(LPrism, UniformTractionOnBothTopFacesGivesUniaxialStress) {
  const std::string variant = GetParam();
  const bool lps = variant == "coupled_lps";
  SceneOptions o;
  o.overrides = {std::string("parameters.model=") + (variant == "fem" ? "fem" : "coupled"),
                 std::string("parameters.pd_model=") + (lps ? "lps" : "bond"), "output.csv=true"};
  const RunResult r = testkit::run_file_quiet("inputs/lprism3d_traction.yaml", o);
  const double E = 2, nu = lps ? 0.3 : 0.25, sigma = 0.3;
  ASSERT_TRUE(r.solve && r.solve->converged);
  EXPECT_EQ(r.removed_nodes, 10 * 11 * 10);  // x, z in (1.25, 2.5]
  EXPECT_EQ(r.elements, 20 * 10 * 20 - 10 * 10 * 10 - (variant == "fem" ? 0 : 12 * 2 * 2 + 2 * 2 * 10));  // less the all-PD cells
  EXPECT_NEAR(r.equilibrium.sum_external[2], sigma * 2 * 1.25 * 1.25, 1e-14);
  EXPECT_NEAR(r.equilibrium.sum_reactions[2], -sigma * 2 * 1.25 * 1.25, 1e-9);
  double worst = 0;
  int checked = 0;
  if (root()) {
    const NodeTable& t = r.nodes_table;
    for (size_t n = 0; n < t.x.size() && n < t.z.size(); ++n) {
      if (t.x[n] > 1.25 + 1e-9 && t.z[n] > 1.25 + 1e-9) continue;  // removed
      const double want[3] = {-nu * sigma * t.x[n] / E, -nu * sigma * t.y[n] / E, sigma * t.z[n] / E};
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(t.u[3 * n + c] - want[c]));
      ++checked;
    }
    EXPECT_EQ(checked, 21 * 11 * 21 - 10 * 11 * 10);
    EXPECT_LT(worst, 1e-9 * sigma * 2.5 / E) << variant;
  }
}

INSTANTIATE_TEST_SUITE_P(Cutouts3D, LPrism, ::testing::Values("fem", "coupled", "coupled_lps"),
                         [](const auto& info) { return std::string(info.param); });

TEST(Cutouts3D, ALoadOnARemovedNodeIsRefused) {
  const std::string yaml =
      block("x: [0, 7], y: [0, 2], z: [0, 2]", "fem", ", cutouts: [{x: [3, 7], y: [0, 2], z: [0, 2]}]");
  try {
    testkit::run_quiet(yaml);
    ADD_FAILURE() << "a load at (4, 2, 2) inside the cut-out ran";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'job.loads[0].point': selects the node at (4, 2, 2), inside domain.cutouts"),
              std::string::npos)
        << e.what();
  }
}

// An imposed quadratic field on a block with a corner and a cavity cut out, the PD
// region over both: the matrix-free operator (which computes its own weighted volumes
// and element rows, kokkos_kernels/lps_matrix_free.cpp and matrix_free.cpp) and the
// assembled rows give the same forces and e_r, bond-based and state-based, coupled;
// and the out-of-balance force adds up to sum f.
TEST(Cutouts3D, MatrixFreeAndAssembledForcesAgreeAroundCutOuts) {
  for (const char* law : {"bond", "lps"}) {
    const std::string scene = std::string(R"(
domain:
  dimension: 3
  x: [0, 4]
  y: [0, 3]
  z: [0, 3]
  spacing: 0.5
  cutouts: [{x: [2.5, 4], y: [1.5, 3], z: [1.5, 3]}, {x: [1, 1.5], y: [1, 2], z: [0.5, 2]}]
material: {E: 1, nu: )") + (std::string(law) == "lps" ? "0.3" : "0.25") + R"(}
regions: {pd: [{x: [0.5, 3.5], y: [0.5, 2.5], z: [0, 2.5]}]}
peridynamics: {m: 2, model: )" + law + R"(}
job: {type: imposed_displacement, displacement: {u: "0.01 * x * y", v: "0.02 * x * z", w: "0.01 * z * z"}}
output: {csv: true, vtu: false}
)";
    SceneOptions free_o, csr_o;
    free_o.overrides = {"job.matrix_free=true"};
    csr_o.overrides = {"job.matrix_free=false"};
    const RunResult free = testkit::run_quiet(scene, free_o), csr = testkit::run_quiet(scene, csr_o);
    EXPECT_GT(csr.removed_nodes, 0) << law;
    ASSERT_EQ(free.equilibrium.e_r.size(), csr.equilibrium.e_r.size()) << law;
    for (size_t c = 0; c < csr.equilibrium.e_r.size(); ++c)
      EXPECT_NEAR(free.equilibrium.e_r[c], csr.equilibrium.e_r[c], 1e-12 * (1 + std::fabs(csr.equilibrium.e_r[c]))) << law;
    // K + K_c balances (coupled_csr.hpp) only if the complement's rows drop the bonds
    // and cells the coupled rows drop: the out-of-balance force o = -K_c u then adds
    // up to sum f, per component.
    for (int c = 0; c < 3; ++c) {
      const double o = csr.out_of_balance.fem[c] + csr.out_of_balance.pd[c];
      EXPECT_NEAR(o, csr.equilibrium.sum_f[c], 1e-13 * csr.equilibrium.sum_abs_f[c]) << law << " component " << c;
      EXPECT_GT(std::fabs(csr.out_of_balance.pd[c]), 1e-6 * csr.equilibrium.sum_abs_f[c]) << law << " component " << c;
    }
    if (!root()) continue;
    const testkit::ForceDifference d = testkit::force_difference(csr.nodes_table, free.nodes_table);
    EXPECT_GT(d.scale, 0.0) << law;
    EXPECT_LT(d.diff, 1e-12 * d.scale) << law;
  }
}
