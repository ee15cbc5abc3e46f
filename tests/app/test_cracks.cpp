// A plate with a pre-crack (inputs/plate2d_precrack.yaml): the crack opening
// against linear elastic fracture mechanics, the coupled model against the all-PD
// one on the same grid, and the damage of the crack's faces against the stencil.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

struct CrackRun {
  RunResult res;
  double opening = 0;      // v(0, 0.05) - v(0, -0.05), the two nodes facing the crack's centre
  double face_damage[2] = {0, 0};
};

CrackRun run_cracked(const std::string& model) {
  SceneOptions o;
  o.overrides = {"parameters.model=" + model};
  CrackRun c;
  c.res = testkit::run_file_quiet("inputs/plate2d_precrack.yaml", o);
  double out[3] = {0, 0, 0};
  if (mpi_rank(testkit::world()) == 0) {
    const NodeTable& t = c.res.nodes_table;
    for (size_t n = 0; n < t.x.size(); ++n) {
      if (std::fabs(t.x[n]) > 1e-9 || std::fabs(std::fabs(t.y[n]) - 0.05) > 1e-9) continue;
      const bool upper = t.y[n] > 0;
      out[0] += upper ? t.u[2 * n + 1] : -t.u[2 * n + 1];
      out[upper ? 1 : 2] = t.damage[n];
    }
  }
  MPI_Bcast(out, 3, MPI_DOUBLE, 0, testkit::world());
  c.opening = out[0];
  c.face_damage[0] = out[1], c.face_damage[1] = out[2];
  return c;
}

}  // namespace

TEST(PreCrack, OpeningMatchesFractureMechanicsAndThePdModel) {
  // Westergaard's centre crack in an infinite plate, plane stress: opening
  // 4 sigma a / E at the centre. The plate's half-width is 10 a; Tada's
  // finite-width factor at a / b = 0.1 is 1.0056. PD with delta = 0.3 a and
  // dx = 0.1 a overshoots it by 6.5 %, falling to 3.6 % and 2.2 % at dx / 2 and dx / 4
  // (docs/cracks.md, benchmarks/crack_opening.py): 8 % is the bound at this grid.
  const double sigma = 1, a = 1, E = 1, lefm = 4 * sigma * a / E * 1.0056;
  const CrackRun coupled = run_cracked("coupled"), pd = run_cracked("pd");
  EXPECT_GT(coupled.opening / lefm, 1.0);
  EXPECT_LT(coupled.opening / lefm, 1.08);
  // The finite elements around the PD box reproduce the all-PD plate's opening.
  EXPECT_NEAR(coupled.opening / pd.opening, 1.0, 5e-3);
  // The crack cuts the same bonds in both.
  EXPECT_EQ(coupled.res.broken_bonds, pd.res.broken_bonds);
  ASSERT_EQ(coupled.res.bonds_cut.size(), 1u);
  EXPECT_EQ(coupled.res.bonds_cut[0], coupled.res.broken_bonds);
  // Both faces lose the bonds reaching the other side: for a node half a spacing
  // above the crack that is every bond with dj < 0, by the stencil's symmetry half
  // of the family outside its own row (weights beta: bond_state.hpp).
  const auto stencil = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                          pd::make_stencil(2, 3.0, pd::PartialVolumeRule::HHB, true));
  double all = 0, row = 0;
  for (size_t s = 0; s < stencil.extent(0); ++s) {
    all += stencil(s).beta;
    if (stencil(s).dj == 0) row += stencil(s).beta;
  }
  const double phi = 0.5 * (all - row) / all;
  for (const CrackRun* r : {&coupled, &pd}) {
    EXPECT_NEAR(r->face_damage[0], phi, 1e-14);
    EXPECT_NEAR(r->face_damage[1], phi, 1e-14);
    EXPECT_NEAR(r->res.max_damage, phi, 1e-14) << "the crack's faces are the most damaged nodes";
    EXPECT_TRUE(r->res.solve && r->res.solve->converged);
  }
}
