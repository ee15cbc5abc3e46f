// The matrix-free imposed-displacement path against the assembled one, and the
// out-of-balance forces: they add up to sum_f and sit in the coupling zone only.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

RunResult run(const std::string& path, std::vector<std::string> sets, bool matrix_free) {
  SceneOptions o;
  o.overrides = std::move(sets);
  o.overrides.push_back(std::string("job.matrix_free=") + (matrix_free ? "true" : "false"));
  return testkit::run_file_quiet(path, o);
}

void expect_same(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.nnz, -1);  // nothing stored
  EXPECT_GT(b.nnz, 0);
  EXPECT_EQ(a.bonds, b.bonds);
  for (size_t c = 0; c < a.equilibrium.sum_f.size(); ++c) {
    const double scale = a.equilibrium.sum_abs_f[c];
    EXPECT_NEAR(a.equilibrium.sum_f[c], b.equilibrium.sum_f[c], 1e-14 * scale);
    EXPECT_NEAR(a.equilibrium.sum_abs_f[c], b.equilibrium.sum_abs_f[c], 1e-14 * scale);
    EXPECT_NEAR(a.out_of_balance.pd[c], b.out_of_balance.pd[c], 1e-14 * scale);
    EXPECT_NEAR(a.out_of_balance.fem[c], b.out_of_balance.fem[c], 1e-14 * scale);
  }
  ASSERT_EQ(a.transitions.size(), b.transitions.size());
  for (size_t t = 0; t < a.transitions.size(); ++t) {
    EXPECT_NEAR(a.transitions[t].fem_force, b.transitions[t].fem_force, 1e-15);
    EXPECT_NEAR(a.transitions[t].pd_flux, b.transitions[t].pd_flux, 1e-15);
  }
  if (mpi_rank(MPI_COMM_WORLD) == 0) {
    for (size_t d = 0; d < a.nodes_table.f.size(); ++d)
      EXPECT_NEAR(a.nodes_table.f[d], b.nodes_table.f[d], 1e-14 * (1 + std::fabs(b.nodes_table.f[d])));
  }
}

}  // namespace

TEST(MatrixFree, MatchesTheAssembledOperator1D) {
  for (int gamma = 1; gamma <= 4; ++gamma) {
    const std::vector<std::string> sets = {"parameters.gamma=" + std::to_string(gamma)};
    expect_same(run("inputs/bar1d_table2.yaml", sets, true), run("inputs/bar1d_table2.yaml", sets, false));
  }
}

TEST(MatrixFree, MatchesTheAssembledOperator2D) {
  for (const char* field : {"linear", "quadratic"}) {
    const std::vector<std::string> sets = {std::string("parameters.field=") + field};
    expect_same(run("inputs/plate2d_patch.yaml", sets, true), run("inputs/plate2d_patch.yaml", sets, false));
  }
}

TEST(OutOfBalance, AddsUpToSumFAndSitsInTheCouplingZone) {
  // Table 2, gamma = 3: o = -K_c u is non-zero only within a horizon of the cut.
  const RunResult r = run("inputs/bar1d_table2.yaml", {"parameters.gamma=3"}, true);
  const double total = r.out_of_balance.fem[0] + r.out_of_balance.pd[0];
  EXPECT_NEAR(total, r.equilibrium.sum_f[0], 1e-15);
  EXPECT_NE(r.out_of_balance.fem[0], 0.0);
  EXPECT_NE(r.out_of_balance.pd[0], 0.0);
  if (mpi_rank(MPI_COMM_WORLD) != 0) return;
  const NodeTable& t = r.nodes_table;
  for (size_t n = 0; n < t.x.size(); ++n) {
    const double distance = std::fabs(t.x[n] - 0.49);
    if (distance > 0.06 + 0.01 + 1e-9) {
      EXPECT_EQ(t.out_of_balance[n], 0.0) << "node " << n;
    }
  }
}
