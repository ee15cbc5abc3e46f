// Coarse finite elements end to end (regions.fem_coarsening, src/model/fem_coarsening.hpp):
// - a plate whose blocks are all coarse is the plate meshed at k dx: the same
//   displacements and nodal forces at the coarse mesh's nodes (k = 2 and 4);
// - a coupled plate with coarse elements around its PD box passes the static linear
//   patch test at every node, tied ones included;
// - equilibrium holds to the solver's accuracy with the tied model's forces.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// A 4 x 2 plate held at three block corners and loaded at two: every block can be
// coarse at k = 2 and 4, so the tied plate is the plate meshed at k dx.
std::string corner_loaded_plate(double dx, int k) {
  return "domain: {dimension: 2, x: [0, 4], y: [0, 2], spacing: " + std::to_string(dx) + "}\n" +
         "material: {E: 1, nu: 0.3}\n" + "regions: {fem_coarsening: " + std::to_string(k) + "}\n" +
         "solver: {preconditioner: MueLu, tolerance: 1.0e-12}\n"
         "output: {csv: true}\n"
         "job:\n  type: static\n  constraints:\n"
         "    - {point: [0, 0], u: 0, v: 0}\n    - {point: [0, 2], u: 0}\n    - {point: [4, 0], v: 0}\n"
         "  loads:\n    - {point: [4, 2], fx: 1, fy: 0.5}\n    - {point: [2, 1.2], fy: -1}\n";
}

std::map<std::pair<long long, long long>, size_t> by_position(const NodeTable& t, double unit) {
  std::map<std::pair<long long, long long>, size_t> m;
  for (size_t n = 0; n < t.x.size(); ++n) m[{std::llround(t.x[n] / unit), std::llround(t.y[n] / unit)}] = n;
  return m;
}

}  // namespace

TEST(FemCoarsening, AllCoarseBlocksAreTheCoarseMesh) {
  for (int k : {2, 4}) {
    const double dx = 0.1;
    const RunResult tied = testkit::run_quiet(corner_loaded_plate(dx, k));
    const RunResult coarse = testkit::run_quiet(corner_loaded_plate(k * dx, 1));
    ASSERT_TRUE(tied.coarsening.has_value());
    EXPECT_EQ(tied.coarsening->coarse_elements, (40 / k) * (20 / k));
    EXPECT_EQ(tied.coarsening->solved_dofs, coarse.dofs);
    EXPECT_FALSE(coarse.coarsening.has_value());
    for (const RunResult* r : {&tied, &coarse}) {
      ASSERT_TRUE(r->solve && r->solve->converged);
      for (int c = 0; c < 2; ++c) EXPECT_LT(std::fabs(r->equilibrium.imbalance[size_t(c)]), 1e-10);
    }
    if (mpi_rank(MPI_COMM_WORLD) != 0) continue;
    const NodeTable &a = tied.nodes_table, &b = coarse.nodes_table;
    const auto at = by_position(a, 0.01 * dx);
    double du = 0, u_max = 0, df = 0, f_max = 0, f_tied = 0;
    for (size_t n = 0; n < b.x.size(); ++n) {
      const size_t m = at.at({std::llround(b.x[n] / (0.01 * dx)), std::llround(b.y[n] / (0.01 * dx))});
      for (int c = 0; c < 2; ++c) {
        du = std::max(du, std::fabs(a.u[2 * m + c] - b.u[2 * n + c]));
        u_max = std::max(u_max, std::fabs(b.u[2 * n + c]));
        df = std::max(df, std::fabs(a.f[2 * m + c] - b.f[2 * n + c]));
        f_max = std::max(f_max, std::fabs(b.f[2 * n + c]));
      }
    }
    // The tied nodes carry no force of the tied model: it sits on the masters.
    for (size_t m = 0; m < a.x.size(); ++m)
      if (std::llround(a.x[m] / dx) % k != 0 || std::llround(a.y[m] / dx) % k != 0)
        f_tied = std::max({f_tied, std::fabs(a.f[2 * m]), std::fabs(a.f[2 * m + 1])});
    EXPECT_LT(du, 1e-9 * u_max) << "k " << k;
    EXPECT_LT(df, 1e-9 * f_max) << "k " << k;
    EXPECT_EQ(f_tied, 0.0) << "k " << k;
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
