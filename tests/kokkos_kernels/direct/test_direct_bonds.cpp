// Bond state and bond failure straight from the kernels: crack factors and node
// damage against a hand count, breaking under a uniform strain whose bond stretches
// are known in closed form; the surface correction's factors on a 3D block.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "kokkos_kernels/bond_failure.hpp"
#include "kokkos_kernels/surface_correction.hpp"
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
// A part's bonds under the displacement u (every node's, node-major) on its columns.
pd::StretchInput stretch_input_of(const RankPart& p, const GridDesc& grid, const ColumnLayout& columns,
                                  const std::vector<double>& u) {
  pd::StretchInput in;
  in.grid = grid;
  in.n0 = p.n0;
  in.families = p.families;
  in.stencil = p.stencil;
  in.regions = p.regions;
  in.columns = columns;
  in.u_col = on_columns(columns, 2, u);
  return in;
}

// The same strain for the two checks of a re-solve at fracture.round_tolerance
// (src/app/load_stepping.cpp): the bonds within 0.15 of s0 ((2, 1) at 0.8 / 0.75 and
// whichever longer offsets the horizon holds), counted by hand; and the change of
// s / s0 that adding v = (0, eps y) makes, e_y^2 / 0.75, on the scale max(1, e_x^2 / 0.75).
TEST(DirectBonds, BondsNearTheCriticalStretchAndTheChangeOfTheirRatio) {
  PlateSpec spec;
  spec.stateful = true;
  const GridDesc grid = spec.grid();
  const double eps = 2e-3, s0 = 0.75 * eps, margin = 0.15;
  std::vector<double> u(size_t(grid.num_nodes() * 2), 0.0), v(u.size(), 0.0);
  for (GO g = 0; g < grid.num_nodes(); ++g) {
    u[size_t(2 * g)] = eps * grid.x(g) + 0.3;
    v[size_t(2 * g + 1)] = eps * grid.y(g) - 0.1;
  }
  long long near = 0, expected_near = 0;
  double change = 0, expected_change = 0;
  for (const RankPart& p : make_partition(spec, 3)) {
    const CoupledRows rows = assemble_coupled_rows(p.input(false));
    pd::StretchInput in = stretch_input_of(p, grid, rows.columns, u);
    near += pd::count_stretch_ratios_near_one(in, s0, margin);
    change = std::max(change, pd::peak_stretch_ratio_change(in, on_columns(rows.columns, 2, v), s0));
    const auto off = to_host_vector(p.families.offsets);
    const auto nbr = to_host_vector(p.families.neighbor);
    for (GO n = 0; n < p.n_owned; ++n)
      for (size_t q = off[size_t(n)]; q < off[size_t(n + 1)]; ++q) {
        const GO j = nbr[q];
        if (!spec.is_pd(j)) continue;
        const double di = double(grid.ix(j) - grid.ix(p.n0 + n)), dj = double(grid.iy(j) - grid.iy(p.n0 + n));
        const double ex2 = di * di / (di * di + dj * dj), ratio = ex2 / 0.75;
        expected_near += std::fabs(ratio - 1.0) < margin;
        expected_change = std::max(expected_change, ((1 - ex2) / 0.75) / std::max(1.0, ratio));
      }
  }
  EXPECT_EQ(near, expected_near);
  EXPECT_GT(near, 0);
  EXPECT_NEAR(change, expected_change, 1e-12);
  EXPECT_NEAR(change, 1.0 / 0.75, 1e-12);  // a bond along y: e_y^2 = 1, ratio 0 under u
}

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
    pd::StretchInput in = stretch_input_of(p, grid, rows.columns, u);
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

// The surface correction on an all-PD block (14 x 12 x 10 nodes, m = 2, a cut-out along
// one edge) in three parts: each part's factors are those of the whole block's list
// for its nodes, bit for bit; every factor is symmetric, and exactly 1 on bonds between
// nodes farther than the stencil's reach plus a spacing from every face.
TEST(DirectBonds, SurfaceFactorsOfABlockAreSymmetricAndOneInside) {
  GridDesc grid;
  grid.dim = 3, grid.nx = 14, grid.ny = 12, grid.nz = 10, grid.dx = 0.5;
  Cutouts cutouts;
  cutouts.boxes = to_device("direct::cutouts", std::vector<Box>{Box{0.0, 1.0, 0.0, 1.0, 0.0, 4.5}});
  const auto stencil = pd::make_stencil(3, 2.0, pd::PartialVolumeRule::HHB, true);
  const GO N = grid.num_nodes(), R = pd::stencil_radius(2.0);
  MaterialZones zones;
  zones.cutouts = cutouts;
  auto corrected = [&](GO n0, GO count) {
    DeviceView<std::uint8_t*> is_pd("direct::is_pd", size_t(count));
    Kokkos::deep_copy(is_pd, 1);
    pd::NeighborList list = pd::build_neighbor_list(grid, n0, count, is_pd, stencil, nullptr, cutouts);
    list.factor = pd::bond_factors(grid, n0, list, zones, double(R) * grid.dx, {}, true);
    pd::apply_surface_factors(grid, n0, list, stencil, pd::surface_factors(grid, stencil, cutouts, 0, N));
    return list;
  };
  const pd::NeighborList all = corrected(0, N);
  const auto off = to_host_vector(all.offsets);
  const auto nbr = to_host_vector(all.neighbor);
  const auto factor = to_host_vector(all.factor);
  std::map<std::pair<GO, GO>, double> by_pair;
  for (GO g = 0; g < N; ++g)
    for (size_t q = off[size_t(g)]; q < off[size_t(g + 1)]; ++q) by_pair[{g, nbr[q]}] = factor[q];
  auto inside = [&](GO g) {
    const GO at[3] = {grid.ix(g), grid.iy(g), grid.iz(g)}, n[3] = {grid.nx, grid.ny, grid.nz};
    bool in = true;
    for (int x = 0; x < 3; ++x) in = in && at[x] > R && at[x] + R + 1 < n[x];
    return in;
  };
  int ones = 0, corrected_bonds = 0;
  for (const auto& [ab, f] : by_pair) {
    ASSERT_EQ(f, by_pair.at({ab.second, ab.first})) << ab.first << " -> " << ab.second;
    if (f != 1.0) ++corrected_bonds;
    if (inside(ab.first) && inside(ab.second) && !cutouts.near(grid, ab.first, double(R) * grid.dx)) {
      ASSERT_EQ(f, 1.0) << ab.first << " -> " << ab.second;
      ++ones;
    }
  }
  EXPECT_GT(corrected_bonds, 0);
  EXPECT_GT(ones, 0);
  const GO cuts[4] = {0, 600, 1111, N};
  for (int p = 0; p < 3; ++p) {
    const pd::NeighborList part = corrected(cuts[p], cuts[p + 1] - cuts[p]);
    const auto poff = to_host_vector(part.offsets);
    const auto pnbr = to_host_vector(part.neighbor);
    const auto pfactor = to_host_vector(part.factor);
    for (GO n = 0; n < cuts[p + 1] - cuts[p]; ++n)
      for (size_t q = poff[size_t(n)]; q < poff[size_t(n + 1)]; ++q)
        ASSERT_EQ(pfactor[q], by_pair.at({cuts[p] + n, pnbr[q]}));
  }
  record_exact("surface.factor", all.factor);
}

}  // namespace
}  // namespace fempd::direct
