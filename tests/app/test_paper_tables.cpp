// The seed paper's 1D tables, run through the whole pipeline from the shipped
// scenes, at 1, 2 and 3 ranks. Expected values are the paper's printed digits.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace fempd;
using testkit::same_printed_digits;

namespace {

RunResult table2(int gamma) {
  SceneOptions o;
  o.overrides = {"parameters.gamma=" + std::to_string(gamma)};
  return testkit::run_file_quiet("inputs/bar1d_table2.yaml", o);
}

RunResult with_variant(const std::string& path, const std::string& param, const std::string& value) {
  SceneOptions o;
  o.overrides = {"parameters." + param + "=" + value};
  return testkit::run_file_quiet(path, o);
}

}  // namespace

TEST(PaperTable2, LinearAndQuadraticFieldsAreBalanced) {
  for (int gamma : {1, 2}) {
    const RunResult r = table2(gamma);
    EXPECT_LT(std::fabs(r.equilibrium.sum_f[0]), 1e-14) << "gamma " << gamma;
    EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-12) << "gamma " << gamma;
    ASSERT_EQ(r.transitions.size(), 1u);
    EXPECT_NEAR(r.transitions[0].x, 0.49, 1e-12);
    const double force = gamma == 1 ? 0.010000 : 0.009800;
    EXPECT_TRUE(same_printed_digits(r.transitions[0].fem_force, force, 5)) << r.transitions[0].fem_force;
    EXPECT_TRUE(same_printed_digits(r.transitions[0].pd_flux, force, 5)) << r.transitions[0].pd_flux;
  }
}

TEST(PaperTable2, CubicField) {
  const RunResult r = table2(3);
  EXPECT_TRUE(same_printed_digits(r.equilibrium.sum_f[0], 8.00e-6, 3)) << r.equilibrium.sum_f[0];
  EXPECT_TRUE(same_printed_digits(r.equilibrium.e_r[0], 2.95e-4, 3)) << r.equilibrium.e_r[0];
  EXPECT_TRUE(same_printed_digits(r.transitions[0].fem_force, 0.007204, 4));
  EXPECT_TRUE(same_printed_digits(r.transitions[0].pd_flux, 0.007212, 4));
}

TEST(PaperTable2, QuarticField) {
  const RunResult r = table2(4);
  EXPECT_TRUE(same_printed_digits(r.equilibrium.sum_f[0], 1.57e-5, 3)) << r.equilibrium.sum_f[0];
  EXPECT_TRUE(same_printed_digits(r.equilibrium.e_r[0], 4.57e-4, 3)) << r.equilibrium.e_r[0];
  EXPECT_TRUE(same_printed_digits(r.transitions[0].fem_force, 0.0047079, 5));
  EXPECT_TRUE(same_printed_digits(r.transitions[0].pd_flux, 0.0047236, 5));
}

TEST(PaperTable2, ModelCounts) {
  const RunResult r = table2(3);
  EXPECT_EQ(r.nodes, 51);
  EXPECT_EQ(r.fem_nodes, 25);  // x < 0.5
  EXPECT_EQ(r.pd_nodes, 26);
  EXPECT_EQ(r.elements, 25);   // every cell touches a FEM node up to the element 24-25
  // PD nodes 25..50, m = 3: 6 neighbours in the bulk, fewer near the free end.
  EXPECT_EQ(r.bonds, 26 * 6 - (1 + 2 + 3));
}

TEST(PaperTable3, OnlyTheCouplingZoneIsOutOfBalance) {
  for (const char* name : {"a", "b"}) {
    const RunResult r = with_variant("inputs/bar1d_table3.yaml", "case", name);
    EXPECT_LT(std::fabs(r.equilibrium.e_r[0]), 1e-12) << "case " << name;
    EXPECT_GT(r.equilibrium.sum_abs_f[0], 1e-3) << "the field must load the nodes";
  }
  const RunResult c = with_variant("inputs/bar1d_table3.yaml", "case", "c");
  EXPECT_GT(c.equilibrium.e_r[0], 1e-5);
  EXPECT_GT(c.equilibrium.sum_f[0], 1e-8);
}

TEST(PaperTable4, OutOfBalanceFallsAsDeltaSquared) {
  std::vector<double> e;
  for (const char* delta : {"0.06", "0.03", "0.015", "0.0075"})
    e.push_back(with_variant("inputs/bar1d_table4.yaml", "horizon", delta).equilibrium.e_r[0]);
  for (size_t k = 1; k < e.size(); ++k)
    EXPECT_NEAR(e[k - 1] / e[k], 4.0, 0.08) << "halving " << k;
}
