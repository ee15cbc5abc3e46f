// The same scene on all ranks and on each rank alone (MPI_COMM_SELF) must give the
// same summary: 1e-12 relative, 1e-15 absolute for sums of round-off size.
// Imposed-displacement runs are bitwise reproducible by construction (f = K u
// summed in global order, double-double sums). A static solve converges to its
// tolerance along a rank-dependent path, so there sums are compared at 1e-12 of
// the size of their terms (sum |f|, |sum F_ext|).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace fempd;

namespace {

void expect_close(double a, double b, const std::string& what) {
  const double tol = std::max(1e-15, 1e-12 * std::max(std::fabs(a), std::fabs(b)));
  EXPECT_NEAR(a, b, tol) << what;
}

void expect_close_to_scale(double a, double b, double scale, const std::string& what) {
  EXPECT_NEAR(a, b, 1e-12 * scale) << what << " (scale " << scale << ")";
}

void compare(const RunResult& all, const RunResult& one) {
  EXPECT_EQ(all.nodes, one.nodes);
  EXPECT_EQ(all.fem_nodes, one.fem_nodes);
  EXPECT_EQ(all.pd_nodes, one.pd_nodes);
  EXPECT_EQ(all.elements, one.elements);
  EXPECT_EQ(all.bonds, one.bonds);
  EXPECT_EQ(all.nnz, one.nnz);
  const EquilibriumReport &a = all.equilibrium, &b = one.equilibrium;
  for (size_t c = 0; c < a.sum_f.size(); ++c) {
    if (a.is_static) {
      const double load = std::fabs(a.sum_external[c]);
      expect_close_to_scale(a.sum_f[c], b.sum_f[c], a.sum_abs_f[c], "sum_f");
      expect_close_to_scale(a.sum_abs_f[c], b.sum_abs_f[c], a.sum_abs_f[c], "sum_abs_f");
      expect_close(a.sum_external[c], b.sum_external[c], "sum_external");
      expect_close_to_scale(a.sum_reactions[c], b.sum_reactions[c], load, "sum_reactions");
      expect_close_to_scale(a.e_r[c], b.e_r[c], a.sum_abs_f[c] / load, "e_r");
      continue;
    }
    expect_close(a.sum_f[c], b.sum_f[c], "sum_f");
    expect_close(a.sum_abs_f[c], b.sum_abs_f[c], "sum_abs_f");
    expect_close(a.e_r[c], b.e_r[c], "e_r");
  }
  ASSERT_EQ(all.transitions.size(), one.transitions.size());
  const double scale = a.is_static ? std::fabs(a.sum_external[0]) : 0.0;
  for (size_t t = 0; t < all.transitions.size(); ++t) {
    if (a.is_static) {
      expect_close_to_scale(all.transitions[t].fem_force, one.transitions[t].fem_force, scale, "fem_force");
      expect_close_to_scale(all.transitions[t].pd_flux, one.transitions[t].pd_flux, scale, "pd_flux");
      continue;
    }
    expect_close(all.transitions[t].fem_force, one.transitions[t].fem_force, "fem_force");
    expect_close(all.transitions[t].pd_flux, one.transitions[t].pd_flux, "pd_flux");
  }
}

void check(const std::string& path, const SceneOptions& o) {
  const Scene scene = load_scene(path, o);
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult all = run_scene(scene, MPI_COMM_WORLD, quiet);
  const RunResult one = run_scene(scene, MPI_COMM_SELF, quiet);
  compare(all, one);
}

}  // namespace

TEST(RankInvariance, Table2AllGammas) {
  for (int gamma = 1; gamma <= 4; ++gamma) {
    SceneOptions o;
    o.overrides = {"parameters.gamma=" + std::to_string(gamma)};
    check("inputs/bar1d_table2.yaml", o);
  }
}

TEST(RankInvariance, StaticBar) { check("inputs/bar1d_static.yaml", {}); }

TEST(RankInvariance, Table4Finest) {
  SceneOptions o;
  o.overrides = {"parameters.horizon=0.0075"};
  check("inputs/bar1d_table4.yaml", o);
}
