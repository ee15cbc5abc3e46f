// constraint_warning (src/bc/boundary_conditions.hpp): constrained finite-element nodes
// within a horizon of PD nodes. The stable strip (inputs/strip2d_stable_crack.yaml at its
// dx = 0.1, m = 3: delta = 0.3, a family reaching delta + dx / 2 = 0.35; grips on the rows
// at y = +-1.05, 101 nodes each), one elastic load step, with the PD band at +-0.65 (0.4
// from the grips: out of every family's reach), +-0.9 (0.15: within) and +-1.05 (the grips
// inside the PD region). Expected by hand: every grip node counted at +-0.9, none at the
// other two; and the body the count warns about is stiffer than both others (the
// coupling's one-way ties, docs/fracture.md "Plane strain, and other horizon ratios"),
// while those two agree with each other to the PD surface effect.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "bc/boundary_conditions.hpp"
#include "test_support.hpp"

namespace fempd {
namespace {

struct GripRun {
  long long near = 0;
  double grip_force = 0;
  std::string warning;
};

GripRun strip_with_band(const std::string& half) {
  SceneOptions o;
  o.overrides = {"regions.pd=[{x: [0, 10], y: [-" + half + ", " + half + "]}]", "fracture.load_steps=~",
                 "fracture.load_factors=[0.01]", "fracture.fracture_energy=1e6"};
  const RunResult r = testkit::run_file_quiet("inputs/strip2d_stable_crack.yaml", o);
  GripRun g;
  g.near = r.constrained_near_pd;
  g.grip_force = r.fracture->history.at(0).load_measure;
  g.warning = constraint_warning(g.near);
  return g;
}

TEST(BoundaryConditions, ConstrainedNodesWithinAHorizonOfPdAreCountedAndStiffenTheBody) {
  const GripRun apart = strip_with_band("0.65"), near = strip_with_band("0.9"), inside = strip_with_band("1.05");
  std::printf("[ info ] grip force at lambda = 0.01: band 0.65 %.6g, 0.9 %.6g, 1.05 %.6g\n", apart.grip_force,
              near.grip_force, inside.grip_force);
  EXPECT_EQ(apart.near, 0);
  EXPECT_EQ(near.near, 2 * 101);
  EXPECT_EQ(inside.near, 0);
  EXPECT_TRUE(apart.warning.empty());
  EXPECT_NE(near.warning.find("202 constrained node(s) outside the PD region lie within a horizon of PD nodes"),
            std::string::npos)
      << near.warning;
  EXPECT_GT(near.grip_force, 1.1 * apart.grip_force);
  EXPECT_GT(near.grip_force, 1.1 * inside.grip_force);
  EXPECT_NEAR(inside.grip_force / apart.grip_force, 1.0, 0.2);
}

}  // namespace
}  // namespace fempd
