// A static 3D solve end to end (issue #12): inputs/beam3d_coupled.yaml, the block on
// two line supports, FEM only, PD only and coupled, against the figures its header
// states; and the static patch test - a linear field imposed on a surface shell as
// deep as the horizon, which the solve must reproduce inside to the solver's accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "beam3d_support.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

using testkit::run_beam;

// Sum of loads and reactions: zero to the solver's accuracy where the model is one
// method; the coupled block out of balance by its interface (moment weights 3.3x
// below PA-HHB at this spacing; the refinement is test_beam3d_refinement.cpp's).
TEST(Beam3D, ReactionsBalanceTheLoadsWhereTheModelIsOneMethod) {
  for (const char* model : {"fem", "pd"}) {
    const RunResult r = run_beam({std::string("parameters.model=") + model});
    ASSERT_TRUE(r.solve && r.solve->converged) << model;
    EXPECT_EQ(r.dim, 3);
    EXPECT_LT(std::fabs(r.equilibrium.e_r[2]), 1e-9) << model;  // measured 2e-11 to 5e-11
    EXPECT_NEAR(r.equilibrium.sum_external[2], -1.0, 1e-15) << model;
  }
  const RunResult moment = run_beam({"parameters.model=coupled"});
  const RunResult hhb = run_beam({"parameters.model=coupled", "peridynamics.partial_volume=hhb"});
  EXPECT_NEAR(moment.equilibrium.e_r[2], -1.327904e-3, 1e-8);
  EXPECT_NEAR(hhb.equilibrium.e_r[2], -4.362405e-3, 1e-8);
  EXPECT_LT(moment.solve->iterations, 40);  // 26-30 at 1-3 ranks
}

// The static patch test in 3D: u = a (x + 0.5 y - 0.2 z, ...) prescribed on every node
// within 2 dx (the horizon, m = 2) of the surface of a cube with a PD cube inside; the
// free nodes' rows are then complete, and the solve must give the linear field there.
TEST(Beam3D, StaticLinearPatchIsReproduced) {
  const char* const* field = testkit::kPatchField3D;
  std::string constraints;
  const char* slabs[6] = {"{x: [0, 2], y: [0, 12], z: [0, 12]}", "{x: [10, 12], y: [0, 12], z: [0, 12]}",
                          "{x: [0, 12], y: [0, 2], z: [0, 12]}", "{x: [0, 12], y: [10, 12], z: [0, 12]}",
                          "{x: [0, 12], y: [0, 12], z: [0, 2]}", "{x: [0, 12], y: [0, 12], z: [10, 12]}"};
  for (const char* slab : slabs)
    constraints += std::string("    - {box: ") + slab + ", u: \"" + field[0] + "\", v: \"" + field[1] + "\", w: \"" +
                   field[2] + "\"}\n";
  for (const char* region : {"[]", "[{x: [4, 8], y: [4, 8], z: [4, 8]}]", "all"}) {
    const std::string yaml = std::string("domain: {dimension: 3, x: [0, 12], y: [0, 12], z: [0, 12], spacing: 1}\n") +
                             "material: {E: 1, nu: 0.25}\nregions: {pd: " + region + "}\n" +
                             "peridynamics: {m: 2}\nsolver: {tolerance: 1e-12}\n" +
                             "output: {csv: true, vtu: false, exodus: false}\n" +
                             "job:\n  type: static\n  constraints:\n" + constraints;
    const RunResult r = testkit::run_quiet(yaml);
    ASSERT_TRUE(r.solve && r.solve->converged) << region;
    if (mpi_rank(MPI_COMM_WORLD) != 0) continue;
    const double worst = testkit::patch_field_3d_error(r.nodes_table);
    EXPECT_LT(worst, 1e-12) << region;  // u is of order 1e-2; the solve's tolerance 1e-12
  }
}
