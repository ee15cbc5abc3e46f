// inputs/beam3d_coupled.yaml refined once (dx = 1 -> 0.5, 27 675 -> 200 883 dofs):
// with moment-matched weights the coupled block's e_r falls by more than 3x per
// halving (measured 5.2x), PA-HHB's by less than 2x (its lattice error stays), and
// GMRES + MueLu's iterations grow by less than 1.5x. Its own target: seconds per
// solve, left out of the sanitizer run (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_support.hpp"

using namespace fempd;

namespace {

RunResult run_beam(const std::string& spacing, const std::string& rule) {
  SceneOptions o;
  o.overrides = {"domain.spacing=" + spacing, "peridynamics.partial_volume=" + rule, "output.exodus=false",
                 "output.vtu=false", "output.csv=false"};
  return testkit::run_file_quiet("inputs/beam3d_coupled.yaml", o);
}

}  // namespace

TEST(Beam3DRefinement, MomentWeightsConvergeAndPaHhbLevelsOff) {
  const RunResult m1 = run_beam("1", "moment"), m2 = run_beam("0.5", "moment");
  const RunResult h1 = run_beam("1", "hhb"), h2 = run_beam("0.5", "hhb");
  EXPECT_GT(m1.equilibrium.e_r[2] / m2.equilibrium.e_r[2], 3.0);  // 1.33e-3 -> 2.55e-4
  EXPECT_LT(h1.equilibrium.e_r[2] / h2.equilibrium.e_r[2], 2.0);  // 4.36e-3 -> 2.53e-3
  EXPECT_GT(std::fabs(h2.equilibrium.e_r[2]), 5.0 * std::fabs(m2.equilibrium.e_r[2]));
  EXPECT_LT(double(m2.solve->iterations), 1.5 * double(m1.solve->iterations));
}
