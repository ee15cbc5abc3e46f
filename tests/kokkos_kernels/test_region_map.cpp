// The PD flags of the nodes a rank's rows reach (kokkos_kernels/grid.hpp): the
// window around the owned range, clamped to the grid, and each flag against the
// box test by hand, boundaries included within the tolerance.
#include <gtest/gtest.h>

#include <vector>

#include "kokkos_kernels/coupled_csr.hpp"
#include "kokkos_kernels/grid.hpp"
#include "kokkos_kernels/host_vector.hpp"

using namespace fempd;

TEST(RegionMap, WindowIsTwiceTheReachAroundTheOwnedNodesClampedToTheGrid) {
  GridDesc g;
  g.dim = 2;
  g.nx = 10;
  g.ny = 8;
  GO lo = -1, hi = -1;
  region_window(g, 30, 20, 11, lo, hi);  // owned [30, 50), reach 11
  EXPECT_EQ(lo, 8);
  EXPECT_EQ(hi, 72);
  region_window(g, 0, 20, 11, lo, hi);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 42);
  region_window(g, 60, 20, 11, lo, hi);
  EXPECT_EQ(lo, 38);
  EXPECT_EQ(hi, 80);
  // The reach of bond-based rows at m = 3: stencil radius 4, so 4 rows and 4 nodes.
  EXPECT_EQ(column_reach(g, 3.0, true), 4 * 10 + 4);
}

TEST(RegionMap, FlagsAreTheBoxTestOfEachNodeInTheWindow) {
  GridDesc g;
  g.dim = 2;
  g.nx = 10;
  g.ny = 8;
  g.dx = 0.5;
  // Nodes at x = 0, 0.5, ..., 4.5 and y = 0, ..., 3.5. The box's edges x = 1 and
  // y = 2 pass through nodes (included); x = 2.2 and y = 3.2 pass between nodes.
  const std::vector<Box> boxes{{1.0, 2.2, 2.0, 3.2}};
  const RegionMap r = region_map_from_boxes(g, to_device("boxes", boxes), region_tolerance(g), 12, 70);
  ASSERT_EQ(r.flags.extent(0), 58u);
  auto flags = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r.flags);
  int pd = 0;
  for (GO k = 0; k < 58; ++k) {
    const GO node = 12 + k, i = node % 10, j = node / 10;
    // By hand: i in {2, 3, 4} (x = 1, 1.5, 2) and j in {4, 5, 6} (y = 2, 2.5, 3).
    const bool expected = i >= 2 && i <= 4 && j >= 4 && j <= 6;
    EXPECT_EQ(flags(k) != 0, expected) << "node " << node;
    pd += flags(k);
  }
  EXPECT_EQ(pd, 9);
  // is_pd, in a kernel, reads the flags by global id: (2, 4) on the box's corner,
  // (1, 4) just outside, (5, 4) at x = 2.5 past 2.2.
  int right = 0;
  Kokkos::parallel_reduce(
      "is_pd", RangePolicy(0, 1),
      KOKKOS_LAMBDA(const GO, int& n) { n += int(r.is_pd(42)) + int(!r.is_pd(41)) + int(!r.is_pd(45)); }, right);
  EXPECT_EQ(right, 3);
}
