// Coarse finite elements end to end (regions.fem_coarsening, src/model/fem_coarsening.hpp):
// - a plate whose blocks are all coarse is the plate meshed at k dx: the same
//   displacements and nodal forces at the coarse mesh's nodes (k = 2 and 4); so is
//   a 3D block (hexahedra, k = 2) and a 1D bar (k = 3);
// - a coupled plate with coarse elements around its PD box passes the static linear
//   patch test at every node, tied ones included;
// - equilibrium holds to the solver's accuracy with the tied model's forces.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <map>
#include <string>
#include <utility>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// A 4 x 2 plate (2D) or 4 x 2 x 2 block (3D) held at block corners against the
// rigid-body modes and loaded at two: every block can be coarse at k = 2 (and 4 in
// 2D), so the tied body is the body meshed at k dx.
std::string corner_loaded(int dim, double dx, int k) {
  const bool d3 = dim == 3;
  return "domain: {dimension: " + std::to_string(dim) + ", x: [0, 4], y: [0, 2]" + (d3 ? ", z: [0, 2]" : "") +
         ", spacing: " + std::to_string(dx) + "}\n" + "material: {E: 1, nu: 0.3}\n" +
         "regions: {fem_coarsening: " + std::to_string(k) + "}\n" +
         "solver: {preconditioner: MueLu, tolerance: 1.0e-12}\n"
         "output: {csv: true}\n"
         "job:\n  type: static\n  constraints:\n" +
         (d3 ? "    - {point: [0, 0, 0], u: 0, v: 0, w: 0}\n    - {point: [4, 0, 0], v: 0, w: 0}\n"
               "    - {point: [0, 2, 0], w: 0}\n"
               "  loads:\n    - {point: [4, 2, 2], fx: 1, fy: 0.5, fz: -0.3}\n    - {point: [2, 1, 2], fz: -1}\n"
             : "    - {point: [0, 0], u: 0, v: 0}\n    - {point: [0, 2], u: 0}\n    - {point: [4, 0], v: 0}\n"
               "  loads:\n    - {point: [4, 2], fx: 1, fy: 0.5}\n    - {point: [2, 1.2], fy: -1}\n");
}
// The same in 1D: a bar held at one end, loaded at the other and in its middle.
std::string end_loaded_bar(double dx, int k) {
  return "domain: {dimension: 1, x: [0, 6], spacing: " + std::to_string(dx) + "}\n" +
         "material: {E: 2}\nregions: {fem_coarsening: " + std::to_string(k) + "}\n" +
         "output: {csv: true}\njob:\n  type: static\n  constraints: [{point: [0], u: 0}]\n"
         "  loads: [{point: [6], fx: 1}, {point: [3], fx: -0.5}]\n";
}

using Position = std::array<long long, 3>;
std::map<Position, size_t> by_position(const NodeTable& t, double unit) {
  std::map<Position, size_t> m;
  for (size_t n = 0; n < t.x.size(); ++n)
    m[{std::llround(t.x[n] / unit), t.y.empty() ? 0 : std::llround(t.y[n] / unit),
       t.z.empty() ? 0 : std::llround(t.z[n] / unit)}] = n;
  return m;
}

// The tied run against the coarse run at the coarse run's nodes: the largest
// differences of u and f relative to their largest values, and the largest force
// at a tied node (nodes off the coarse grid).
struct Agreement {
  double du = 0, df = 0, f_tied = 0;
};
Agreement compare(const RunResult& tied, const RunResult& coarse, double dx, int dim) {
  const NodeTable &a = tied.nodes_table, &b = coarse.nodes_table;
  const auto at = by_position(a, 0.01 * dx);
  const auto b_at = by_position(b, 0.01 * dx);
  double u_max = 0, f_max = 0;
  Agreement out;
  for (const auto& [pos, n] : b_at) {
    const size_t m = at.at(pos);
    for (int c = 0; c < dim; ++c) {
      out.du = std::max(out.du, std::fabs(a.u[dim * m + c] - b.u[dim * n + c]));
      u_max = std::max(u_max, std::fabs(b.u[dim * n + c]));
      out.df = std::max(out.df, std::fabs(a.f[dim * m + c] - b.f[dim * n + c]));
      f_max = std::max(f_max, std::fabs(b.f[dim * n + c]));
    }
  }
  for (const auto& [pos, m] : at)
    if (!b_at.count(pos))  // off the coarse grid: a tied node, as every block is coarse
      for (int c = 0; c < dim; ++c) out.f_tied = std::max(out.f_tied, std::fabs(a.f[dim * m + c]));
  out.du /= u_max, out.df /= f_max;
  return out;
}

}  // namespace

TEST(FemCoarsening, AllCoarseBlocksAreTheCoarseMesh) {
  for (int k : {2, 4}) {
    const double dx = 0.1;
    const RunResult tied = testkit::run_quiet(corner_loaded(2, dx, k));
    const RunResult coarse = testkit::run_quiet(corner_loaded(2, k * dx, 1));
    ASSERT_TRUE(tied.coarsening.has_value());
    EXPECT_EQ(tied.coarsening->coarse_elements, (40 / k) * (20 / k));
    EXPECT_EQ(tied.coarsening->solved_dofs, coarse.dofs);
    EXPECT_FALSE(coarse.coarsening.has_value());
    for (const RunResult* r : {&tied, &coarse}) {
      ASSERT_TRUE(r->solve && r->solve->converged);
      for (int c = 0; c < 2; ++c) EXPECT_LT(std::fabs(r->equilibrium.imbalance[size_t(c)]), 1e-10);
    }
    if (mpi_rank(MPI_COMM_WORLD) != 0) continue;
    const Agreement d = compare(tied, coarse, dx, 2);
    EXPECT_LT(d.du, 1e-9) << "k " << k;
    EXPECT_LT(d.df, 1e-9) << "k " << k;
    EXPECT_EQ(d.f_tied, 0.0) << "k " << k;  // the tied model's forces sit on the masters
  }
}

TEST(FemCoarsening, AllCoarseBlocksAreTheCoarseMeshIn3DAnd1D) {
  struct Case {
    int dim;
    double dx;
    std::string fine, coarse;
  };
  const Case cases[] = {{3, 0.25, corner_loaded(3, 0.25, 2), corner_loaded(3, 0.5, 1)},
                        {1, 0.1, end_loaded_bar(0.1, 3), end_loaded_bar(0.3, 1)}};
  for (const Case& c : cases) {
    const RunResult tied = testkit::run_quiet(c.fine);
    const RunResult coarse = testkit::run_quiet(c.coarse);
    ASSERT_TRUE(tied.coarsening.has_value()) << c.dim;
    EXPECT_EQ(tied.coarsening->solved_dofs, coarse.dofs) << c.dim;
    ASSERT_TRUE(tied.solve && tied.solve->converged && coarse.solve && coarse.solve->converged);
    for (int d = 0; d < c.dim; ++d) EXPECT_LT(std::fabs(tied.equilibrium.imbalance[size_t(d)]), 1e-10);
    if (mpi_rank(MPI_COMM_WORLD) != 0) continue;
    const Agreement a = compare(tied, coarse, c.dx, c.dim);
    EXPECT_LT(a.du, 1e-9) << c.dim;
    EXPECT_LT(a.df, 1e-9) << c.dim;
    EXPECT_EQ(a.f_tied, 0.0) << c.dim;
  }
}

// u = 1e-3 (x + 0.5 y, 0.3 x - y) prescribed on the plate's edges, a PD box in its
// middle: the solve must give the linear field at every node.
TEST(FemCoarsening, CoupledStaticLinearPatchIsExactThroughCoarseElements) {
  const std::string u = "\"1e-3 * (x + 0.5 * y)\"", v = "\"1e-3 * (0.3 * x - y)\"";
  std::string constraints;
  for (const char* edge : {"[[0, 0], [8, 0]]", "[[0, 6], [8, 6]]", "[[0, 0], [0, 6]]", "[[8, 0], [8, 6]]"})
    constraints += std::string("    - {segment: ") + edge + ", u: " + u + ", v: " + v + "}\n";
  const std::string yaml = "domain: {dimension: 2, x: [0, 8], y: [0, 6], spacing: 0.2}\n"
                           "material: {E: 1, nu: 0.3333333333333333}\n"
                           "regions: {pd: [{x: [3, 5], y: [2, 4]}], fem_coarsening: 4}\n"
                           "peridynamics: {m: 3}\nsolver: {tolerance: 1.0e-13}\n"
                           "output: {csv: true}\njob:\n  type: static\n  constraints:\n" + constraints;
  const RunResult r = testkit::run_quiet(yaml);
  ASSERT_TRUE(r.solve && r.solve->converged);
  ASSERT_TRUE(r.coarsening.has_value());
  EXPECT_GT(r.coarsening->tied_nodes, 200);  // 222: blocks on both sides of the PD box
  if (mpi_rank(MPI_COMM_WORLD) != 0) return;
  const NodeTable& t = r.nodes_table;
  double worst = 0;
  for (size_t n = 0; n < t.x.size(); ++n) {
    const double x = t.x[n], y = t.y[n];
    worst = std::max({worst, std::fabs(t.u[2 * n] - 1e-3 * (x + 0.5 * y)), std::fabs(t.u[2 * n + 1] - 1e-3 * (0.3 * x - y))});
  }
  EXPECT_LT(worst, 1e-13);  // u is of order 1e-2
}

// The 3D static patch test: u = 1e-3 (x + 0.5 y - 0.2 z, ...) prescribed on the faces
// of a 20-cube with a PD cube in its middle; hexahedra of 2 x 2 x 2 cells between.
TEST(FemCoarsening, CoupledStaticLinearPatchIsExactThroughCoarseHexahedra) {
  const char* const* field = testkit::kPatchField3D;
  std::string constraints;
  for (const char* face : {"{x: [0, 0], y: [0, 20], z: [0, 20]}", "{x: [20, 20], y: [0, 20], z: [0, 20]}",
                           "{x: [0, 20], y: [0, 0], z: [0, 20]}", "{x: [0, 20], y: [20, 20], z: [0, 20]}",
                           "{x: [0, 20], y: [0, 20], z: [0, 0]}", "{x: [0, 20], y: [0, 20], z: [20, 20]}"})
    constraints += std::string("    - {box: ") + face + ", u: \"" + field[0] + "\", v: \"" + field[1] + "\", w: \"" +
                   field[2] + "\"}\n";
  const std::string yaml = "domain: {dimension: 3, x: [0, 20], y: [0, 20], z: [0, 20], spacing: 1}\n"
                           "material: {E: 1, nu: 0.25}\n"
                           "regions: {pd: [{x: [8, 12], y: [8, 12], z: [8, 12]}], fem_coarsening: 2}\n"
                           "peridynamics: {m: 2}\nsolver: {tolerance: 1.0e-13}\n"
                           "output: {csv: true, vtu: false, exodus: false}\njob:\n  type: static\n  constraints:\n" +
                           constraints;
  const RunResult r = testkit::run_quiet(yaml);
  ASSERT_TRUE(r.solve && r.solve->converged);
  ASSERT_TRUE(r.coarsening.has_value());
  EXPECT_GT(r.coarsening->tied_nodes, 1000);
  if (mpi_rank(MPI_COMM_WORLD) != 0) return;
  EXPECT_LT(testkit::patch_field_3d_error(r.nodes_table), 1e-13);  // u is of order 2e-2
}
