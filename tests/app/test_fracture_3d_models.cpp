// Other models in the slab of inputs/slab3d_fracture.yaml (test_fracture_3d.cpp has
// the bond-based band): state-based PD, which at nu = 1/4 must break as the
// bond-based slab does, and a PD region that grows ahead of the crack
// (fracture.grow_pd), which must give the band's peak. Own target: each takes about a
// minute on two ranks.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/mpi_utils.hpp"
#include "fracture_support.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

constexpr const char* kScene = "inputs/slab3d_fracture.yaml";
constexpr GO kNz = 6;  // node planes in z in [0, 1]

// The scene's load steps 1 .. last of its 60 (the peak is at step 28, and the crack
// runs away at step 30).
SceneOptions through_step(int last) { return testkit::first_load_steps(last, 60); }

}  // namespace

// State-based PD at nu = 1/4 has A = 0: its rows are the bond-based ones times
// m_continuum / m_i (tests/kokkos_kernels/test_lps_rows_3d.cpp) and its s0(G0) is the
// bond-based one (kokkos_kernels/lps_law.hpp), so through the peak the slab must break
// as the bond-based one does, by another row builder: the same first breaking step,
// the elastic load before it within 1e-3 (measured 3.0e-4: the rows near the faces
// differ by m_continuum / m_i) and the peak within 2e-3 (measured 1.16e-3; 2.8e-4
// while round-off cut the pre-crack's tips asymmetrically, kokkos_kernels/bond_state.hpp).
TEST(Fracture3D, StateBasedSlabAtTheBondBasedPoissonRatioBreaksAsTheBondBasedOne) {
  SceneOptions o = through_step(28);
  const RunResult bond = testkit::run_file_quiet(kScene, o);
  o.overrides.push_back("peridynamics.model=lps");
  const RunResult lps = testkit::run_file_quiet(kScene, o);
  ASSERT_TRUE(bond.fracture && lps.fracture);
  const FractureResult &b = *bond.fracture, &l = *lps.fracture;
  ASSERT_EQ(b.history.size(), 28u);
  ASSERT_EQ(l.history.size(), 28u);
  const size_t first = testkit::first_breaking_step(b.history);
  EXPECT_EQ(testkit::first_breaking_step(l.history), first);
  ASSERT_GT(first, 10u);
  ASSERT_LT(first, b.history.size());
  std::printf("state-based / bond-based, nu = 1/4: elastic load at step %zu %.7f, peak %.7f\n", first,
              l.history[first - 1].load_measure / b.history[first - 1].load_measure, l.peak_load / b.peak_load);
  EXPECT_NEAR(l.history[first - 1].load_measure / b.history[first - 1].load_measure, 1.0, 1e-3);
  EXPECT_NEAR(l.peak_load / b.peak_load, 1.0, 2e-3);
  EXPECT_EQ(l.peak_step, b.peak_step);
  // The state-based run is linear elastic before the first break, as the bond-based one.
  for (size_t k = 0; k < first; ++k)
    EXPECT_NEAR(l.history[k].external_work / l.history[k].stored_energy, 1.0, 1e-9) << "step " << k + 1;
}

// fracture.grow_pd in 3D (src/model/region_growth.cpp: hexahedra's principal strains,
// spheres of new PD nodes): PD only to one horizon past the crack's tips at first (x
// in [-2.6, 2.6]); the hexahedra ahead of the tips strain past 0.5 s0 and turn PD
// before the crack reaches them (no bond with a FEM end passes s0), and through the
// peak the grown slab breaks as the band does, its peak within 1 % (measured 0.35 %:
// less PD at first makes the slab a little stiffer), on one rank as on two.
TEST(Fracture3D, PdRegionGrowsAheadOfTheCrack) {
  const SceneOptions band = through_step(29);
  SceneOptions grow = band;
  grow.overrides.push_back("parameters.model=grow");
  grow.overrides.push_back("regions.pd=[{x: [-2.6, 2.6], y: [-1.1, 1.1], z: [0, 1]}]");
  const RunResult b = testkit::run_file_quiet(kScene, band);
  const Scene scene = load_scene(kScene, grow);
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult g = run_scene(scene, MPI_COMM_WORLD, quiet);
  ASSERT_TRUE(b.fracture && g.fracture);
  const FractureResult& fr = *g.fracture;
  EXPECT_GE(fr.growths, 1);
  EXPECT_GT(fr.pd_added, 1000);
  EXPECT_GT(fr.history.back().pd_nodes, fr.history.front().pd_nodes);
  EXPECT_EQ(fr.history.front().pd_nodes, 27 * 12 * kNz);  // x = -2.6 .. 2.6, y = -1.1 .. 1.1
  EXPECT_FALSE(fr.reached_fem);
  EXPECT_EQ(fr.peak_step, b.fracture->peak_step);
  EXPECT_NEAR(fr.peak_load / b.fracture->peak_load, 1.0, 0.01);
  EXPECT_GT(fr.broken, 2000);
  if (mpi_size(testkit::world()) > 1) {
    const RunResult one = run_scene(scene, MPI_COMM_SELF, quiet);
    testkit::expect_same_crack_path(g, one, 2000);
  }
}
