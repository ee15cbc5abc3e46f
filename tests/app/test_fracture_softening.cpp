// Softening bonds (fracture.softening; kokkos_kernels/bond_softening.hpp, src/app/
// softening_step.hpp) on the L-shaped panel at dx = 10 mm with the concrete's tensile
// strength, 2.7 MPa, beside the brittle run of the same scene (docs/fracture.md, "A
// softening bond law"). Checked against what follows from the law, not from a run:
// - before any bond passes s_peak both runs are the same linear model, so the first
//   step that dissipates lies where the brittle run's first break does, scaled by
//   s_peak / s0 (the peak stretch is linear in the load);
// - damage never heals, so the dissipated energy never falls (to round-off);
// - every fully broken bond dissipated its work of separation, the brittle bond's, and
//   the crack area counts those bonds as a straight cut would (pd::cut_bond_measure),
//   so the dissipated energy is at least G0 times the new crack area;
// and the run's own figures, measured (9.60 kN at 0.18 mm; brittle 14.39 kN); then
// Petersson's bilinear branch against the linear one.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/mpi_utils.hpp"
#include "fracture_support.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

SceneOptions coarse(std::vector<std::string> more = {}) {
  SceneOptions o;
  o.overrides = {"domain.spacing=10", "output.csv=false", "output.vtu=false", "output.exodus=false"};
  o.overrides.insert(o.overrides.end(), more.begin(), more.end());
  return o;
}

double dissipated(const LoadStep& s) { return s.external_work - s.stored_energy; }

}  // namespace

TEST(FractureSoftening, LPanelSoftensFromThePeakStretchAndDissipatesAtLeastG0PerUnitCrack) {
  const RunResult brittle = testkit::run_file_quiet("inputs/lpanel2d_winkler.yaml", coarse());
  const RunResult soft =
      testkit::run_file_quiet("inputs/lpanel2d_winkler.yaml", coarse({"parameters.bonds=softening"}));
  ASSERT_TRUE(brittle.fracture && soft.fracture);
  const FractureResult &b = *brittle.fracture, &s = *soft.fracture;
  ASSERT_TRUE(s.failed) << s.stop;  // complete failure, every step converged on the way
  EXPECT_NE(s.stop.find("complete failure"), std::string::npos) << s.stop;
  EXPECT_GT(s.newton_iterations, 0);

  // The elastic start: the same load at the same load factor.
  EXPECT_NEAR(s.history.front().load_measure / b.history.front().load_measure, 1.0, 1e-9);
  // Onset: the first step that dissipates against the brittle run's first break,
  // scaled by s_peak / s0 = (2.7 / 25850) / s0.
  const double s0 = 0.000400302, s_peak = 2.7 / 25850.0;  // s0 from G0: the console's figure
  const size_t kb = testkit::first_breaking_step(b.history);
  ASSERT_GT(kb, 0u);
  ASSERT_LT(kb, b.history.size());
  const double onset_lo = b.history[kb - 1].load_factor * s_peak / s0, onset_hi = b.history[kb].load_factor * s_peak / s0;
  size_t ks = 0;
  while (ks < s.history.size() && !(dissipated(s.history[ks]) > 1e-9 * s.history[ks].stored_energy)) ++ks;
  ASSERT_GT(ks, 0u);
  ASSERT_LT(ks, s.history.size());
  EXPECT_GE(s.history[ks].load_factor, onset_lo);       // it dissipates once a bond is past s_peak
  EXPECT_LT(s.history[ks - 1].load_factor, onset_hi);   // and not before the brittle bracket says it can

  // Irreversible: the dissipated energy never falls (measured: by 3.6e-12 of the
  // stored energy at worst, round-off).
  for (size_t k = 1; k < s.history.size(); ++k)
    EXPECT_GE(dissipated(s.history[k]) - dissipated(s.history[k - 1]), -1e-9 * s.history[k].stored_energy)
        << "step " << s.history[k].step;

  // The lower bound, and how far above it the softened bonds around the crack put it
  // (measured 1.12).
  const double G0 = 0.089;
  ASSERT_GT(s.new_crack_area, 0.0);
  const double ratio = s.dissipated / (G0 * s.new_crack_area);
  EXPECT_GE(ratio, 1.0);
  EXPECT_LT(ratio, 1.3);

  // The peak: two thirds of the brittle one (the strength scale f_t / E is below the
  // brittle bonds' s0 at this horizon), as measured, and before the brittle peak.
  EXPECT_NEAR(s.peak_load, 9599.7, 0.01 * 9599.7);
  EXPECT_LT(s.peak_load, 0.75 * b.peak_load);
  EXPECT_LT(s.history[size_t(s.peak_step - 1)].load_factor, b.history[size_t(b.peak_step - 1)].load_factor);

  // The crack: from the corner across the arm, as the brittle one (test_lpanel.cpp).
  if (mpi_rank(MPI_COMM_WORLD) != 0) return;
  const NodeTable& t = soft.nodes_table;
  std::map<double, double> highest;  // x -> highest y damaged past 0.35
  for (size_t n = 0; n < t.x.size(); ++n) {
    if (t.damage[n] <= 0.35) continue;
    EXPECT_GE(t.y[n], 240) << t.x[n] << ", " << t.y[n];
    EXPECT_LE(t.x[n], 280) << t.x[n] << ", " << t.y[n];
    highest[t.x[n]] = std::max(highest.count(t.x[n]) ? highest[t.x[n]] : 0.0, t.y[n]);
  }
  ASSERT_FALSE(highest.empty());
  EXPECT_LE(highest.begin()->first, 90.0);  // measured 70: the last 70 mm hold softened, not broken, bonds
  for (double x = highest.begin()->first; x <= 250; x += 10) EXPECT_TRUE(highest.count(x)) << "gap at x = " << x;
}

// Petersson's bilinear branch (bonds = bilinear: the kink at 2/9 of the branch with a
// third of the peak force) against the linear one, both from the same peak stretch:
// - they are the same model until a bond passes s_peak, so the histories agree up to
//   the step before the first that dissipates, and that step is the same;
// - every broken bond dissipated the brittle bond's work, so D >= G0 x new crack area;
// - the bilinear branch falls faster at first: the peak is lower;
// and the measured figures: the peak, and a tail that carries more load (the branch
// reaches 1.8 times as far).
TEST(FractureSoftening, LPanelBilinearBranchLowersThePeakAndLengthensTheTail) {
  const RunResult lin =
      testkit::run_file_quiet("inputs/lpanel2d_winkler.yaml", coarse({"parameters.bonds=softening"}));
  const RunResult bil =
      testkit::run_file_quiet("inputs/lpanel2d_winkler.yaml", coarse({"parameters.bonds=bilinear"}));
  ASSERT_TRUE(lin.fracture && bil.fracture);
  const FractureResult &a = *lin.fracture, &b = *bil.fracture;
  size_t ka = 0, kb = 0;
  while (ka < a.history.size() && !(dissipated(a.history[ka]) > 1e-9 * a.history[ka].stored_energy)) ++ka;
  while (kb < b.history.size() && !(dissipated(b.history[kb]) > 1e-9 * b.history[kb].stored_energy)) ++kb;
  ASSERT_GT(ka, 0u);
  ASSERT_LT(kb, b.history.size());
  EXPECT_EQ(kb, ka);
  for (size_t k = 0; k < ka; ++k)
    EXPECT_NEAR(b.history[k].load_measure, a.history[k].load_measure, 1e-9 * std::fabs(a.history[k].load_measure))
        << "step " << k + 1;
  for (size_t k = 1; k < b.history.size(); ++k)
    EXPECT_GE(dissipated(b.history[k]) - dissipated(b.history[k - 1]), -1e-9 * b.history[k].stored_energy)
        << "step " << b.history[k].step;
  ASSERT_GT(b.new_crack_area, 0.0);
  EXPECT_GE(b.dissipated / (0.089 * b.new_crack_area), 1.0);
  EXPECT_LT(b.peak_load, a.peak_load);
  // Measured: 8.49 kN against 9.60 (the experiment's 7.22), and at 0.55 mm (load
  // factor 0.6875) 0.91 kN against 0.73 (the experiment's 2.2).
  EXPECT_NEAR(b.peak_load, 8492.8, 0.01 * 8492.8);
  auto load_at = [](const FractureResult& r, double factor) {
    for (const LoadStep& s : r.history)
      if (std::fabs(s.load_factor - factor) < 1e-12) return s.load_measure;
    return std::nan("");
  };
  EXPECT_GT(load_at(b, 0.6875), 1.15 * load_at(a, 0.6875));
}

// A PD region that grows (model = grow: PD at first only in a 60 x 60 mm box at the
// corner) with softening bonds, kept off the support and the load point
// (fracture.grow_pd.exclude), against the box of the coupled run. Each growth carries
// the bonds' largest stretches into the new families (pd::carry_bond_history), so
// - damage never heals: the dissipated energy never falls from one step to the next
//   on the same model (a step where the region grew measures its stored energy with
//   another operator: PD rows where there were elements);
// - every broken bond dissipated its work: D >= G0 x new crack area;
// - the crack and its peak are the box's (measured: 9.63 kN against 9.60, 0.29 %;
//   1 100 bonds broken against 1 096), from fewer PD nodes at the peak.
TEST(FractureSoftening, LPanelGrowingRegionWithSofteningBondsFindsTheBoxesPeak) {
  const RunResult box =
      testkit::run_file_quiet("inputs/lpanel2d_winkler.yaml", coarse({"parameters.bonds=softening"}));
  const RunResult grow = testkit::run_file_quiet(
      "inputs/lpanel2d_winkler.yaml",
      coarse({"parameters.bonds=softening", "parameters.model=grow",
              "fracture.grow_pd={strain: 0.5, margin: 2, exclude: [{x: [0, 250], y: [0, 60]}, "
              "{x: [380, 500], y: [250, 500]}]}"}));
  ASSERT_TRUE(box.fracture && grow.fracture);
  const FractureResult &a = *box.fracture, &b = *grow.fracture;
  EXPECT_GT(b.growths, 1);
  EXPECT_GT(b.pd_added, 0);
  int same_model = 0;
  for (size_t k = 1; k < b.history.size(); ++k) {
    if (b.history[k].pd_nodes != b.history[k - 1].pd_nodes) continue;
    ++same_model;
    EXPECT_GE(dissipated(b.history[k]) - dissipated(b.history[k - 1]), -1e-9 * b.history[k].stored_energy)
        << "step " << b.history[k].step;
  }
  EXPECT_GT(same_model, 60);
  ASSERT_GT(b.new_crack_area, 0.0);
  EXPECT_GE(b.dissipated / (0.089 * b.new_crack_area), 1.0);
  EXPECT_NEAR(b.peak_load / a.peak_load, 1.0, 0.01);
  EXPECT_NEAR(double(grow.broken_bonds) / double(box.broken_bonds), 1.0, 0.02);
  // The region at the peak was smaller than the box: it grew with the crack.
  EXPECT_LT(b.history[size_t(b.peak_step - 1)].pd_nodes, box.pd_nodes);
}

// The stable strip (inputs/strip2d_stable_crack.yaml, dx = 0.1) with steep softening
// (ratio 3) and coarse load steps that Newton cannot end (a softened lattice's crack
// advances in bursts): bisected once at most (max_bisection 1), the stalled steps end
// by rounds at a fixed load. Each step still ends in equilibrium (the strip's y
// reactions cancel by symmetry, so their sum is the free dofs' residual: measured
// 4.7e-8 of the force scale at worst), damage never heals, every broken bond
// dissipated its work of separation, and the crack stays on y = 0.
TEST(FractureSoftening, StalledStepsEndByRoundsAtAFixedLoadInEquilibrium) {
  SceneOptions o;
  o.overrides = {"fracture.load_steps=~", "fracture.load_factors=[0.3, 0.36, 0.4, 0.44, 0.48]",
                 "fracture.softening={ratio: 3, max_bisection: 1}", "output.vtu=false", "output.exodus=false"};
  const RunResult r = testkit::run_file_quiet("inputs/strip2d_stable_crack.yaml", o);
  ASSERT_TRUE(r.fracture.has_value());
  const FractureResult& fr = *r.fracture;
  EXPECT_NE(fr.stop.find("all 5 load factors applied"), std::string::npos) << fr.stop;
  EXPECT_GE(fr.relaxed_steps, 1);
  EXPECT_GT(fr.relaxation_rounds, 0);
  EXPECT_GT(fr.broken, 0);
  for (size_t k = 0; k < fr.history.size(); ++k) {
    const LoadStep& s = fr.history[k];
    EXPECT_LT(std::fabs(s.imbalance[1]), 1e-5) << "step " << s.step;
    if (k > 0) EXPECT_GE(dissipated(s) - dissipated(fr.history[k - 1]), -1e-9 * s.stored_energy) << "step " << s.step;
  }
  EXPECT_GE(fr.dissipated / (1e-3 * fr.new_crack_area), 1.0);
  if (mpi_rank(MPI_COMM_WORLD) != 0) return;
  const NodeTable& t = r.nodes_table;
  for (size_t n = 0; n < t.x.size(); ++n)
    if (t.damage[n] > 0) EXPECT_LE(std::fabs(t.y[n]), 0.35 + 1e-9) << t.x[n] << ", " << t.y[n];
}
