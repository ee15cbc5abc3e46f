// Crack growth (src/app/load_stepping.hpp) on inputs/plate2d_fracture.yaml at a
// coarse spacing: the peak load against fracture mechanics, Clapeyron's theorem
// before the first bond breaks, no negative dissipation, complete failure with the
// crack running straight through the width; and the critical stretch's energy.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "kokkos_kernels/bond_failure.hpp"
#include "kokkos_kernels/lps_law.hpp"
#include "core/mpi_utils.hpp"
#include "fracture_support.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

double face_damage(double m) {
  // A node half a spacing from a straight crack loses the half of its family
  // outside its own row (as tests/app/test_cracks.cpp derives).
  const auto st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                      pd::make_stencil(2, m, pd::PartialVolumeRule::HHB, true));
  double all = 0, row = 0;
  for (size_t s = 0; s < st.extent(0); ++s) all += st(s).beta, row += st(s).dj == 0 ? st(s).beta : 0.0;
  return 0.5 * (all - row) / all;
}

}  // namespace

// PD everywhere: every bond acts on both its ends, so the reactions balance the
// applied displacements at every step, broken bonds or not - to the solver's
// accuracy (relative residual 1e-10; the imbalance sums the residuals of ~5e3 dofs).
// The imbalance is relative to the step's own force scale, which at complete failure
// is a fraction of a percent of the peak's while the solver's residual is not: the
// net force is held against the peak load's scale.
TEST(Fracture, PdOnlyPlateStaysInOverallEquilibriumAtEveryStep) {
  SceneOptions o = testkit::coarse_centre_crack();
  o.overrides[2] = "regions.pd=all";
  const RunResult r = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", o);
  ASSERT_TRUE(r.fracture.has_value());
  const FractureResult& fr = *r.fracture;
  ASSERT_GT(fr.broken, 0);
  for (const LoadStep& s : fr.history) {
    const double of_peak = std::fabs(s.load_measure) / fr.peak_load;
    EXPECT_LT(std::fabs(s.imbalance[0]) * of_peak, 1e-8) << "step " << s.step;
    EXPECT_LT(std::fabs(s.imbalance[1]) * of_peak, 1e-8) << "step " << s.step;
    if (s.step <= fr.peak_step) {
      EXPECT_LT(std::fabs(s.imbalance[1]), 1e-8) << "step " << s.step;
    }
  }
}

// Fracture mechanics (Feddersen) for the centre-cracked plate (fracture_support.hpp).
double lefm_peak() { return testkit::centre_crack_grip_force(); }

// The state-based model at nu = 0.2 (the scene's pd_model = lps): breaking bonds
// drops them from both ends' dilatations (tests/kokkos_kernels/test_lps_rows.cpp);
// here the whole path, against fracture mechanics: the peak grip force 6 % above
// sigma_c W at this spacing (3 % for the bond-based model), and complete failure
// with the crack through the width.
TEST(Fracture, StateBasedCentreCrackPeaksAtFractureMechanicsAndRunsThrough) {
  SceneOptions o = testkit::coarse_centre_crack();
  o.overrides.push_back("parameters.pd_model=lps");
  const RunResult r = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", o);
  ASSERT_TRUE(r.fracture.has_value());
  const FractureResult& fr = *r.fracture;
  EXPECT_GT(fr.peak_load / lefm_peak(), 0.95);
  EXPECT_LT(fr.peak_load / lefm_peak(), 1.10);
  EXPECT_TRUE(fr.failed) << fr.stop;
  EXPECT_NE(fr.stop.find("complete failure"), std::string::npos) << fr.stop;
  EXPECT_GT(r.broken_bonds, 2000);
  for (const LoadStep& s : fr.history) EXPECT_LT(s.energy_rise, 1e-9) << "step " << s.step;
}

TEST(Fracture, CentreCrackGrowsThroughThePlate) {
  const RunResult r = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", testkit::coarse_centre_crack());
  ASSERT_TRUE(r.fracture.has_value());
  const FractureResult& fr = *r.fracture;
  ASSERT_GE(fr.history.size(), 10u);
  // At this spacing (delta = 0.6 = 0.3 a) the PD peak is 3 % above fracture
  // mechanics (docs/fracture.md): bounds around the coarse figure, not the target
  // of the refined study.
  const double lefm = lefm_peak();
  EXPECT_GT(fr.peak_load / lefm, 0.95);
  EXPECT_LT(fr.peak_load / lefm, 1.15);
  // Before the first bond breaks the plate is linear elastic: the external work
  // (trapezoid rule, exact on a straight load path) equals the stored energy.
  const size_t first_break = testkit::first_breaking_step(fr.history);
  ASSERT_GT(first_break, 5u);
  ASSERT_LT(first_break, fr.history.size());
  for (size_t k = 0; k < first_break; ++k) {
    const LoadStep& s = fr.history[k];
    EXPECT_NEAR(s.external_work / s.stored_energy, 1.0, 1e-9) << "step " << s.step;
    // The elastic load grows in proportion to the load factor.
    // (to the solver's accuracy: each solve stops at a relative residual of 1e-10)
    EXPECT_NEAR((s.load_measure / fr.history[0].load_measure) / (s.load_factor / fr.history[0].load_factor), 1.0,
                1e-8);
  }
  // Overall equilibrium through the history: while the plate is elastic the
  // imbalance is the coupling's own. The plate and its pre-crack are symmetric about
  // y = 0 and the weights moment-matched (docs/balance.md), so along the load it is
  // the solver's accuracy (each solve stops at a relative residual of 1e-10) at every
  // step. (It read 2e-6 while round-off decided which bonds through the crack's end
  // points were cut, on one side of the crack and not on the other: bond_state.hpp.)
  double elastic = 0;
  for (size_t k = 0; k < first_break; ++k) elastic = std::max(elastic, std::fabs(fr.history[k].imbalance[1]));
  EXPECT_LT(elastic, 1e-8);
  // Once bonds with a FEM end are stretched past s0 the crack has reached the
  // transition, where a PD row's bond to a FEM node has no partner in the FEM row.
  // The overall sums do not show it here: the crack stays symmetric about y = 0 and
  // x = 0, so the transitions' imbalances cancel in them. The warning below does.
  // The steps that broke more than 1 % of the bonds (fracture.step_warning_fraction)
  // are named, and only those; the run through the width has at least one.
  std::vector<int> large;
  for (const LoadStep& s : fr.history)
    if (double(s.broken_step) > 0.01 * double(r.bonds)) large.push_back(s.step);
  EXPECT_EQ(fr.large_steps, large);
  EXPECT_FALSE(large.empty());
  // Breaking dissipates: external work never falls below the stored energy.
  for (const LoadStep& s : fr.history) EXPECT_GE(s.external_work, s.stored_energy * (1 - 1e-9)) << s.step;
  // Complete failure: the load fell below 5 % of its peak, and the run said so.
  EXPECT_TRUE(fr.failed);
  EXPECT_LT(std::fabs(fr.history.back().load_measure), 0.05 * fr.peak_load);
  EXPECT_NE(fr.stop.find("complete failure"), std::string::npos) << fr.stop;
  EXPECT_GT(fr.dissipated, 0.0);
  // At this coarse horizon the path wanders after the peak and bonds with a FEM end
  // reach s0 there (the warning a user sees); never before the peak.
  if (fr.reached_fem) {
    EXPECT_GT(fr.reached_fem_step, fr.peak_step);
  }
  // The crack ran through the whole width within a spacing of y = 0: at every column
  // one of the rows at y = +-dx/2, +-3 dx/2 has lost all its bonds across the crack
  // (phi of a face node); no damage beyond a family's reach (m + 1/2) dx of that band.
  const double phi = face_damage(3.0), dx = 0.2;
  std::map<long long, double> best;  // column -> largest damage near the crack line
  double farthest = 0;
  if (mpi_rank(testkit::world()) == 0) {
    const NodeTable& t = r.nodes_table;
    for (size_t n = 0; n < t.x.size(); ++n) {
      const long long col = std::llround(t.x[n] / dx);
      if (std::fabs(t.y[n]) < 1.5 * dx + 1e-9) best[col] = std::max(best[col], t.damage[n]);
      if (t.damage[n] > 0) farthest = std::max(farthest, std::fabs(t.y[n]));
    }
  }
  double lowest = 1;
  for (const auto& kv : best) lowest = std::min(lowest, kv.second);
  MPI_Bcast(&lowest, 1, MPI_DOUBLE, 0, testkit::world());
  MPI_Bcast(&farthest, 1, MPI_DOUBLE, 0, testkit::world());
  EXPECT_GE(lowest, phi - 1e-12);
  EXPECT_LE(farthest, 1.5 * dx + 3.5 * dx + 1e-9) << "damage stays within a family's reach of the crack";
  // The run's equilibrium at the end holds as the solver left it (no external force).
  EXPECT_TRUE(r.solve && r.solve->converged);
}

// A PD region that grows (fracture.grow_pd, src/model/region_growth.hpp): starting
// with PD only around the pre-crack (a horizon past its tips), the run follows the
// band's: the same bonds break through the peak, the peak within 0.1 %, and the
// plate fails. The region grows before the crack reaches the elements it replaces
// (no bond with a FEM end ever reaches s0), and it only grows. On any
// number of ranks the growth and the path are the same (CrackPath below, "grow").
SceneOptions growing() {
  SceneOptions o = testkit::coarse_centre_crack();
  o.overrides[2] = "regions.pd=[{x: [-2.8, 2.8], y: [-0.8, 0.8]}]";
  o.overrides.push_back("fracture.grow_pd={strain: 0.5, margin: 2}");
  return o;
}

TEST(Fracture, AGrowingPdRegionFollowsTheCrackAsTheBandDoes) {
  const RunResult band = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", testkit::coarse_centre_crack());
  const RunResult grow = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", growing());
  ASSERT_TRUE(band.fracture && grow.fracture);
  const FractureResult &a = *band.fracture, &b = *grow.fracture;
  EXPECT_EQ(a.growths, 0);
  EXPECT_GT(b.growths, 0);
  EXPECT_GT(b.pd_added, 0);
  ASSERT_FALSE(b.history.empty());
  EXPECT_LT(b.history.front().pd_nodes, a.history.front().pd_nodes);
  EXPECT_EQ(b.history.back().pd_nodes, b.history.front().pd_nodes + b.pd_added);
  EXPECT_EQ(grow.pd_nodes, b.history.back().pd_nodes);  // summary: the model the run ended on
  EXPECT_EQ(grow.pd_nodes + grow.fem_nodes, grow.nodes);
  EXPECT_GE(grow.matrix_bytes, 12 * grow.nnz);  // 8-byte values and 4-byte columns of the last matrix
  EXPECT_LT(grow.matrix_bytes, 12 * grow.nnz + 8 * (grow.dofs + 8));
  for (size_t k = 1; k < b.history.size(); ++k) {
    EXPECT_GE(b.history[k].pd_nodes, b.history[k - 1].pd_nodes);
    EXPECT_EQ(b.history[k].pd_nodes - b.history[k - 1].pd_nodes, b.history[k].pd_added) << "step " << k + 1;
  }
  EXPECT_EQ(a.peak_step, b.peak_step);
  EXPECT_NEAR(b.peak_load / a.peak_load, 1.0, 1e-3);
  ASSERT_GE(a.history.size(), size_t(a.peak_step));
  ASSERT_GE(b.history.size(), size_t(a.peak_step));
  for (int k = 0; k < a.peak_step; ++k) EXPECT_EQ(a.history[size_t(k)].broken_total, b.history[size_t(k)].broken_total) << "step " << k + 1;
  EXPECT_TRUE(b.failed) << b.stop;
  // At this spacing the band's crack wanders to its edge after the peak, where bonds
  // with a FEM end pass s0 and, unbreakable, hold the plate together for eight steps
  // more; the grown region is there before the crack.
  EXPECT_FALSE(b.reached_fem);
}

// The coarse centre crack run as it is, then with one override more.
std::pair<RunResult, RunResult> centre_crack_as_is_and_with(const std::string& extra) {
  SceneOptions o = testkit::coarse_centre_crack();
  RunResult as_is = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", o);
  o.overrides.push_back(extra);
  return {std::move(as_is), testkit::run_file_quiet("inputs/plate2d_fracture.yaml", o)};
}

// Coarse elements away from the band (regions.fem_coarsening: 2, 0.4-wide elements;
// src/model/fem_coarsening.hpp): about half the dofs solved, and the crack of the
// fine coupled model - the same bonds broken at every step through the peak, the
// peak within 0.1 % (measured 0.03 %). The elastic imbalance is the coupling's own,
// which no longer cancels between the two sides of the crack, as the block lattice
// (anchored at the plate's corner) is not symmetric about it: 3e-8 here, against
// the solver's 4e-10 for the fine model.
TEST(Fracture, CoarseElementsAwayFromTheBandGrowTheFineModelsCrack) {
  const auto [fine, coarse] = centre_crack_as_is_and_with("regions.fem_coarsening=2");
  ASSERT_TRUE(fine.fracture && coarse.fracture);
  ASSERT_TRUE(coarse.coarsening.has_value());
  EXPECT_LT(coarse.coarsening->solved_dofs, coarse.dofs * 6 / 10);
  const FractureResult &a = *fine.fracture, &b = *coarse.fracture;
  EXPECT_EQ(a.peak_step, b.peak_step);
  EXPECT_NEAR(b.peak_load / a.peak_load, 1.0, 1e-3);
  ASSERT_GE(b.history.size(), size_t(a.peak_step));
  for (int k = 0; k < a.peak_step; ++k)
    EXPECT_EQ(a.history[size_t(k)].broken_total, b.history[size_t(k)].broken_total) << "step " << k + 1;
  const size_t first_break = testkit::first_breaking_step(b.history);
  for (size_t k = 0; k < first_break; ++k) {
    EXPECT_LT(std::fabs(b.history[k].imbalance[1]), 1e-7) << "step " << k + 1;
    EXPECT_NEAR(b.history[k].external_work / b.history[k].stored_energy, 1.0, 1e-9) << "step " << k + 1;
  }
  EXPECT_TRUE(b.failed) << b.stop;
}

// Re-solves between a step's rounds at fracture.round_tolerance (1e-7 by default,
// src/results/fracture_result.hpp) against every solve at solver.tolerance (1e-10):
// the same bonds broken in the same rounds of every step, since a loose state decides
// only where no bond lies within the margin of s0, and every step ends on a tight
// solve, so the loads agree to the solver's accuracy and the reactions balance the
// load as the tight run's do. Each continuation measured how far the loose state's
// s / s0 was off (up to 5e-4 - 7e-4 at 1-3 ranks, as the plate comes apart), and the
// margin was kept at ten times that, below the largest one.
TEST(Fracture, LooseReSolvesBreakTheBondsOfTightOnes) {
  const auto [loose, tight] = centre_crack_as_is_and_with("fracture.round_tolerance=1e-10");
  ASSERT_TRUE(loose.fracture && tight.fracture);
  const FractureResult &a = *tight.fracture, &b = *loose.fracture;
  EXPECT_EQ(a.loose_solves, 0);
  EXPECT_EQ(a.tightened_solves, 0);
  int breaking_steps = 0, rounds = 0;
  for (const LoadStep& s : a.history) breaking_steps += s.rounds > 0, rounds += s.rounds;
  EXPECT_EQ(b.loose_solves, rounds);
  EXPECT_GE(b.tightened_solves, breaking_steps);  // one at each breaking step's end, at least
  EXPECT_GT(b.round_stretch_error, 0.0);
  EXPECT_NEAR(b.round_margin, std::max(kRoundDecisionMargin, 10 * b.round_stretch_error), 1e-15);
  EXPECT_LT(b.round_margin, kMaxRoundDecisionMargin);
  EXPECT_EQ(b.round_tolerance_dropped_step, 0);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t k = 0; k < a.history.size(); ++k) {
    const LoadStep &x = a.history[k], &y = b.history[k];
    EXPECT_EQ(x.rounds, y.rounds) << "step " << k + 1;
    EXPECT_EQ(x.broken_total, y.broken_total) << "step " << k + 1;
    if (b.failed && k + 1 == b.history.size()) break;  // the plate in two: the load is ~0
    EXPECT_NEAR(y.load_measure, x.load_measure, 1e-8 * x.load_measure) << "step " << k + 1;
    EXPECT_LT(std::fabs(y.imbalance[1]), 1e-8) << "step " << k + 1;
  }
  EXPECT_NEAR(b.peak_load / a.peak_load, 1.0, 1e-8);
  EXPECT_TRUE(b.failed) << b.stop;
}

// Re-solves too loose to decide: at round tolerance 1e-2 the first continuation finds
// a bond's s / s0 off by more than a tenth of the largest margin, and from then on
// every solve is tight (the run says so in its result and on the console).
TEST(Fracture, ReSolvesTooLooseToDecideTurnTight) {
  SceneOptions o = testkit::coarse_centre_crack();
  o.overrides.push_back("fracture.round_tolerance=1e-2");
  const RunResult r = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", o);
  ASSERT_TRUE(r.fracture);
  const FractureResult& b = *r.fracture;
  EXPECT_GT(b.round_stretch_error, 0.1 * kMaxRoundDecisionMargin);
  EXPECT_EQ(b.round_tolerance_dropped_step, int(testkit::first_breaking_step(b.history)) + 1);
  EXPECT_EQ(b.tightened_solves, 1);
  EXPECT_TRUE(b.failed) << b.stop;
}

// A growing PD region with coarse elements: each growth ties the blocks anew, those
// near the new PD nodes fine again, with the growth margin kept fine as well
// (coarsening_margin); the run follows the fine growing run: the same bonds broken
// and the same PD nodes at every step through the peak, the peak within 0.1 %
// (measured 2e-5).
TEST(Fracture, AGrowingRegionRetiesTheCoarseElements) {
  const RunResult fine = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", growing());
  SceneOptions o = growing();
  o.overrides.push_back("regions.fem_coarsening=2");
  const RunResult coarse = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", o);
  ASSERT_TRUE(fine.fracture && coarse.fracture);
  const FractureResult &a = *fine.fracture, &b = *coarse.fracture;
  EXPECT_GT(b.growths, 0);
  ASSERT_TRUE(coarse.coarsening.has_value());
  EXPECT_GT(coarse.coarsening->coarse_elements, 0);  // of the model the run ended on
  EXPECT_EQ(coarse.pd_nodes, fine.pd_nodes);
  EXPECT_EQ(a.peak_step, b.peak_step);
  EXPECT_NEAR(b.peak_load / a.peak_load, 1.0, 1e-3);
  ASSERT_GE(b.history.size(), size_t(a.peak_step));
  for (int k = 0; k < a.peak_step; ++k) {
    EXPECT_EQ(a.history[size_t(k)].broken_total, b.history[size_t(k)].broken_total) << "step " << k + 1;
    EXPECT_EQ(a.history[size_t(k)].pd_nodes, b.history[size_t(k)].pd_nodes) << "step " << k + 1;
  }
  EXPECT_TRUE(b.failed) << b.stop;
}

// The crack path does not depend on the partition: the run on all ranks and on each
// rank alone (MPI_COMM_SELF) break the same number of bonds in the same rounds of the
// same steps. Each solve stops at a relative residual of 1e-10 along a rank-dependent
// path, so the loads agree to that accuracy; a bond whose stretch were within that of
// s0 could break on one partition and not on another (none does here).
// Bond-based, state-based (whose rows read the ghost nodes' bonds,
// src/model/bond_window.hpp), bond-based with a growing PD region (each rank sets
// its own window's flags from every rank's seeds: the same PD nodes at every step),
// and bond-based with coarse elements (each rank's blocks from every rank's nodes).
class CrackPath : public ::testing::TestWithParam<const char*> {};

TEST_P(CrackPath, IsTheSameOnAnyNumberOfRanks) {
  if (mpi_size(testkit::world()) == 1) GTEST_SKIP() << "one rank: the two runs are the same";
  // Every rank runs the whole plate alone: four of them oversubscribe two cores, and 2
  // and 3 ranks already cover an even and an uneven split.
  if (mpi_size(testkit::world()) > 3) GTEST_SKIP() << "covered at 2 and 3 ranks";
  SceneOptions o = testkit::coarse_centre_crack();
  if (std::string(GetParam()) == "grow") o = growing();
  else if (std::string(GetParam()) == "coarse") o.overrides.push_back("regions.fem_coarsening=2");
  else o.overrides.push_back(std::string("parameters.pd_model=") + GetParam());
  const Scene scene = load_scene("inputs/plate2d_fracture.yaml", o);
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult all = run_scene(scene, MPI_COMM_WORLD, quiet);
  const RunResult one = run_scene(scene, MPI_COMM_SELF, quiet);
  testkit::expect_same_crack_path(all, one, 1000);
}
INSTANTIATE_TEST_SUITE_P(Fracture, CrackPath, ::testing::Values("bond", "lps", "grow", "coarse"),
                         [](const auto& info) { return std::string(info.param); });

// Bond-based and state-based (whose coupled 1D bar is exact on linear fields too).
class UniformBar : public ::testing::TestWithParam<const char*> {};

TEST_P(UniformBar, BreaksWhereItsStrainPassesTheCriticalStretch) {
  // FEM | PD | FEM bar (E = A = 1) pulled to u(1) = lambda 0.02: a uniform strain
  // 0.02 lambda, every PD bond stretched alike (integer m: the PD flux is exact on a
  // linear field). Load factors 0.2 .. 1: at 0.6 the strain 0.012 passes s0 = 0.01,
  // every PD bond breaks at once, and the bar comes apart. The run stops there and
  // keeps the two steps before it: grip forces 0.004 and 0.008.
  const std::string bar = R"(
domain: {dimension: 1, x: [0, 1], spacing: 0.05}
material: {E: 1, area: 1}
regions: {pd: [{x: [0.3, 0.7]}]}
peridynamics: {m: 3, partial_volume: hhb, model: )" + std::string(GetParam()) + R"(}
fracture: {critical_stretch: 0.01, load_steps: 5}
solver: {type: direct}
job:
  type: static
  constraints: [{point: [0], u: 0}, {point: [1], u: 0.02}]
)";
  const RunResult r = testkit::run_quiet(bar);
  ASSERT_TRUE(r.fracture.has_value());
  const FractureResult& fr = *r.fracture;
  ASSERT_EQ(fr.history.size(), 2u) << fr.stop;
  EXPECT_NEAR(fr.history[0].load_measure, 0.004, 1e-12);
  EXPECT_NEAR(fr.history[1].load_measure, 0.008, 1e-12);
  EXPECT_EQ(fr.history[1].broken_total, 0);
  EXPECT_NEAR(fr.peak_load, 0.008, 1e-12);
  EXPECT_EQ(fr.peak_step, 2);
  EXPECT_TRUE(fr.failed);
  EXPECT_NE(fr.stop.find("the solve failed at load factor 0.6"), std::string::npos) << fr.stop;
  // Every bond between two of the 9 PD nodes (x = 0.3 .. 0.7) broke: ordered pairs
  // at 1, 2 and 3 spacings, 2 (8 + 7 + 6) = 42. Those with a FEM end may not break,
  // and the run says they passed s0.
  EXPECT_EQ(r.broken_bonds, 42);
  EXPECT_TRUE(fr.reached_fem);
  EXPECT_EQ(r.max_damage, 1.0) << "the middle PD node has lost every bond";
}
INSTANTIATE_TEST_SUITE_P(Fracture, UniformBar, ::testing::Values("bond", "lps"),
                         [](const auto& info) { return std::string(info.param); });

TEST(Fracture, CriticalStretchReleasesTheFractureEnergyAcrossACut) {
  // G0 = 9 E s0^2 delta / (4 pi) in plane stress (docs/theory.md): the energy of the
  // bonds crossing a straight cut between rows, with fempd's partial volumes, per
  // unit length, against G0, for the default moment-matched weights and PA-HHB.
  const double pi = 3.14159265358979323846, E = 1, t = 1;
  for (double m : {3.0, 4.0}) {
    const double dx = 0.1, delta = m * dx, G0 = 1e-3;
    const double s0 = std::sqrt(4 * pi * G0 / (9 * E * delta));
    const double c = pd::micromodulus_2d(E, t, delta, pd::PlaneModel::Stress);
    for (bool moment : {true, false}) {
      const double released = pd::cut_energy_2d(pd::make_stencil(2, m, pd::PartialVolumeRule::HHB, moment), c, s0, t, dx);
      std::printf("cut energy / G0, m = %g %s: %.6f\n", m, moment ? "moment" : "hhb", released / G0);
      EXPECT_NEAR(released / G0, 1.0, moment ? 0.03 : 0.05) << "m = " << m << (moment ? " moment" : " hhb");
    }
  }
}

TEST(Fracture, CriticalStretchReleasesTheFractureEnergyAcrossAPlaneIn3D) {
  // G0 = 6 E s0^2 delta / 5 in 3D (docs/theory.md, "Critical stretch"): the energy of
  // the bonds crossing a plane between two node planes, per unit area, with fempd's
  // partial volumes and c = 12 E / (pi delta^4), against G0 (what scene_loader.cpp
  // inverts for s0).
  const double E = 1;
  for (double m : {3.0, 4.0}) {
    const double dx = 0.1, delta = m * dx, G0 = 1e-3;
    const double s0 = std::sqrt(5 * G0 / (6 * E * delta));
    const double c = pd::micromodulus_3d(E, delta);
    for (bool moment : {true, false}) {
      const double released = pd::cut_energy_3d(pd::make_stencil(3, m, pd::PartialVolumeRule::HHB, moment), c, s0, dx);
      std::printf("3D cut energy / G0, m = %g %s: %.6f\n", m, moment ? "moment" : "hhb", released / G0);
      // Measured 1.0116 / 1.0712 at m = 3 and 1.0035 / 1.0300 at m = 4 (moment / HHB).
      const double tol = moment ? (m == 3.0 ? 0.02 : 0.01) : (m == 3.0 ? 0.08 : 0.04);
      EXPECT_NEAR(released / G0, 1.0, tol) << "m = " << m << (moment ? " moment" : " hhb");
    }
  }
}

// The state-based model's G0 = s0^2 delta lps_fracture_energy_factor (lps_law.hpp,
// docs/theory.md): its pair term is the bond-based value at nu = 1/3, checked here
// against 9 E / (4 pi); its dilatation term (the constant J) against the lattice sum
// of lps_cut_energy, which converges to it as the horizon spans more spacings.
// Plane stress and strain at nu = 0.2 and 0.3 (A < 0 and > 0 in plane stress).
TEST(Fracture, StateBasedCriticalStretchReleasesTheFractureEnergyAcrossACut) {
  const double pi = 3.14159265358979323846, E = 1, t = 1, dx = 0.1;
  EXPECT_NEAR(pd::lps_fracture_energy_factor(pd::lps_material_2d(E, 1.0 / 3.0, pd::PlaneModel::Stress), 2),
              9 * E / (4 * pi), 1e-12);
  EXPECT_NEAR(pd::lps_fracture_energy_factor(pd::lps_material_2d(E, 0.25, pd::PlaneModel::Strain), 2),
              12 * E / (5 * pi), 1e-12);
  for (const auto plane : {pd::PlaneModel::Stress, pd::PlaneModel::Strain})
    for (double nu : {0.2, 0.3}) {
      const pd::LpsMaterial mat = pd::lps_material_2d(E, nu, plane);
      double previous = 1;
      for (double m : {3.0, 6.0, 12.0}) {
        const double delta = m * dx, s0 = 0.01;
        const double G0 = pd::lps_fracture_energy_factor(mat, 2) * s0 * s0 * delta;
        const auto stencil = pd::make_stencil(2, m, pd::PartialVolumeRule::HHB, true);
        const double ratio = pd::lps_cut_energy(stencil, mat, 2, s0, t * dx * dx, t * dx, dx) / G0;
        std::printf("lps cut energy / G0, %s nu = %.1f, m = %g: %.6f\n", plane == pd::PlaneModel::Stress ? "stress" : "strain",
                    nu, m, ratio);
        EXPECT_NEAR(ratio, 1.0, m == 3.0 ? 0.025 : m == 6.0 ? 0.005 : 0.0015) << "nu " << nu << " m " << m;
        if (m > 3.0) {
          EXPECT_LT(std::fabs(ratio - 1), previous) << "the lattice sum converges to the continuum";
        }
        previous = std::fabs(ratio - 1);
      }
    }
  // 3D: G0 = (B / 5 + 26 A / 135) s0^2 delta; at nu = 1/4 (A = 0) the bond-based
  // 6 E / 5; at nu = 0.2 and 0.3 (A < 0 and > 0) the lattice sum of lps_cut_energy
  // with moment-matched weights approaches it: measured 1.0132, 1.0015, 1.0008 (nu =
  // 0.2) and 1.0096, 1.0004, 1.0005 (nu = 0.3) at m = 3, 6, 12.
  EXPECT_NEAR(pd::lps_fracture_energy_factor(pd::lps_material_3d(E, 0.25), 3), 6 * E / 5, 1e-12);
  for (double nu : {0.2, 0.3}) {
    const pd::LpsMaterial mat = pd::lps_material_3d(E, nu);
    EXPECT_GT(std::fabs(26 * mat.A / 135), 0.01 * mat.B / 5) << "the dilatation term must count";
    double at_m3 = 1;
    for (double m : {3.0, 6.0, 12.0}) {
      const double delta = m * dx, s0 = 0.01;
      const double G0 = pd::lps_fracture_energy_factor(mat, 3) * s0 * s0 * delta;
      const double ratio =
          pd::lps_cut_energy(pd::make_stencil(3, m, pd::PartialVolumeRule::HHB, true), mat, 3, s0, dx * dx * dx,
                             dx * dx, dx) / G0;
      std::printf("lps cut energy / G0, 3D nu = %.1f, m = %g: %.6f\n", nu, m, ratio);
      EXPECT_NEAR(ratio, 1.0, m == 3.0 ? 0.02 : 0.002) << "3D nu " << nu << " m " << m;
      if (m == 3.0) at_m3 = std::fabs(ratio - 1);
      else EXPECT_LT(std::fabs(ratio - 1), 0.25 * at_m3) << "the lattice sum approaches the continuum";
    }
  }
  // 1D: G0 = 2 E s0^2 delta / 15 (no pair term); the lattice error falls as 1 / m^2.
  for (double m : {3.0, 6.0, 12.0}) {
    const double delta = m * dx, s0 = 0.01, area = 0.3;
    const double G0 = 2 * E * s0 * s0 * delta / 15;
    EXPECT_NEAR(pd::lps_fracture_energy_factor(pd::lps_material_1d(E), 1) * s0 * s0 * delta, G0, 1e-15);
    const double ratio =
        pd::lps_cut_energy(pd::make_stencil(1, m, pd::PartialVolumeRule::HHB, true), pd::lps_material_1d(E), 1, s0,
                           area * dx, area, dx) / G0;
    std::printf("lps cut energy / G0, 1D, m = %g: %.6f\n", m, ratio);
    EXPECT_NEAR(ratio, 1.0, m == 3.0 ? 0.08 : m == 6.0 ? 0.02 : 0.005) << "1D m " << m;
  }
}
