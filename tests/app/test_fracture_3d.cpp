// Crack growth in 3D (src/app/load_stepping.hpp) on inputs/slab3d_fracture.yaml: a
// through-thickness centre crack in a slab of hexahedra with a PD band. The peak
// against fracture mechanics, Clapeyron's theorem and a proportional load before the
// first bond breaks, the coupling's imbalance at the solver's accuracy while elastic, no negative
// dissipation, complete failure with the crack through the whole width and thickness
// (damage against a brute-force count of the bonds that cross the crack plane), and
// the same path on one rank and on two. State-based PD and a growing PD region in the
// same slab: test_fracture_3d_models.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "app/load_stepping.hpp"
#include "core/mpi_utils.hpp"
#include "fracture_support.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

constexpr const char* kScene = "inputs/slab3d_fracture.yaml";
constexpr double kDx = 0.2, kM = 3.0;
constexpr GO kNz = 6;  // z in [0, 1]

// The damage of a node half a spacing above the crack plane, in node plane k, once
// every bond of its family that crosses the plane is broken and no other: sum of beta
// over the offsets reaching below y = 0 over the sum over its whole family, the
// family cut by the slab's faces z = 0 and z = 1 (nodes away from the x edges).
double face_damage(GO k) {
  const auto st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                      pd::make_stencil(3, kM, pd::PartialVolumeRule::HHB, true));
  double all = 0, across = 0;
  for (size_t s = 0; s < st.extent(0); ++s) {
    if (k + st(s).dk < 0 || k + st(s).dk >= kNz) continue;
    all += st(s).beta;
    if (st(s).dj <= -1) across += st(s).beta;  // from y = dx / 2 to y < 0
  }
  return across / all;
}

// Only through the peak and the first steps past it (the crack runs away at step 30).
SceneOptions through_the_peak() { return testkit::first_load_steps(29, 60); }

}  // namespace

// history.csv in 3D: the z components follow the y ones, one value per column; 1D
// and 2D rows keep x and y (y zero in 1D), as before.
TEST(Fracture3D, HistoryRowsHoldEveryComponent) {
  LoadStep s;
  s.step = 7;
  s.load[0] = 1.5, s.load[1] = -2.5, s.load[2] = 3.25;
  s.reaction[0] = 0.125, s.reaction[1] = 0.5, s.reaction[2] = -0.75;
  s.imbalance[0] = 1e-3, s.imbalance[1] = 2e-3, s.imbalance[2] = -4e-3;
  s.load_measure = 9.5;
  s.crack_area = 0.375;
  auto split = [](const std::string& line) {
    std::vector<std::string> out(1);
    for (char c : line) {
      if (c == ',') out.emplace_back();
      else out.back().push_back(c);
    }
    return out;
  };
  for (int dim : {1, 2, 3}) {
    const std::vector<std::string> names = split(history_header(dim)), values = split(history_row(s, dim));
    ASSERT_EQ(names.size(), values.size()) << "dim " << dim;
    std::map<std::string, double> row;
    for (size_t k = 0; k < names.size(); ++k) row[names[k]] = std::stod(values[k]);
    EXPECT_EQ(row.count("load_z"), dim == 3 ? 1u : 0u);
    EXPECT_EQ(row.at("step"), 7.0);
    EXPECT_EQ(row.at("load_x"), 1.5);
    EXPECT_EQ(row.at("load_y"), dim >= 2 ? -2.5 : 0.0);
    EXPECT_EQ(row.at("reaction_x"), 0.125);
    EXPECT_EQ(row.at("load_measure"), 9.5);
    EXPECT_EQ(row.at("imbalance_x"), 1e-3);
    EXPECT_EQ(row.at("crack_area"), 0.375);
    if (dim == 3) {
      EXPECT_EQ(row.at("load_z"), 3.25);
      EXPECT_EQ(row.at("reaction_z"), -0.75);
      EXPECT_EQ(row.at("imbalance_z"), -4e-3);
      EXPECT_EQ(names[7], "load_z");
    }
  }
  // The 2D header (scripts/fempd_plot.py and tests/output/check_history.py read it).
  EXPECT_EQ(history_header(2),
            "step,load_factor,rounds,broken_step,broken_total,load_x,load_y,reaction_x,reaction_y,load_measure,"
            "imbalance_x,imbalance_y,stored_energy,external_work,energy_rise,iterations,setups,seconds,pd_nodes,"
            "crack_area");
}

TEST(Fracture3D, CentreCrackGrowsThroughTheSlab) {
  const RunResult r = testkit::run_file_quiet(kScene);
  ASSERT_TRUE(r.fracture.has_value());
  const FractureResult& fr = *r.fracture;
  ASSERT_GE(fr.history.size(), 20u);
  // The peak 0.908 of fracture mechanics at this spacing (docs/fracture.md, "In 3D"):
  // bounds around it, not a target.
  const double lefm = testkit::centre_crack_grip_force();  // the slab's a, W, t, E, G0
  EXPECT_GT(fr.peak_load / lefm, 0.85);
  EXPECT_LT(fr.peak_load / lefm, 1.0);
  const size_t first_break = testkit::first_breaking_step(fr.history);
  ASSERT_GT(first_break, 10u);
  ASSERT_LT(first_break, fr.history.size());
  // The first bonds break at about 0.76 of fracture mechanics at this spacing and at
  // half of it (docs/fracture.md, "In 3D", with the reading we give it).
  const double before = fr.history[first_break - 1].load_measure / lefm;
  EXPECT_GT(before, 0.65);
  EXPECT_LT(before, 0.85);
  // Linear elastic before that: external work (trapezoid rule, exact on a straight
  // path) = stored energy, and the grip force in proportion to the load factor (to
  // the solver's accuracy, a relative residual of 1e-10).
  const LoadStep& s1 = fr.history[0];
  for (size_t k = 0; k < first_break; ++k) {
    const LoadStep& s = fr.history[k];
    EXPECT_NEAR(s.external_work / s.stored_energy, 1.0, 1e-9) << "step " << s.step;
    EXPECT_NEAR((s.load_measure / s1.load_measure) / (s.load_factor / s1.load_factor), 1.0, 1e-8) << "step " << s.step;
    // The coupling's own imbalance: the slab and its pre-crack are symmetric about
    // x = 0 and y = 0 and the weights moment-matched, so it is the solver's accuracy
    // in every component (it was larger, and the same at every step, while round-off cut
    // the pre-crack's tips asymmetrically: kokkos_kernels/bond_state.hpp).
    for (int c = 0; c < 3; ++c) EXPECT_LT(std::fabs(s.imbalance[c]), 1e-8) << "step " << s.step << " component " << c;
    // The grips prescribe v only: the reactions sum into y and none into x or z (the
    // per-component bookkeeping of the 3D step sums), and no force is applied.
    EXPECT_LT(std::fabs(s.reaction[0]) + std::fabs(s.reaction[2]), 1e-8 * std::fabs(s.reaction[1])) << "step " << s.step;
    EXPECT_EQ(s.load[0] + s.load[1] + s.load[2], 0.0);
  }
  for (const LoadStep& s : fr.history) EXPECT_GE(s.external_work, s.stored_energy * (1 - 1e-9)) << s.step;
  // Complete failure, said so, with energy dissipated.
  EXPECT_TRUE(fr.failed);
  EXPECT_LT(std::fabs(fr.history.back().load_measure), 0.05 * fr.peak_load);
  EXPECT_NE(fr.stop.find("complete failure"), std::string::npos) << fr.stop;
  EXPECT_GT(fr.dissipated, 0.0);
  EXPECT_FALSE(fr.reached_fem);
  // Through the whole width and thickness, along y = 0: at every (x, z) column away
  // from the x edges a node within 1.5 dx of the plane has lost at least the bonds
  // that cross it; no damage beyond a family's reach of those planes.
  std::map<std::pair<long long, long long>, double> best;
  double farthest = 0;
  if (mpi_rank(testkit::world()) == 0) {
    const NodeTable& t = r.nodes_table;
    EXPECT_EQ(t.z.size(), t.x.size());  // no ASSERT here: the other ranks wait in the broadcasts below
    for (size_t n = 0; n < t.x.size() && n < t.z.size(); ++n) {
      if (std::fabs(t.x[n]) > 5 - (kM + 1) * kDx + 1e-9) continue;
      const auto key = std::make_pair(std::llround(t.x[n] / kDx), std::llround(t.z[n] / kDx));
      if (std::fabs(t.y[n]) < 1.5 * kDx + 1e-9) best[key] = std::max(best[key], t.damage[n]);
      if (t.damage[n] > 0) farthest = std::max(farthest, std::fabs(t.y[n]));
    }
    EXPECT_EQ(best.size(), size_t(43 * kNz));  // x = -4.2 .. 4.2, every plane
  }
  // The run stops at complete failure (the load below 5 % of its peak), and the last
  // ligaments, within two horizons of the free x edges, may still hold a bond there:
  // at x = +-3.8 in the two middle planes one bond short of a whole cut (damage
  // 0.38598 against 0.38667), since the crack runs symmetrically to both edges. A
  // column there may miss that much; every other column none.
  int short_columns = 0;
  for (const auto& [key, phi] : best) {
    const bool last_ligament = std::fabs(double(key.first) * kDx) > 5 - (2 * kM + 1) * kDx + 1e-9;
    if (phi < face_damage(key.second) - (last_ligament ? 2e-3 : 1e-12)) ++short_columns;
  }
  MPI_Bcast(&short_columns, 1, MPI_INT, 0, testkit::world());
  MPI_Bcast(&farthest, 1, MPI_DOUBLE, 0, testkit::world());
  EXPECT_EQ(short_columns, 0);
  EXPECT_GT(face_damage(0), 0.3);  // a face node loses a good part of its family
  EXPECT_LE(farthest, 1.5 * kDx + (kM + 0.5) * kDx + 1e-9) << "damage stays within a family's reach of the crack";
}

// The crack path does not depend on the partition: through the peak, the run on both
// ranks and on each rank alone (MPI_COMM_SELF) break the same bonds in the same rounds.
TEST(Fracture3D, CrackPathIsTheSameOnOneRankAndOnTwo) {
  if (mpi_size(testkit::world()) == 1) GTEST_SKIP() << "one rank: the two runs are the same";
  const Scene scene = load_scene(kScene, through_the_peak());
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult all = run_scene(scene, MPI_COMM_WORLD, quiet);
  const RunResult one = run_scene(scene, MPI_COMM_SELF, quiet);
  testkit::expect_same_crack_path(all, one, 500);
}
