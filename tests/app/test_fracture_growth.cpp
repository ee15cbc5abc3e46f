// Crack growth's energy (docs/fracture.md, "Stable growth" and "Calibrating s0 for
// growth"): a crack growing stably along a strip, the energy it dissipates per unit
// area, and s0 calibrated for it (fracture.dissipation_ratio) - exactly the classical
// run scaled, and the centre-cracked plate's peak coming towards fracture mechanics.
// One and two ranks: the paths' rank invariance is test_fracture.cpp's (CrackPath).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/mpi_utils.hpp"
#include "fracture_support.hpp"
#include "test_support.hpp"

using namespace fempd;

// inputs/strip2d_stable_crack.yaml (dx = 0.1, delta = 0.3): an edge crack in a strip
// whose grips open less along its length grows stably and straight. Its energy: the
// potential energy falls in every breaking round, and the dissipated energy lies
// between G0 and 1.7 G0 per unit of new crack (docs/fracture.md). Bond-based
// (nu = 1/3) and state-based at nu = 0.2 (the scene's pd_model), each with where its
// growth starts and where its tip ends, as measured there.
struct StripCase {
  const char* name;
  const char* pd_model;
  double nu;
  double tip_lo, tip_hi;  // the tip at lambda = 1
  double ratio;           // fracture.dissipation_ratio (1: the classical s0)
};
class TaperedStrip : public ::testing::TestWithParam<StripCase> {};

TEST_P(TaperedStrip, GrowsItsCrackStablyAndStraight) {
  const StripCase& c = GetParam();
  SceneOptions o;
  o.overrides = {std::string("parameters.pd_model=") + c.pd_model};
  if (c.ratio != 1) o.overrides.push_back("fracture.dissipation_ratio=" + std::to_string(c.ratio));
  const RunResult r = testkit::run_file_quiet("inputs/strip2d_stable_crack.yaml", o);
  ASSERT_TRUE(r.fracture.has_value());
  const FractureResult& fr = *r.fracture;
  ASSERT_EQ(fr.history.size(), 100u) << fr.stop;
  EXPECT_FALSE(fr.failed);
  EXPECT_FALSE(fr.reached_fem);
  // Stable: no load step breaks more than 1 % of the bonds, and growth starts where
  // G = 2 g^2 / (H (1 - nu^2)) (the strip's steady-state release rate, H = 2.1,
  // g = 0.1 lambda 0.8 at the pre-crack's tip) is G0 to within 15 % (bond-based
  // 0.99 G0, state-based 0.92 G0 at their first breaking step).
  EXPECT_TRUE(fr.large_steps.empty());
  const size_t first = testkit::first_breaking_step(fr.history);
  ASSERT_LT(first, fr.history.size());
  // With s0 calibrated for growth, growth starts at G0 / R (the classical s0 at G0).
  const double g = 0.08 * fr.history[first].load_factor, G = 2 * g * g / (2.1 * (1 - c.nu * c.nu));
  EXPECT_GT(G * c.ratio / 1e-3, 0.85);
  EXPECT_LT(G * c.ratio / 1e-3, 1.15);
  // Breaking a bond at fixed grips can only lower the potential energy (PD rows and
  // FEM rows symmetric away from the transition, which the crack does not reach).
  for (const LoadStep& s : fr.history) {
    EXPECT_LT(s.energy_rise, 1e-9) << "step " << s.step;
    if (s.rounds > 0) {
      EXPECT_LT(s.energy_rise, 0.0) << "step " << s.step;
    }
  }
  // The crack: where the nodes next to y = 0 have lost every bond across it (the
  // damage of the pre-crack's face nodes); nothing damaged beyond a family's reach.
  const double dx = 0.1;
  double tip = 0, farthest = 0;
  if (mpi_rank(testkit::world()) == 0) {
    const NodeTable& t = r.nodes_table;
    double face = 0;
    for (size_t n = 0; n < t.x.size(); ++n)
      if (std::fabs(t.y[n]) < dx && t.x[n] < 1.5) face = std::max(face, t.damage[n]);
    for (size_t n = 0; n < t.x.size(); ++n) {
      if (std::fabs(t.y[n]) < dx && t.damage[n] >= 0.9 * face) tip = std::max(tip, t.x[n]);
      if (t.damage[n] > 0) farthest = std::max(farthest, std::fabs(t.y[n]));
    }
  }
  MPI_Bcast(&tip, 1, MPI_DOUBLE, 0, testkit::world());
  MPI_Bcast(&farthest, 1, MPI_DOUBLE, 0, testkit::world());
  EXPECT_GT(tip, c.tip_lo);
  EXPECT_LT(tip, c.tip_hi);  // x_tip = 10 (1 - sqrt(G0 H (1 - nu^2) / 2) / 0.1) at G = G0: 6.9, 6.8
  EXPECT_LE(farthest, 3.5 * dx + 1e-9) << "the crack stays on y = 0";
  const double G0 = 1e-3, new_area = (tip - 2.0) * 1.0;
  // summary.json's new_crack_area (the broken bonds over a straight cut's,
  // pd::cut_bond_measure), the pre-crack left out, against the tip's advance: a few
  // spacings of stray bonds more (1.10-1.11x at this spacing), never less.
  EXPECT_GT(fr.new_crack_area, new_area - dx);
  EXPECT_LT(fr.new_crack_area, 1.2 * new_area);
  if (c.ratio == 1) {
    EXPECT_GT(fr.dissipated, G0 * new_area);
    EXPECT_LT(fr.dissipated, 1.7 * G0 * new_area);
  } else {
    // The check: G0 per unit of new crack to 10 % (1.08 here, at the coarsest
    // spacing; 0.99 at dx = 0.05, docs/fracture.md).
    EXPECT_NEAR(fr.dissipated / (G0 * new_area), 1.0, 0.10);
  }
}
// R = 1.45: the bond-based strip's own figure at m = 3 (benchmarks/growth_dissipation.py,
// docs/fracture.md "Calibrating s0 for growth"); its tip reaches x = 7.0 at lambda = 1.
INSTANTIATE_TEST_SUITE_P(Fracture, TaperedStrip,
                         ::testing::Values(StripCase{"bond", "bond", 1.0 / 3.0, 5.5, 7.0, 1.0},
                                           StripCase{"lps", "lps", 0.2, 5.7, 6.9, 1.0},
                                           StripCase{"bond_calibrated", "bond", 1.0 / 3.0, 6.4, 7.6, 1.45}),
                         [](const auto& info) { return std::string(info.param.name); });

// fracture.dissipation_ratio R divides s0 by sqrt(R). Between breaks the plate is
// linear and a bond breaks when its stretch passes s0, so the calibrated run at load
// factors lambda / sqrt(R) makes the classical run's every decision: the same bonds
// break in the same rounds, with loads divided by sqrt(R) and energies by R.
TEST(Fracture, TheGrowthCalibrationIsTheClassicalRunScaled) {
  // 40 load factors to 0.75 (past complete failure, near 0.6), and the same over 1.2
  // with R = 1.44.
  const auto factors = [](double scale) {
    std::string list = "fracture.load_factors=[";
    char v[32];
    for (int k = 1; k <= 40; ++k) {
      std::snprintf(v, sizeof v, "%.17g", 0.75 * k / 40 / scale);
      list += (k > 1 ? ", " : "") + std::string(v);
    }
    return list + "]";
  };
  SceneOptions classical = testkit::coarse_centre_crack(), calibrated = testkit::coarse_centre_crack();
  classical.overrides.insert(classical.overrides.end(), {"fracture.load_steps=null", factors(1.0)});
  calibrated.overrides.insert(calibrated.overrides.end(),
                              {"fracture.load_steps=null", factors(1.2), "fracture.dissipation_ratio=1.44"});
  const RunResult a = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", classical);
  const RunResult b = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", calibrated);
  ASSERT_TRUE(a.fracture && b.fracture);
  const FractureResult &fa = *a.fracture, &fb = *b.fracture;
  ASSERT_EQ(fa.history.size(), fb.history.size());
  ASSERT_GT(fa.broken, 0);
  EXPECT_EQ(fa.broken, fb.broken);
  EXPECT_EQ(fa.peak_step, fb.peak_step);
  for (size_t k = 0; k < fa.history.size(); ++k) {
    const LoadStep &s = fa.history[k], &t = fb.history[k];
    EXPECT_EQ(s.rounds, t.rounds) << "step " << s.step;
    EXPECT_EQ(s.broken_total, t.broken_total) << "step " << s.step;
    EXPECT_NEAR(t.load_measure * 1.2, s.load_measure, 1e-8 * fa.peak_load) << "step " << s.step;
    EXPECT_NEAR(t.stored_energy * 1.44, s.stored_energy, 1e-8 * fa.history.back().external_work) << "step " << s.step;
  }
  EXPECT_NEAR(fb.dissipated * 1.44 / fa.dissipated, 1.0, 1e-7);
}

// s0 calibrated for growth on the strip (R = 1.45, docs/fracture.md "Calibrating s0
// for growth"), on a different test: the centre-cracked plate's peak lies below LEFM
// and comes towards it as dx halves (0.869 at dx = 0.2, 0.896 at 0.1; 0.965 and 0.995
// at 0.05 and 0.025), where the classical s0's moves away above it (1.047, 1.076,
// 1.169). 120 load steps: 0.8 % of the peak load each.
TEST(Fracture, CalibratedCentreCrackPeakComesTowardsFractureMechanics) {
  const std::vector<std::string> calibrated = {"fracture.load_steps=120", "fracture.dissipation_ratio=1.45"};
  SceneOptions coarse_grid = testkit::coarse_centre_crack(), scene_grid;  // dx = 0.2 and the scene's 0.1
  coarse_grid.overrides.insert(coarse_grid.overrides.end(), calibrated.begin(), calibrated.end());
  scene_grid.overrides = calibrated;
  const RunResult a = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", coarse_grid);
  const RunResult b = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", scene_grid);
  ASSERT_TRUE(a.fracture && b.fracture);
  EXPECT_TRUE(a.fracture->failed && b.fracture->failed);
  const double lefm = testkit::centre_crack_grip_force(), at_02 = a.fracture->peak_load / lefm, at_01 = b.fracture->peak_load / lefm;
  EXPECT_GT(at_02, 0.8);
  EXPECT_LT(at_01, 1.0);
  EXPECT_LT(1.0 - at_01, 0.9 * (1.0 - at_02)) << "the error falls as dx halves";
}
