// Bond state and failure in 3D (kokkos_kernels/bond_state.hpp, bond_failure.hpp): a
// crack drawn in x-y runs through the whole thickness, so it breaks exactly the bonds
// that cross the vertical plane over its segment (against a 3D line-plane
// intersection); under a linear field u = A x every bond's stretch is e . A e, so the
// peak ratio and the bonds past s0 follow from the stencil by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kokkos_kernels/bond_failure.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "rows_3d_support.hpp"

namespace fempd::test3d {
namespace {

// Bond a -> b meets the vertical plane over segment c (all z) inside the segment's
// span: a + t (b - a) on the plane n . (p - c0) = 0, n = (-(y1 - y0), x1 - x0, 0),
// with t in [0, 1] and the crossing's parameter along the segment in [0, 1].
bool meets_vertical_plane(const double a[3], const double b[3], const pd::CrackSegment& c) {
  const double sx = c.x1 - c.x0, sy = c.y1 - c.y0;
  const double nx = -sy, ny = sx;
  const double den = nx * (b[0] - a[0]) + ny * (b[1] - a[1]);
  if (den == 0.0) return false;  // parallel to the plane (vertical bonds included)
  const double t = (nx * (c.x0 - a[0]) + ny * (c.y0 - a[1])) / den;
  if (t < 0.0 || t > 1.0) return false;
  const double px = a[0] + t * (b[0] - a[0]), py = a[1] + t * (b[1] - a[1]);
  const double s = ((px - c.x0) * sx + (py - c.y0) * sy) / (sx * sx + sy * sy);
  return s >= 0.0 && s <= 1.0;
}

void node_point(const GridDesc& g, GO n, double p[3]) {
  p[0] = g.x(n), p[1] = g.y(n), p[2] = g.z(n);
}

TEST(BondFailure3D, ThroughCracksBreakExactlyTheBondsThatCrossTheirPlane) {
  Problem3D p = make_problem(11, 10, 6, 2.5, false);
  const GridDesc& g = p.grid;
  // End points off the lattice and its diagonals (no bond meets an end or lies in the
  // plane): a slanted crack, one entering from outside the grid, a short one.
  const std::vector<pd::CrackSegment> cracks = {
      {-0.3713, -0.2031, 0.2291, 0.1187}, {-0.9, 0.0613, -0.1417, 0.0771}, {0.2613, -0.3401, 0.3082, -0.2213}};
  const auto factor = to_host_vector(pd::bond_factors(g, p.own.first, p.in.families, MaterialZones{}, 0.0,
                                                      to_device("test::cracks", cracks)));
  const auto off = to_host_vector(p.in.families.offsets);
  const auto nbr = to_host_vector(p.in.families.neighbor);
  ASSERT_EQ(factor.size(), nbr.size());
  std::vector<long long> per_crack(cracks.size(), 0);
  long long vertical_intact = 0;
  for (GO n = 0; n < p.own.count; ++n)
    for (size_t q = off[size_t(n)]; q < off[size_t(n) + 1]; ++q) {
      const GO a = p.own.first + n, b = nbr[q];
      double pa[3], pb[3];
      node_point(g, a, pa);
      node_point(g, b, pb);
      bool crossed = false;
      for (size_t k = 0; k < cracks.size(); ++k)
        if (meets_vertical_plane(pa, pb, cracks[k])) crossed = true, ++per_crack[k];
      ASSERT_EQ(factor[q], crossed ? 0.0 : 1.0) << "bond " << a << " - " << b;
      vertical_intact += g.ix(a) == g.ix(b) && g.iy(a) == g.iy(b) && !crossed;
    }
  // Every crack cuts bonds in every layer of the grid's thickness: at least one
  // bond per layer and crack (the test is not vacuous), and vertical bonds, parallel
  // to the plane, stay intact.
  for (size_t k = 0; k < cracks.size(); ++k)
    EXPECT_GE(sum_over_ranks(per_crack[k], MPI_COMM_WORLD), g.nz) << "crack " << k;
  EXPECT_GT(sum_over_ranks(vertical_intact, MPI_COMM_WORLD), 0);
}

TEST(BondFailure3D, LinearFieldStretchesAndBreaksBondsAsTheStencilSays) {
  Problem3D p = make_problem(8, 7, 9, 2.0, true);
  const GridDesc& g = p.grid;
  p.in.families.factor = pd::bond_factors(g, p.own.first, p.in.families, MaterialZones{}, 0.0, {}, true);
  // u = A x with every entry of A non-zero: the stretch e . A e mixes all three
  // components, so a wrong offset or component in the kernel shows.
  const double A[3][3] = {{1.0e-3, 0.4e-3, -0.2e-3}, {0.1e-3, -0.6e-3, 0.3e-3}, {0.5e-3, -0.1e-3, 2.0e-3}};
  auto u = [&](GO n, int c) { return A[c][0] * g.x(n) + A[c][1] * g.y(n) + A[c][2] * g.z(n) + 0.01 * c; };
  const CoupledRows rows = assemble_coupled_rows(p.in);
  const auto ghosts = to_host_vector(rows.columns.ghosts);
  const LO n_cols = LO(p.own.count) + LO(ghosts.size());
  std::vector<double> u_col(size_t(n_cols) * 3);
  for (LO lc = 0; lc < n_cols; ++lc)
    for (int c = 0; c < 3; ++c) u_col[size_t(lc) * 3 + size_t(c)] = u(column_node(p, ghosts, lc), c);
  pd::StretchInput in;
  in.grid = g;
  in.n0 = p.own.first;
  in.families = p.in.families;
  in.stencil = p.in.stencil;
  in.regions = p.in.regions;
  in.columns = rows.columns;
  in.u_col = to_device("test::u_col", u_col);

  // By hand: each of the rank's bonds' stretch, and s0 at 0.8 of the largest.
  const auto off = to_host_vector(p.in.families.offsets);
  const auto nbr = to_host_vector(p.in.families.neighbor);
  std::vector<double> stretch(nbr.size());
  double largest = 0;
  for (GO n = 0; n < p.own.count; ++n)
    for (size_t q = off[size_t(n)]; q < off[size_t(n) + 1]; ++q) {
      const GO a = p.own.first + n, b = nbr[q];
      const double d[3] = {g.x(b) - g.x(a), g.y(b) - g.y(a), g.z(b) - g.z(a)};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      double s = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s += d[i] * A[i][j] * d[j];
      stretch[q] = s / r2;
      largest = std::max(largest, stretch[q]);
    }
  const double peak = max_over_ranks(largest, MPI_COMM_WORLD);
  const double s0 = 0.8 * peak;
  long long expected = 0;
  double left = 0;  // the largest stretch of the bonds that stay
  for (double s : stretch) {
    if (s >= s0) ++expected;
    else left = std::max(left, s);
  }
  EXPECT_NEAR(max_over_ranks(pd::peak_stretch_ratio(in, s0).breakable, MPI_COMM_WORLD), 1.0 / 0.8, 1e-9);
  const long long broken = pd::break_stretched_bonds(in, s0, 1.0);
  EXPECT_EQ(broken, expected);
  EXPECT_GT(sum_over_ranks(broken, MPI_COMM_WORLD), 100);
  EXPECT_EQ(pd::break_stretched_bonds(in, s0, 1.0), 0);  // nothing left past s0
  EXPECT_NEAR(max_over_ranks(pd::peak_stretch_ratio(in, s0).breakable, MPI_COMM_WORLD),
              max_over_ranks(left, MPI_COMM_WORLD) / s0, 1e-9);
  const auto factor = to_host_vector(p.in.families.factor);
  for (size_t q = 0; q < factor.size(); ++q) ASSERT_EQ(factor[q], stretch[q] >= s0 ? 0.0 : 1.0) << "bond " << q;
}

}  // namespace
}  // namespace fempd::test3d
