// Cut-outs (kokkos_kernels/cutouts.hpp): which cells, nodes and bonds a body with a
// cut-out keeps, by hand on an L-shaped grid and by sampling every bond's segment.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kokkos_kernels/cutouts.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "kokkos_kernels/neighbor_list.hpp"

using namespace fempd;

namespace {

// [0, 10]^2 at dx = 1 with the lower-right quarter [5, 10] x [0, 5] taken out: an L
// whose re-entrant corner is the node (5, 5).
struct LGrid {
  GridDesc grid{2, 11, 11, 0.0, 0.0, 1.0};
  std::vector<Box> boxes{{5.0, 10.0, 0.0, 5.0}};
  GO node(int i, int j) const { return grid.node(i, j); }
  bool removed(int i, int j) const { return node_is_removed(boxes.data(), boxes.size(), grid, node(i, j)); }
  bool cut(int i0, int j0, int i1, int j1) const {
    return bond_is_cut(boxes.data(), boxes.size(), grid, node(i0, j0), node(i1, j1));
  }
};

}  // namespace

TEST(Cutouts, CellsAndNodesOfAnLShapeByHand) {
  const LGrid L;
  EXPECT_TRUE(cell_is_cut(L.boxes.data(), 1, L.grid, 5, 0));   // centre (5.5, 0.5)
  EXPECT_TRUE(cell_is_cut(L.boxes.data(), 1, L.grid, 9, 4));   // centre (9.5, 4.5)
  EXPECT_FALSE(cell_is_cut(L.boxes.data(), 1, L.grid, 4, 0));  // left of the cut-out
  EXPECT_FALSE(cell_is_cut(L.boxes.data(), 1, L.grid, 5, 5));  // above it
  // Nodes on the cut-out's edges stay; nodes all of whose cells are cut go, the
  // domain's own edges and corner included.
  EXPECT_FALSE(L.removed(5, 0));
  EXPECT_FALSE(L.removed(5, 5));
  EXPECT_FALSE(L.removed(8, 5));
  EXPECT_FALSE(L.removed(10, 5));
  EXPECT_TRUE(L.removed(6, 2));
  EXPECT_TRUE(L.removed(10, 4));
  EXPECT_TRUE(L.removed(10, 0));
  EXPECT_TRUE(L.removed(6, 0));
  int removed = 0;
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) removed += L.removed(i, j);
  EXPECT_EQ(removed, 5 * 5);  // x in 6..10, y in 0..4
}

TEST(Cutouts, BondsOfAnLShapeByHand) {
  const LGrid L;
  EXPECT_FALSE(L.cut(5, 2, 5, 4));  // along the cut-out's left edge
  EXPECT_FALSE(L.cut(6, 5, 8, 5));  // along its top edge
  EXPECT_FALSE(L.cut(4, 4, 6, 6));  // through the re-entrant corner, material on both sides
  EXPECT_FALSE(L.cut(4, 6, 6, 5));  // over the corner, to a node on the top edge
  EXPECT_TRUE(L.cut(4, 4, 6, 5));   // under the corner: through the cut-out
  EXPECT_TRUE(L.cut(4, 3, 6, 3));   // into a removed node
  EXPECT_TRUE(L.cut(9, 5, 10, 4));  // to a removed node on the domain's edge
  EXPECT_TRUE(L.cut(10, 5, 10, 4)); // along the domain's edge, to a removed node
  EXPECT_FALSE(L.cut(9, 5, 10, 5));
  EXPECT_FALSE(L.cut(2, 2, 4, 4));  // far from it
}

// A notch one cell wide, [3, 4] x [0, 3] in the bottom edge of [0, 10]^2, removes no
// node; the bonds across its mouth, along the domain's edge, have no material on
// either side and are cut. The body is the closed union of the uncut cells.
TEST(Cutouts, BondsAcrossANotchsMouthAreCut) {
  const GridDesc grid{2, 11, 11, 0.0, 0.0, 1.0};
  const std::vector<Box> notch{{3.0, 4.0, 0.0, 3.0}};
  auto cut = [&](int i0, int j0, int i1, int j1) {
    return bond_is_cut(notch.data(), 1, grid, grid.node(i0, j0), grid.node(i1, j1));
  };
  for (GO g = 0; g < grid.num_nodes(); ++g) EXPECT_FALSE(node_is_removed(notch.data(), 1, grid, g));
  EXPECT_TRUE(cut(2, 0, 5, 0));   // along the bottom edge, across the mouth
  EXPECT_TRUE(cut(3, 0, 4, 0));   // the mouth itself
  EXPECT_TRUE(cut(2, 1, 5, 1));   // through the notch
  EXPECT_FALSE(cut(2, 3, 5, 3));  // along its top edge, material above
  EXPECT_FALSE(cut(3, 0, 3, 3));  // along its left edge, material on the left
  EXPECT_TRUE(cut(3, 1, 4, 2));   // across it
  EXPECT_FALSE(cut(2, 0, 3, 2));  // beside it
}

// Every bond of every node within a horizon of 3 against a sampled test: a bond is
// cut exactly when an end is removed or some point of its segment lies inside the
// open cut-out (by more than the sampling's resolution).
TEST(Cutouts, EveryBondAgreesWithSamplingItsSegment) {
  const LGrid L;
  const Box& B = L.boxes[0];
  int checked = 0, cut = 0;
  for (GO a = 0; a < L.grid.num_nodes(); ++a)
    for (int dj = -3; dj <= 3; ++dj)
      for (int di = -3; di <= 3; ++di) {
        const GO i = L.grid.ix(a) + di, j = L.grid.iy(a) + dj;
        if ((di == 0 && dj == 0) || !L.grid.inside(i, j) || di * di + dj * dj > 9) continue;
        const GO b = L.grid.node(i, j);
        bool sampled = node_is_removed(L.boxes.data(), 1, L.grid, a) || node_is_removed(L.boxes.data(), 1, L.grid, b);
        const double xa = L.grid.x(a), ya = L.grid.y(a), ex = L.grid.x(b) - xa, ey = L.grid.y(b) - ya;
        for (int s = 0; s <= 4000 && !sampled; ++s) {
          const double t = s / 4000.0, x = xa + t * ex, y = ya + t * ey, h = 1e-4;
          sampled = x > B.xmin + h && x < B.xmax - h && y > B.ymin + h && y < B.ymax - h;
        }
        EXPECT_EQ(bond_is_cut(L.boxes.data(), 1, L.grid, a, b), sampled) << a << " -> " << b;
        ++checked;
        cut += sampled;
      }
  EXPECT_GT(checked, 2000);
  EXPECT_GT(cut, 500);
}

// The families leave out exactly the cut bonds, and only those.
TEST(Cutouts, FamiliesHoldTheBondsThatAreNotCut) {
  const LGrid L;
  const GO n = L.grid.num_nodes();
  Cutouts cutouts;
  cutouts.boxes = to_device("cutouts", L.boxes);
  DeviceView<std::uint8_t*> all_pd("is_pd", n);
  Kokkos::deep_copy(all_pd, 1);
  const auto stencil = pd::make_stencil(2, 3.0, pd::PartialVolumeRule::HHB);
  const pd::NeighborList cut_list = pd::build_neighbor_list(L.grid, 0, n, all_pd, stencil, nullptr, cutouts);
  const pd::NeighborList full = pd::build_neighbor_list(L.grid, 0, n, all_pd, stencil);
  const std::vector<size_t> off_c = to_host_vector(cut_list.offsets), off_f = to_host_vector(full.offsets);
  const std::vector<GO> nbr_c = to_host_vector(cut_list.neighbor), nbr_f = to_host_vector(full.neighbor);
  size_t kept_total = 0;
  for (GO a = 0; a < n; ++a) {
    std::vector<GO> kept;
    for (size_t q = off_f[a]; q < off_f[a + 1]; ++q)
      if (!bond_is_cut(L.boxes.data(), 1, L.grid, a, nbr_f[q])) kept.push_back(nbr_f[q]);
    const std::vector<GO> got(nbr_c.begin() + off_c[a], nbr_c.begin() + off_c[a + 1]);
    EXPECT_EQ(got, kept) << "node " << a;
    kept_total += kept.size();
  }
  EXPECT_LT(kept_total, off_f[n]);
  EXPECT_EQ(kept_total, off_c[n]);
}
