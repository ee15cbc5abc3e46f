// Bond state and bond failure straight from the kernels: crack factors and node
// damage against a hand count, breaking under a uniform strain whose bond stretches
// are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/bond_failure.hpp"
#include "digest.hpp"
#include "kernel_problem.hpp"

namespace fempd::direct {
namespace {

// A crack along y = 0.85 (between two rows of nodes), x in [0.7613, 1.3387]: its
// ends are where no bond crosses the line (bonds cross y = 0.85 at multiples of
// dx / 4 and dx / 12), so no tie decides a bond.
TEST(DirectBonds, CrackFactorsAndDamageMatchAHandCount) {
  PlateSpec spec;
  spec.cracks = {pd::CrackSegment{0.7613, 0.85, 1.3387, 0.85}};
  const GridDesc grid = spec.grid();
  long long broken = 0;
  int part_no = 0;
  for (const RankPart& p : make_partition(spec, 3)) {
    const auto off = to_host_vector(p.families.offsets);
    const auto nbr = to_host_vector(p.families.neighbor);
    const auto st = to_host_vector(p.families.stencil);
    const auto factor = to_host_vector(p.families.factor);
    const auto stencil = to_host_vector(p.stencil);
    const auto phi = to_host_vector(pd::node_damage(p.families, p.stencil));
    for (GO n = 0; n < p.n_owned; ++n) {
      const GO g = p.n0 + n;
      double all = 0, intact = 0;
      for (size_t q = off[size_t(n)]; q < off[size_t(n + 1)]; ++q) {
        const GO j = nbr[q];
        const double yi = grid.y(g), yj = grid.y(j);
        bool crosses = (yi - 0.85) * (yj - 0.85) < 0;
        if (crosses) {
          const double x = grid.x(g) + (grid.x(j) - grid.x(g)) * (0.85 - yi) / (yj - yi);
          crosses = x >= 0.7613 && x <= 1.3387;
        }
        ASSERT_EQ(factor[q], crosses ? 0.0 : 1.0) << "bond " << g << " -> " << j;
        broken += crosses;
        const double beta = stencil[size_t(st[q])].beta;
        all += beta;
        intact += crosses ? 0.0 : beta;
      }
      ASSERT_NEAR(phi[size_t(n)], all > 0 ? 1.0 - intact / all : 0.0, 1e-15) << "node " << g;
    }
    const std::string tag = "crack.part" + std::to_string(part_no++);
    record_exact(tag + ".factor", p.families.factor);
    record_exact(tag + ".damage", pd::node_damage(p.families, p.stencil));
  }
  EXPECT_GT(broken, 0);
}

// u = (eps x, 0): a bond along e has stretch eps e_x^2, so with s0 = 0.75 eps the
// PD-PD bonds with e_x^2 >= 0.75 break - offsets (1, 0), (2, 0), (3, 0), (2, 1),
// (3, 1) and their mirrors ((3, 2), at e_x^2 = 9/13, is past the HHB horizon
// m + 1/2). The peak ratio is 1 / 0.75 before; after, (1, 1) and (2, 2) lead with
// e_x^2 = 1/2: 2/3.
TEST(DirectBonds, UniformStrainBreaksExactlyTheBondsPastTheCriticalStretch) {
  PlateSpec spec;
  spec.stateful = true;
  const GridDesc grid = spec.grid();
  const double eps = 2e-3, s0 = 0.75 * eps;
  std::vector<double> u(size_t(grid.num_nodes() * 2), 0.0);
  for (GO g = 0; g < grid.num_nodes(); ++g) u[size_t(2 * g)] = eps * grid.x(g) + 0.3;
  long long total = 0, expected = 0;
  int part_no = 0;
  for (const RankPart& p : make_partition(spec, 3)) {
    const CoupledRows rows = assemble_coupled_rows(p.input(false));
    pd::StretchInput in;
    in.grid = grid;
    in.n0 = p.n0;
    in.families = p.families;
    in.stencil = p.stencil;
    in.regions = p.regions;
    in.columns = rows.columns;
    in.u_col = on_columns(rows.columns, 2, u);
    const pd::StretchPeak before = pd::peak_stretch_ratio(in, s0);
    const auto off = to_host_vector(p.families.offsets);
    const auto nbr = to_host_vector(p.families.neighbor);
    bool any_pd_pair = false, any_fem_end = false;
    for (GO n = 0; n < p.n_owned; ++n)
      for (size_t q = off[size_t(n)]; q < off[size_t(n + 1)]; ++q) {
        const GO j = nbr[q];
        const double di = double(grid.ix(j) - grid.ix(p.n0 + n)), dj = double(grid.iy(j) - grid.iy(p.n0 + n));
        const bool pd_pair = spec.is_pd(j);
        (pd_pair ? any_pd_pair : any_fem_end) |= dj == 0;
        if (pd_pair && di * di >= 0.75 * (di * di + dj * dj)) ++expected;
      }
    if (any_pd_pair) {
      EXPECT_NEAR(before.breakable, 1.0 / 0.75, 1e-12);
    }
    if (any_fem_end) {
      EXPECT_NEAR(before.fem_end, 1.0 / 0.75, 1e-12);
    }
    const long long broken = pd::break_stretched_bonds(in, s0, 1.0);
    total += broken;
    EXPECT_EQ(pd::break_stretched_bonds(in, s0, 1.0), 0);  // nothing left past s0
    if (any_pd_pair) {
      EXPECT_NEAR(pd::peak_stretch_ratio(in, s0).breakable, 0.5 / 0.75, 1e-12);
    }
    const std::string tag = "failure.part" + std::to_string(part_no++);
    record_exact(tag + ".factor", p.families.factor);
    const double peaks[2] = {before.breakable, before.fem_end};
    record_exact_bytes(tag + ".peaks", peaks, sizeof peaks);  // a max: any order gives the same bits
  }
  EXPECT_EQ(total, expected);
  EXPECT_GT(total, 0);
}

}  // namespace
}  // namespace fempd::direct
